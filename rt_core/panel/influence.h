// Influence coefficients of a flat constant-strength panel: the Rankine source and normal dipole integrals
//   S(x) = int_P dS / |x - xi|,        D(x) = int_P d/dn_xi (1 / |x - xi|) dS = int_P n.(x - xi) / |x - xi|^3 dS,
// (no 1/(4 pi)), exact for the flat (projected) polygon near the panel, by multipole expansion (monopole +
// second moments) far from it. D is the solid angle the panel subtends at x, positive on the side its normal
// points to; on the panel's own plane it is 0 (the principal value: the free term of Green's identity carries the
// jump).
//
// Exact formulas: the solid angle of each fan triangle by Van Oosterom & Strackee (1983, IEEE Trans. Biomed. Eng.
// 30:125), and S = sum_edges d_e ln((r_a + r_b + l_e) / (r_a + r_b - l_e)) - h D (the edge form of Newman 1986,
// J. Ship Res. 30:215, for a polygon). Both are checked against adaptive quadrature in the tests.
#pragma once

#include <Eigen/Core>

#include "rt_core/panel/mesh.h"

namespace shipsim::panel {

struct Influence {
  double source = 0;  // S
  double dipole = 0;  // D
};

// Exact flat-panel integrals at x. At the panel's own centroid (or anywhere on its plane) D is 0: the principal value.
Influence PanelInfluenceExact(const Mesh& mesh, const Panel& panel, const Eigen::Vector3d& x);

// Monopole + second-moment expansion about the centroid: relative error O((d/R)^3) (O((d/R)^4) for centrally
// symmetric panels, whose third moments vanish).
Influence PanelInfluenceMultipole(const Panel& panel, const Eigen::Vector3d& x);

// Exact when |x - centroid| < far_ratio * diameter, multipole beyond.
inline Influence PanelInfluence(const Mesh& mesh, const Panel& panel, const Eigen::Vector3d& x, double far_ratio) {
  const double r2 = (x - panel.centroid).squaredNorm();
  const double lim = far_ratio * panel.diameter_m;
  return r2 < lim * lim ? PanelInfluenceExact(mesh, panel, x) : PanelInfluenceMultipole(panel, x);
}

}  // namespace shipsim::panel
