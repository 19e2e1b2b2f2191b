#include "rt_core/panel/influence.h"

#include <array>
#include <cmath>

#include "rt_core/det_math.h"

namespace shipsim::panel {
namespace {

// Solid angle of the triangle (a, b, c) seen from x, positive when x is on the side of (b - a) x (c - a).
double TriangleSolidAngle(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const Eigen::Vector3d& c) {
  const Eigen::Vector3d r1 = a - x, r2 = b - x, r3 = c - x;
  const double l1 = r1.norm(), l2 = r2.norm(), l3 = r3.norm();
  const double num = r1.dot(r2.cross(r3));
  const double den = l1 * l2 * l3 + r1.dot(r2) * l3 + r1.dot(r3) * l2 + r2.dot(r3) * l1;
  // num = -2 A h for x at height h on the normal side: the solid angle is -2 atan2(num, den)
  return -2.0 * dmath::Atan2(num, den);
}

}  // namespace

Influence PanelInfluenceExact(const Mesh& mesh, const Panel& panel, const Eigen::Vector3d& x) {
  const Eigen::Vector3d& n = panel.normal;
  const Eigen::Vector3d& c = panel.centroid;
  const int nv = panel.v[3] == panel.v[2] ? 3 : 4;
  std::array<Eigen::Vector3d, 4> p;
  for (int k = 0; k < nv; ++k) {
    const Eigen::Vector3d& v = mesh.vertices[static_cast<std::size_t>(panel.v[static_cast<std::size_t>(k)])];
    p[static_cast<std::size_t>(k)] = v - (v - c).dot(n) * n;  // onto the panel plane
  }
  const double h = (x - c).dot(n);
  Influence out;
  const double tiny = 1e-12 * panel.diameter_m;
  if (std::abs(h) > tiny) {
    double omega = 0;
    for (int k = 1; k + 1 < nv; ++k)
      omega += TriangleSolidAngle(x, p[0], p[static_cast<std::size_t>(k)], p[static_cast<std::size_t>(k + 1)]);
    out.dipole = omega;
  }
  const Eigen::Vector3d xp = x - h * n;  // projection of x on the plane
  double s = 0;
  for (int k = 0; k < nv; ++k) {
    const Eigen::Vector3d& a = p[static_cast<std::size_t>(k)];
    const Eigen::Vector3d& b = p[static_cast<std::size_t>((k + 1) % nv)];
    const Eigen::Vector3d e = b - a;
    const double l = e.norm();
    if (l <= tiny) continue;
    const Eigen::Vector3d m = (e / l).cross(n);  // in-plane outward normal of the edge (counter-clockwise panel)
    const double d = (a - xp).dot(m);            // > 0 when the projection is on the panel's side of the edge
    if (std::abs(d) <= tiny) continue;           // on the edge line: the term vanishes
    const double ra = (x - a).norm(), rb = (x - b).norm();
    s += d * dmath::Log((ra + rb + l) / (ra + rb - l));
  }
  out.source = s - h * out.dipole;
  return out;
}

Influence PanelInfluenceMultipole(const Panel& panel, const Eigen::Vector3d& x) {
  const Eigen::Vector3d r = x - panel.centroid;
  const double r2 = r.squaredNorm();
  const double inv_r = 1.0 / std::sqrt(r2);
  const double inv_r3 = inv_r / r2, inv_r5 = inv_r3 / r2, inv_r7 = inv_r5 / r2;
  const Eigen::Matrix3d& q = panel.second_moment;
  const double tr = q.trace();
  const double rqr = r.dot(q * r);
  const double nr = panel.normal.dot(r);
  const double a = panel.area_m2;
  Influence out;
  // 1/|r - s| = 1/r + s.r/r^3 + 1/2 s_a s_b (3 r_a r_b - r^2 d_ab) / r^5 + ...; first moments vanish at the centroid
  out.source = a * inv_r + 0.5 * (3.0 * rqr * inv_r5 - tr * inv_r3);
  // n.(r - s)/|r - s|^3: second derivatives of g(r) = n.r/r^3 contracted with Q / 2; Q n = 0 for a flat panel
  const double qn_r = r.dot(q * panel.normal);
  out.dipole = a * nr * inv_r3 + 0.5 * (-6.0 * qn_r * inv_r5 - 3.0 * nr * tr * inv_r5 + 15.0 * nr * rqr * inv_r7);
  return out;
}

}  // namespace shipsim::panel
