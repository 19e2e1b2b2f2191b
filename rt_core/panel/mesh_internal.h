// What the mesh generators, the quality checks and the hydrostatics share (not part of the panel API): building a
// mesh from welded vertices, the edge map of a mesh, number formatting for messages.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "rt_core/panel/mesh_types.h"

namespace shipsim::panel::mesh_detail {

// Six significant digits, for error messages.
std::string FormatNumber(double v);

inline int VertexCount(const Panel& p) { return p.v[3] == p.v[2] ? 3 : 4; }

// Collects vertices (welding coincident ones, so that neighbouring panels share their edges and the topology checks
// see one surface) and panels (collapsing repeated corners to triangles, dropping what has no area left).
class MeshBuilder {
 public:
  explicit MeshBuilder(std::string name) { mesh_.name = std::move(name); }

  int Vertex(const Eigen::Vector3d& p) {
    // 0.1 um: far below any panel size, far above the rounding noise of coordinates computed by the same formula
    constexpr double kWeld = 1e-7;
    const Key key{std::llround(p.x() / kWeld), std::llround(p.y() / kWeld), std::llround(p.z() / kWeld)};
    const auto [it, inserted] = index_.try_emplace(key, static_cast<int>(mesh_.vertices.size()));
    if (inserted) mesh_.vertices.push_back(p);
    return it->second;
  }

  // a-b-c-d counter-clockwise seen from the side the normal points to. Returns false when nothing was added.
  bool Add(int a, int b, int c, int d) {
    std::array<int, 4> in{a, b, c, d};
    std::vector<int> v;
    for (int k = 0; k < 4; ++k) {
      if (in[k] != in[(k + 1) % 4]) v.push_back(in[k]);
    }
    // a corner repeated non-consecutively (a, b, a, c) leaves no proper polygon either
    for (size_t i = 0; i < v.size(); ++i) {
      for (size_t j = i + 1; j < v.size(); ++j) {
        if (v[i] == v[j]) v.clear();
      }
    }
    if (v.size() < 3) {
      ++dropped_;
      return false;
    }
    const auto& x = mesh_.vertices;
    const Eigen::Vector3d d13 = x[v[2]] - x[v[0]];
    const Eigen::Vector3d d24 = x[v.size() == 4 ? v[3] : v[2]] - x[v[1]];
    const double diag = std::max(d13.norm(), d24.norm());
    if (d13.cross(d24).norm() <= 1e-12 * diag * diag) {  // collinear corners: no area
      ++dropped_;
      return false;
    }
    Panel p;
    p.v = {v[0], v[1], v[2], v.size() == 4 ? v[3] : v[2]};
    mesh_.panels.push_back(p);
    return true;
  }

  int dropped() const { return dropped_; }

  // The grid structure is kept only when every grid panel made it.
  Mesh Finish(int rows, int cols, bool periodic, bool grid_complete) {
    if (grid_complete && rows > 0 && cols > 0) {
      mesh_.rows = rows;
      mesh_.cols = cols;
      mesh_.periodic_cols = periodic;
    }
    ComputePanelGeometry(mesh_);
    return std::move(mesh_);
  }

 private:
  using Key = std::array<long long, 3>;
  Mesh mesh_;
  std::map<Key, int> index_;
  int dropped_ = 0;
};

// A hull described by stations (x, aft to fore) each with the same number of points (half-breadth y >= 0, z in the
// mesh frame) from the waterline down to the keel, the last on the centreline. Builds both sides as one grid
// (starboard aft to fore, then port fore to aft: counter-clockwise from above) and closes an end of finite
// breadth with a flat ladder of panels, end_columns across. Used by the Wigley hull and the ship hulls; defined in
// hull_mesh.cc.
Mesh BuildTwoSidedHull(std::string name, const std::vector<double>& xs,
                       const std::vector<std::vector<Eigen::Vector2d>>& sec, int end_columns = 1);

// The edges of a mesh's panels, each once (lower vertex index first), with how the panels use it.
struct EdgeUse {
  int count = 0;
  int forward = 0;       // uses in the direction low index -> high index
  int panel = -1;        // a panel using it (for an open edge: the only one)
  int from = 0, to = 0;  // its direction in that panel
  std::array<int, 2> first{-1, -1};  // the first two panels using it, in panel order (-1: fewer)
};
std::map<std::pair<int, int>, EdgeUse> Edges(const Mesh& m);

// Vertex a lies on z = 0 within tol.
bool OnWaterplane(const Mesh& m, int a, double tol);

}  // namespace shipsim::panel::mesh_detail
