// Quality checks of a body mesh (see mesh_quality.h): shape, topology, and each normal's sense by ray casting.
#include "rt_core/panel/mesh_quality.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "rt_core/panel/free_surface_mesh.h"
#include "rt_core/panel/mesh_internal.h"

namespace shipsim::panel {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using mesh_detail::VertexCount;

double AspectRatio(const Mesh& m, const Panel& p) {
  const auto& x = m.vertices;
  if (!(p.area_m2 > 0)) return std::numeric_limits<double>::infinity();
  if (VertexCount(p) == 3) {
    double e = 0;
    for (int k = 0; k < 3; ++k) e = std::max(e, (x[p.v[(k + 1) % 3]] - x[p.v[k]]).norm());
    return e * e / (2.0 * p.area_m2);  // longest edge over the height onto it
  }
  const Vector3d m1 = 0.5 * (x[p.v[0]] + x[p.v[1]]) - 0.5 * (x[p.v[2]] + x[p.v[3]]);
  const Vector3d m2 = 0.5 * (x[p.v[1]] + x[p.v[2]]) - 0.5 * (x[p.v[3]] + x[p.v[0]]);
  const double l = std::max(m1.norm(), m2.norm());
  return l * l / p.area_m2;
}

// Moller-Trumbore: distance along the ray to the triangle, or -1.
double RayTriangle(const Vector3d& o, const Vector3d& d, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const Vector3d e1 = b - a, e2 = c - a;
  const Vector3d pv = d.cross(e2);
  const double det = e1.dot(pv);
  if (std::abs(det) < 1e-300) return -1;
  const double inv = 1.0 / det;
  const Vector3d tv = o - a;
  const double u = tv.dot(pv) * inv;
  if (u < 0 || u > 1) return -1;
  const Vector3d qv = tv.cross(e1);
  const double v = d.dot(qv) * inv;
  if (v < 0 || u + v > 1) return -1;
  return e2.dot(qv) * inv;
}

// A bounding-volume hierarchy over the body's triangles, so that the orientation check costs N log N, not N^2.
class TriangleTree {
 public:
  TriangleTree(const Mesh& m, std::vector<std::array<int, 3>> tris, std::vector<int> owner)
      : m_(m), tris_(std::move(tris)), owner_(std::move(owner)) {
    order_.resize(tris_.size());
    for (size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int>(i);
    centre_.resize(tris_.size());
    for (size_t i = 0; i < tris_.size(); ++i) {
      centre_[i] = (m_.vertices[tris_[i][0]] + m_.vertices[tris_[i][1]] + m_.vertices[tris_[i][2]]) / 3.0;
    }
    if (!tris_.empty()) Build(0, static_cast<int>(tris_.size()));
  }

  // Crossings of the ray o + t d, t > 0, with the triangles of every panel but `skip`.
  int Crossings(const Vector3d& o, const Vector3d& d, int skip) const {
    if (nodes_.empty()) return 0;
    const Vector3d inv = d.cwiseInverse();
    int hits = 0;
    std::vector<int> stack{0};
    while (!stack.empty()) {
      const Node& n = nodes_[stack.back()];
      stack.pop_back();
      if (!Hits(n.box, o, inv)) continue;
      if (n.left < 0) {
        for (int k = n.first; k < n.first + n.count; ++k) {
          const int t = order_[k];
          if (owner_[t] == skip) continue;
          const auto& v = tris_[t];
          if (RayTriangle(o, d, m_.vertices[v[0]], m_.vertices[v[1]], m_.vertices[v[2]]) > 0) ++hits;
        }
      } else {
        stack.push_back(n.left);
        stack.push_back(n.right);
      }
    }
    return hits;
  }

 private:
  struct Node {
    Eigen::AlignedBox3d box;
    int left = -1, right = -1, first = 0, count = 0;
  };

  static bool Hits(const Eigen::AlignedBox3d& b, const Vector3d& o, const Vector3d& inv) {
    double t0 = 0, t1 = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      double lo = (b.min()[a] - o[a]) * inv[a], hi = (b.max()[a] - o[a]) * inv[a];
      if (lo > hi) std::swap(lo, hi);
      t0 = std::max(t0, lo);
      t1 = std::min(t1, hi);
    }
    return t0 <= t1 * (1 + 1e-12) + 1e-12;
  }

  int Build(int first, int count) {
    const int index = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    Eigen::AlignedBox3d box, centres;
    for (int k = first; k < first + count; ++k) {
      for (int v : tris_[order_[k]]) box.extend(m_.vertices[v]);
      centres.extend(centre_[order_[k]]);
    }
    // a little slack: the ray test must not lose a triangle lying flat in the box's face
    const Vector3d pad = Vector3d::Constant(1e-9 * (1 + box.diagonal().norm()));
    box.extend(Vector3d(box.min() - pad));
    box.extend(Vector3d(box.max() + pad));
    nodes_[index].box = box;
    if (count <= 4) {
      nodes_[index].first = first;
      nodes_[index].count = count;
      return index;
    }
    int axis = 0;
    centres.diagonal().maxCoeff(&axis);
    const int mid = first + count / 2;
    std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count,
                     [&](int a, int b) { return centre_[a][axis] < centre_[b][axis]; });
    const int left = Build(first, mid - first);
    const int right = Build(mid, first + count - mid);
    nodes_[index].left = left;
    nodes_[index].right = right;
    return index;
  }

