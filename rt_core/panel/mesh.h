// Panel meshes of the mean wetted body surface and of the free surface around it (issue #6, part 1).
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

#include "rt_core/panel/hull_offsets.h"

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
// the last column wraps to the first (an O-grid). Every generator below produces one; rows == 0 marks a mesh
// without that structure. The grid is the first rows * cols panels; panels after it (the flat bottom of a box or a
// cylinder, the end patches of a ship hull) are not part of it. Body grids: row 0 touches the waterline, rows go
// down, columns run counter-clockwise seen from above.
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

// ---- bodies ----------------------------------------------------------------------------------------------------
// Floating hemisphere of radius a, centre on the waterplane at the origin: n_azimuth panels around, n_polar from
// the waterline to the bottom pole (the ring at the pole is triangles). Waterline vertices first (row 0 touches
// z = 0).
Mesh MakeHemisphere(double radius_m, int n_azimuth, int n_polar);

// Rectangular box, waterplane length x beam, draft: sides and bottom, nx x ny x nz panels along x, y, z.
Mesh MakeBox(double length_m, double beam_m, double draft_m, int nx, int ny, int nz);

// Truncated vertical circular cylinder: side n_azimuth x n_vertical, flat bottom n_bottom_radial rings (the centre
// ring is triangles).
Mesh MakeVerticalCylinder(double radius_m, double draft_m, int n_azimuth, int n_vertical, int n_bottom_radial);

// Modified Wigley hull: y = (B/2) [(1 - zeta^2)(1 - xi^2)(1 + c1 xi^2 + c2 xi^4) + c3 zeta^2 (1 - zeta^8)(1 - xi^2)^4],
// xi = 2x/L, zeta = z/T (panel_method_reference.md 1c). c = (0,0,0) is the classical Wigley, (0.2,0,1) Wigley I.
struct WigleyForm {
  double length_m = 3.0, beam_m = 0.3, draft_m = 0.1875;
  double c1 = 0.2, c2 = 0.0, c3 = 1.0;
};
Mesh MakeWigley(const WigleyForm& form, int n_length, int n_depth);
// The half-breadth y [m] of that form at xi = 2x/L in [-1, 1], zeta = z/T in [-1, 0] (negative where a form's
// coefficients make it so; MakeWigley clips to 0).
double WigleyHalfBreadth(const WigleyForm& form, double xi, double zeta);

// Mean wetted hull below z_base = draft (even keel): n_length panels along the ship, n_girth per side from the
// waterline down to the keel; both sides (port and starboard). Sections are interpolated linearly in x between
// the given ones and re-sampled by girth length. Errors (too few sections, a section that does not reach the
// draft) are reported by throwing std::invalid_argument naming the section (off the real-time path).
// Stations: every given section is a station when n_length allows (the others are spread to even out the panel
// lengths), so the mesh follows the ruled surface between the sections exactly; across the girth the panels are
// chords, so volume converges from below (S-175: -0.23 % at n_girth 16, -0.11 % at 32). A section whose keel lies above
// the draft is dry: the wetted hull then ends where the keel line crosses the draft. An end section with wetted
// area (a transom, or the bluff section at the FP of a table that stops there) is closed by a flat patch of
// panels after the grid; an end of zero breadth closes on the centreline and the grid is then periodic.
Mesh MakeShipHull(const HullOffsets& offsets, double draft_m, int n_length, int n_girth);

