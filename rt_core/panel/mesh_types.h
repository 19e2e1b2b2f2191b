// Panel meshes: the Panel and Mesh types and their geometry, shared by the body, hull and free-surface generators
// (body_meshes.h, hull_mesh.h, free_surface_mesh.h), the quality checks and the hydrostatics.
//
// Frame (the seakeeping frame, not the MMG frame): body-fixed, origin on the calm waterplane at midship (Lpp/2)
// or at the body's centre, x forward, y to port, z up; the calm free surface is z = 0 and the fluid is z < 0.
// Units: metres. A panel is a flat quadrilateral (a triangle repeats its last vertex: v[3] == v[2]); its vertices
// run counter-clockwise seen from the side its normal points to. Body normals point OUT of the body (into the
// fluid); free-surface normals point up (+z, out of the fluid).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace shipsim::panel {

struct Panel {
  std::array<int, 4> v{};       // vertex indices; a triangle has v[3] == v[2]
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // area centroid of the flat (projected) panel
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   // unit normal (see the file comment for its sense)
  double area_m2 = 0;
  double diameter_m = 0;        // largest vertex-to-vertex distance
  // Second moments of area about the centroid, int (xi - c)(xi - c)^T dS over the flat panel (m^4); the far-field
  // multipole expansion of the influence coefficients uses them.
  Eigen::Matrix3d second_moment = Eigen::Matrix3d::Zero();
  // 0 inside, rising smoothly to 1 at the outer edge of the numerical beach (free-surface panels only)
  double beach_weight = 0;
};

// A structured quadrilateral grid of rows x cols panels, panel (i, j) at index i * cols + j. When `periodic_cols`
// the last column wraps to the first (an O-grid). Every generator produces one; rows == 0 marks a mesh without that
// structure. The grid is the first rows * cols panels; panels after it (the flat bottom of a box or a cylinder, the
// end patches of a ship hull) are not part of it. Body grids: row 0 touches the waterline, rows go down, columns run
// counter-clockwise seen from above.
struct Mesh {
  std::string name;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Panel> panels;
  int rows = 0;
  int cols = 0;
  bool periodic_cols = false;

  int size() const { return static_cast<int>(panels.size()); }
};

// Fills centroid, normal, area, diameter and second moments from the vertices. Non-planar quads are projected on
// the plane through their vertex mean with the normal of the two diagonals' cross product. A panel of zero area gets
// a zero normal.
void ComputePanelGeometry(Mesh& mesh);

}  // namespace shipsim::panel