  const Mesh& m_;
  std::vector<std::array<int, 3>> tris_;
  std::vector<int> owner_;
  std::vector<int> order_;
  std::vector<Vector3d> centre_;
  std::vector<Node> nodes_;
};

}  // namespace

using mesh_detail::Edges;
using mesh_detail::FormatNumber;
using mesh_detail::OnWaterplane;

MeshQuality CheckQuality(const Mesh& body, double max_aspect_ratio) {
  MeshQuality q;
  constexpr double kTol = 1e-9;
  if (body.panels.empty()) {
    q.problems.push_back("the mesh has no panels");
    return q;
  }
  q.min_area_m2 = std::numeric_limits<double>::infinity();
  int zero_area = 0, too_long = 0, worst = -1;
  for (int i = 0; i < body.size(); ++i) {
    const Panel& p = body.panels[i];
    q.min_area_m2 = std::min(q.min_area_m2, p.area_m2);
    q.max_area_m2 = std::max(q.max_area_m2, p.area_m2);
    if (!(p.area_m2 > 0)) ++zero_area;
    const double ar = AspectRatio(body, p);
    if (ar > max_aspect_ratio) ++too_long;
    if (ar > q.max_aspect_ratio) {
      q.max_aspect_ratio = ar;
      worst = i;
    }
    if (p.diameter_m > 0 && p.area_m2 > 0) {
      for (int k = 0; k < VertexCount(p); ++k) {
        const double off = std::abs((body.vertices[p.v[k]] - p.centroid).dot(p.normal));
        q.max_non_planarity = std::max(q.max_non_planarity, off / p.diameter_m);
      }
    }
  }
  if (zero_area > 0) q.problems.push_back(std::to_string(zero_area) + " panels of zero area");
  if (too_long > 0) {
    q.problems.push_back(std::to_string(too_long) + " panels with an aspect ratio above " + FormatNumber(max_aspect_ratio) +
                         " (largest " + FormatNumber(q.max_aspect_ratio) + ", panel " + std::to_string(worst) + ")");
  }
  // Topology: every edge used by two panels in opposite directions, except the waterline.
  int non_manifold = 0, flipped_edges = 0, holes = 0;
  std::vector<std::pair<Vector2d, Vector2d>> waterline;  // open edges on z = 0, for the even-odd test below
  for (const auto& [key, e] : Edges(body)) {
    if (e.count > 2) ++non_manifold;
    if (e.count == 2 && e.forward != 1) ++flipped_edges;
    if (e.count == 1) {
      if (OnWaterplane(body, e.from, kTol) && OnWaterplane(body, e.to, kTol)) {
        waterline.emplace_back(body.vertices[e.from].head<2>(), body.vertices[e.to].head<2>());
      } else {
        ++holes;
      }
    }
  }
  if (non_manifold > 0) q.problems.push_back(std::to_string(non_manifold) + " edges shared by more than two panels");
  if (flipped_edges > 0) {
    q.problems.push_back(std::to_string(flipped_edges) +
                         " edges whose two panels run it the same way (inconsistent orientation)");
  }
  if (holes > 0) q.problems.push_back(std::to_string(holes) + " open edges below the waterline (a hole in the mesh)");
  const bool one_loop = !WaterlineLoop(body, kTol).empty();
  q.closed_waterline = one_loop && holes == 0;
  if (!one_loop) q.problems.push_back("the open edges on z = 0 do not form one closed waterline");
  // Orientation: parity of a ray cast from just off each centroid along the normal, against the body's triangles
  // and the waterplane inside the waterline. Independent of the other panels' orientation. The direction is tilted
  // by a tiny fixed amount so that a ray of a symmetric mesh does not run exactly through an edge.
  const Vector3d tilt(0.7e-4, 1.3e-4, 0.3e-4);
  std::vector<std::array<int, 3>> tris;
  std::vector<int> tri_panel;
  for (int i = 0; i < body.size(); ++i) {
    const auto& v = body.panels[i].v;
    tris.push_back({v[0], v[1], v[2]});
    tri_panel.push_back(i);
    if (v[3] != v[2]) {
      tris.push_back({v[0], v[2], v[3]});
      tri_panel.push_back(i);
    }
  }
  const TriangleTree tree(body, std::move(tris), std::move(tri_panel));
  int first_inward = -1;
  for (int i = 0; i < body.size(); ++i) {
    const Panel& p = body.panels[i];
    if (!(p.area_m2 > 0)) continue;
    const Vector3d d = (p.normal + tilt).normalized();
    const Vector3d o = p.centroid + 1e-6 * p.diameter_m * d;
    int crossings = tree.Crossings(o, d, i);
    if (o.z() < 0 && d.z() > 0) {
      const Vector2d s = (o + (-o.z() / d.z()) * d).head<2>();
      bool inside = false;
      for (const auto& [a, b] : waterline) {
        if ((a.y() > s.y()) != (b.y() > s.y()) && s.x() < a.x() + (s.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x())) {
          inside = !inside;
        }
      }
      if (inside) ++crossings;
    }
    if (crossings % 2 == 1) {
      ++q.inward_normals;
      if (first_inward < 0) first_inward = i;
    }
  }
  if (q.inward_normals > 0) {
    q.problems.push_back(std::to_string(q.inward_normals) +
                         " panels with the normal pointing into the body (first: panel " +
                         std::to_string(first_inward) + ")");
  }
  return q;
}

}  // namespace shipsim::panel
