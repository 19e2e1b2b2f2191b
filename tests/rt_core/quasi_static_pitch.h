// A body pitched quasi-statically in calm water about TimeDomainOptions::reference_point, for the exact identity of
// eq. (9)'s rotation terms (panel_drift_test.cc on the Wigley hull, panel_s175_drift_test.cc on the S-175): buoyancy
// stays vertical, so the waterline term and the first-order hydrostatic term must cancel horizontally, each being
// rho g a5^2 (M_wp - x_r A_wp), the waterplane's first moment and area taken from the waterline polygon
// (WaterlineLoop), independently of the panels. The motion is slow, so that the radiated waves' share of the
// relative elevation is negligible beside a5 (x - x_r). No gtest here: errors come back as text.
#pragma once

#include <cstddef>
#include <expected>
#include <string>
#include <utility>
#include <vector>

#include "rt_core/panel/bvp.h"
#include "rt_core/panel/drift.h"
#include "rt_core/panel/free_surface_mesh.h"
#include "rt_core/panel/mesh.h"
#include "rt_core/panel/time_domain.h"

namespace shipsim::testing {

struct QuasiStaticPitch {
  panel::DriftTerms terms;  // eq. (9) after the last step
  double a5_rad = 0;        // the pitch then
  double expected_fx_n = 0;  // rho g a5^2 (M_wp - x_r A_wp): hydrostatic_n1's Fx, and minus the waterline term's
};

// `steps` steps of xi_5 = amplitude sin(omega t) about o.reference_point (rho, g: o's), then eq. (9).
inline std::expected<QuasiStaticPitch, std::string> RunQuasiStaticPitch(const panel::Mesh& body,
                                                                        const panel::Mesh& fs,
                                                                        const panel::TimeDomainOptions& o,
                                                                        double amplitude, double omega_radps,
                                                                        int steps) {
  auto sys = panel::BoundarySystem::Build(body, fs);
  if (!sys) return std::unexpected("BoundarySystem: " + sys.error());
  auto td = panel::RankineTimeDomain::Create(body, fs, std::move(*sys), o);
  if (!td) return std::unexpected("RankineTimeDomain: " + td.error());
  panel::PrescribedMotion m;
  m.mode = 4;
  m.amplitude = amplitude;
  m.omega_radps = omega_radps;
  if (auto r = td->SetPrescribedMotion(m); !r) return std::unexpected("SetPrescribedMotion: " + r.error());
  auto d = panel::DriftIntegrator::Create(body, *td);
  if (!d) return std::unexpected("DriftIntegrator: " + d.error());
  for (int k = 0; k < steps; ++k) td->Step();
  QuasiStaticPitch q;
  d->Evaluate(*td, q.terms);
  q.a5_rad = td->position()(4);
  double area = 0, first_moment = 0;
  const std::vector<int> loop = panel::WaterlineLoop(body);
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Eigen::Vector3d& p = body.vertices[static_cast<std::size_t>(loop[i])];
    const Eigen::Vector3d& r = body.vertices[static_cast<std::size_t>(loop[(i + 1) % loop.size()])];
    const double cr = p.x() * r.y() - r.x() * p.y();
    area += 0.5 * cr;
    first_moment += cr * (p.x() + r.x()) / 6.0;
  }
  q.expected_fx_n = o.rho_kgpm3 * o.g_mps2 * q.a5_rad * q.a5_rad * (first_moment - o.reference_point.x() * area);
  return q;
}

}  // namespace shipsim::testing
