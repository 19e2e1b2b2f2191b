// Panel geometry: centroid, normal, area, diameter and second moments of a flat (projected) panel.
#include "rt_core/panel/mesh_types.h"

#include <algorithm>
#include <array>

#include "rt_core/panel/mesh_internal.h"

namespace shipsim::panel {

using Eigen::Vector3d;
using mesh_detail::VertexCount;

void ComputePanelGeometry(Mesh& mesh) {
  for (Panel& p : mesh.panels) {
    const int nv = VertexCount(p);
    std::array<Vector3d, 4> x;
    for (int k = 0; k < 4; ++k) x[k] = mesh.vertices[p.v[k]];
    double diameter = 0;
    for (int i = 0; i < nv; ++i) {
      for (int j = i + 1; j < nv; ++j) diameter = std::max(diameter, (x[i] - x[j]).norm());
    }
    p.diameter_m = diameter;
    // For a triangle (x3 == x2) the diagonals' cross product is the ordinary (x1 - x0) x (x2 - x0).
    const Vector3d cross = (x[2] - x[0]).cross(x[3] - x[1]);
    const double len = cross.norm();
    Vector3d mean = Vector3d::Zero();
    for (int k = 0; k < nv; ++k) mean += x[k];
    mean /= nv;
    if (!(len > 0)) {
      p.normal = Vector3d::Zero();
      p.area_m2 = 0;
      p.centroid = mean;
      p.second_moment.setZero();
      continue;
    }
    const Vector3d n = cross / len;
    p.normal = n;
    std::array<Vector3d, 4> q;  // projected on the mean plane
    for (int k = 0; k < 4; ++k) q[k] = x[k] - (x[k] - mean).dot(n) * n;
    // Fan of triangles from q0; signed areas along n keep a non-convex quad right.
    const int ntri = nv - 2;
    std::array<std::array<Vector3d, 3>, 2> tri;
    std::array<double, 2> area{};
    double total = 0;
    Vector3d first = Vector3d::Zero();
    for (int t = 0; t < ntri; ++t) {
      tri[t] = {q[0], q[t + 1], q[t + 2]};
      area[t] = 0.5 * (tri[t][1] - tri[t][0]).cross(tri[t][2] - tri[t][0]).dot(n);
      total += area[t];
      first += area[t] * (tri[t][0] + tri[t][1] + tri[t][2]) / 3.0;
    }
    p.area_m2 = total;
    p.centroid = total != 0 ? Vector3d(first / total) : mean;
    // Exact for each triangle: int u u^T dA = A/12 (sum_k u_k u_k^T + S S^T), u about the centroid, S = sum_k u_k.
    Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
    for (int t = 0; t < ntri; ++t) {
      Vector3d s = Vector3d::Zero();
      Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
      for (const auto& v : tri[t]) {
        const Vector3d u = v - p.centroid;
        s += u;
        sum += u * u.transpose();
      }
      j += area[t] / 12.0 * (sum + s * s.transpose());
    }
    p.second_moment = j;
  }
}

}  // namespace shipsim::panel