// ---- free surface ------------------------------------------------------------------------------------------------
struct FreeSurfaceSpec {
  double outer_distance_m = 0;   // from the waterline out to the outer edge (includes the beach)
  double beach_width_m = 0;      // outer ring that is the numerical beach
  double max_panel_m = 0;        // panel size far from the body (from the shortest resolved wavelength)
  double growth = 1.15;          // ratio of neighbouring ring widths near the body
};
// An O-grid on z = 0 from the body's waterline outward: one column per waterline edge of the body mesh (so the
// two meshes share the waterline vertices), ring widths growing geometrically from the body's waterline panel size
// to max_panel_m, an outer boundary an ellipse around the waterline. beach_weight is set on every panel.
// Details: the ellipse is centred on the waterline's bounding box, with semi-axes half its length and half its
// breadth plus outer_distance_m. Each column is a smooth curve leaving the waterline along its normal and meeting the
// ellipse at right angles (all of them straight lines instead if those curves would fold the grid); a column's outer
// point has the elliptic angle its waterline point has in the waterline's own bounding ellipse. Ring r lies at the
// same fraction of every column's length, so the ring widths along every column are <= max_panel_m. Distance from
// the waterline is measured along the columns; beach_weight is the cubic smoothstep of that distance at the panel
// centroid, 0 up to the inner edge of the beach, 1 at the outer edge.
// The column spacing along the rings grows outward with the ellipse's perimeter (an O-grid's columns are fixed).
// Vertex r * cols + j is ring r, column j; ring 0 is the body's waterline: FS vertex j is body vertex
// WaterlineLoop(body)[j], at the same position. Throws std::invalid_argument for a bad spec, a body without one
// closed waterline, or a grid that would fold.
Mesh MakeFreeSurface(const Mesh& body, const FreeSurfaceSpec& spec);

// The body's waterline as a closed, ordered loop of vertex indices (counter-clockwise seen from above), from the
// body panels' edges that lie on z = 0. Empty when the waterline is not one closed loop.
std::vector<int> WaterlineLoop(const Mesh& body, double tol_m = 1e-9);

// ---- quality -------------------------------------------------------------------------------------------------------
struct MeshQuality {
  // longest / shortest panel extent: quads (longest line joining opposite edge midpoints)^2 / area, 1 for a square;
  // triangles longest edge / height onto it
  double max_aspect_ratio = 0;
  double min_area_m2 = 0, max_area_m2 = 0;
  double max_non_planarity = 0;    // largest vertex distance from the panel plane / panel diameter
  // body panels whose normal points into the body (should be 0): a ray from just off the panel centroid along its
  // normal crosses the surface closed by the waterplane an odd number of times
  int inward_normals = 0;
  bool closed_waterline = false;   // the body's open edges form one closed loop on z = 0
  // `problems` also names non-manifold edges, edges whose two panels disagree on orientation, open edges below the
  // waterline (holes), panels of zero area and aspect ratios above the limit
  std::vector<std::string> problems;  // human-readable, empty when every check passes
};
MeshQuality CheckQuality(const Mesh& body, double max_aspect_ratio = 10.0);

// ---- hydrostatics (from the body mesh, divergence theorem) -------------------------------------------------------
// Computed on the vertices as given, not on the projected flat panels: each panel is split into the triangles
// (v0, v1, v2), (v0, v2, v3), and volume and centre of buoyancy are exact for the polyhedron these triangles make
// with the flat waterplane polygon (WaterlineLoop) that closes them; waterplane quantities are exact for that
// polygon. Rotations are right-handed about the mesh axes: roll about +x (starboard side down), pitch about +y (bow
// down). Restoring force/moment = -C * (heave up, roll, pitch):
//   C33 = rho g Aw,  C35 = -rho g int x dA,  C44 = rho g (int y^2 dA + V (z_B - z_g)),
//   C55 = rho g (int x^2 dA + V (z_B - z_g)),  waterplane integrals about the mesh origin, the mass taken as rho V.
// With the origin elsewhere than at the reference point wanted, translate the mesh first.
struct Hydrostatics {
  double volume_m3 = 0;
  Eigen::Vector3d centre_of_buoyancy_m = Eigen::Vector3d::Zero();  // in the mesh frame (z < 0)
  double waterplane_area_m2 = 0;
  double lcf_m = 0;                // x of the waterplane centroid (+ forward)
  double bm_t_m = 0, bm_l_m = 0;   // I_T / V, I_L / V (about the centre of flotation)
  // Hydrostatic restoring about the origin of the mesh frame, with the centre of gravity at z_g (mesh frame) and
  // mass rho V: C33, C35, C44, C55 (N/m, N, N m/rad).
  double c33 = 0, c35 = 0, c44 = 0, c55 = 0;
  double gm_t_m = 0, gm_l_m = 0;   // KB + BM - KG
};
Hydrostatics ComputeHydrostatics(const Mesh& body, double rho_kgpm3, double g_mps2, double z_g_m);

}  // namespace shipsim::panel
