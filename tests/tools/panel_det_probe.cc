// Probe for tests/tools/panel_det_dispatch_test.sh: the panel solver's path from the meshes to a time step's forces,
// hashed, so that runs under different CPU dispatch (glibc's hwcaps, OPENBLAS_CORETYPE) can be compared byte for
// byte. A hemisphere (radius 1 m, 16 x 6 panels) with its free surface, fixed, in a regular head wave (ka = 1,
// ramped over 3 s), 200 steps of RankineTimeDomain, once with BoundarySystemOptions::deterministic and once without.
//
// Output, one line each, "<name> <16 hex digits>" (FNV-1a 64 over the doubles' bytes):
//   mesh            body and free-surface vertices, centroids, normals, areas (dmath in the generators)
//   assembly        A and R (influence.cc's dmath::Atan2, dmath::Log)
//   det.operator    A^-1 R from detla
//   det.solution    every step's body_potential() and body_phi_t() (what the BoundarySystem returns)
//   det.forces      every step's disturbance_force() and froude_krylov_force(), as RankineTimeDomain gives them
//   det.live        the live coupling's answers at forward speed in a turning frame (live_worker.h: the free
//                   surface's semi-Lagrangian march on its spline, separable in deterministic mode)
//   blas.operator, blas.solution, blas.forces, blas.live: the same with Eigen on OpenBLAS/LAPACKE (and UMFPACK)
// and "<name>.step<k> <hex>" lines for the forces' hash after steps 1, 10, 100 (to see where a difference starts),
// and "glibc <hex>": glibc's own log, atan2, sin, cos over the same kind of arguments (what the set-up used before
// dmath), to show that the hwcaps switch changes glibc's results on this machine.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>

#include "rt_core/panel/bvp.h"
#include "rt_core/panel/drift.h"
#include "rt_core/panel/live_worker.h"
#include "rt_core/panel/mesh.h"
#include "rt_core/panel/time_domain.h"

namespace {
using namespace shipsim::panel;
using shipsim::WaveEnvironment;
using shipsim::WorkerResult;
using shipsim::WorkerSnapshot;

struct Fnv {
  uint64_t h = 0xcbf29ce484222325ull;
  void Add(double v) {
    const uint64_t b = std::bit_cast<uint64_t>(v);
    for (int i = 0; i < 8; ++i) h = (h ^ ((b >> (8 * i)) & 0xff)) * 0x100000001b3ull;
  }
  template <class M>
  void AddAll(const M& m) {
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i) Add(m(i, j));
  }
};

void Print(const char* name, const Fnv& f) { std::printf("%s %016llx\n", name, static_cast<unsigned long long>(f.h)); }

int Run(const Mesh& body, const Mesh& fs, bool deterministic) {
  const char* p = deterministic ? "det" : "blas";
  BoundarySystemOptions bo;
  bo.deterministic = deterministic;
  auto sys = BoundarySystem::Build(body, fs, bo);
  if (!sys) {
    std::fprintf(stderr, "panel_det_probe: %s\n", sys.error().c_str());
    return 1;
  }
  Fnv op;
  op.AddAll(sys->solution_operator());
  char name[64];
  std::snprintf(name, sizeof name, "%s.operator", p);
  Print(name, op);
  TimeDomainOptions o;
  o.dt_s = 2 * std::numbers::pi / std::sqrt(9.81) / 40;  // ka = 1, 40 steps per period
  o.beach_nu_max_1ps = std::sqrt(9.81);
  auto td = RankineTimeDomain::Create(body, fs, std::move(*sys), o);
  if (!td) {
    std::fprintf(stderr, "panel_det_probe: %s\n", td.error().c_str());
    return 1;
  }
  td->SetIncidentWave({0.05, std::sqrt(9.81), std::numbers::pi, 0.0, 3.0});
  // the mean drift of eq. (9) on the same state: its set-up (the surface fits, the waterline operator) and every
  // step's terms are on the path from the mesh to the forces the worker will feed back
  auto drift = DriftIntegrator::Create(body, *td);
  if (!drift) {
    std::fprintf(stderr, "panel_det_probe: %s\n", drift.error().c_str());
    return 1;
  }
  DriftTerms terms;
  Fnv sol, forces, drift_hash;
  for (int k = 1; k <= 200; ++k) {
    td->Step();
    sol.AddAll(td->body_potential());
    sol.AddAll(td->body_phi_t());
    forces.AddAll(td->disturbance_force());
    forces.AddAll(td->froude_krylov_force());
    drift->Evaluate(*td, terms);
    for (int i = 0; i < DriftTerms::kCount; ++i) drift_hash.AddAll(terms[i]);
    if (k == 1 || k == 10 || k == 100) {
      std::snprintf(name, sizeof name, "%s.forces.step%d", p, k);
      Print(name, forces);
    }
  }
  std::snprintf(name, sizeof name, "%s.solution", p);
  Print(name, sol);
  std::snprintf(name, sizeof name, "%s.forces", p);
  Print(name, forces);
  std::snprintf(name, sizeof name, "%s.drift", p);
  Print(name, drift_hash);
  std::printf("%s.heave_force_N %.17g\n", p, td->disturbance_force()(2) + td->froude_krylov_force()(2));
  return 0;
}

// The live coupling's path at forward speed in the maneuvering frame (live_worker.h: the semi-Lagrangian free
// surface and its spline, the m-terms, the drift at speed): a hemisphere free in heave at Fn 0.3 turning in oblique
// waves, 60 snapshots; the answers hashed.
int RunLive(bool deterministic) {
  const char* p = deterministic ? "det" : "blas";
  const double g = 9.81, pi = std::numbers::pi;
  const Mesh body = MakeHemisphere(1.0, 12, 4);
  LiveWorkerSettings ls;
  WaveResponseSettings& w = ls.wave;
  w.omega_radps = std::sqrt(g);
  w.direction_rad = 0.8 * pi;
  w.amplitude_m = 0.05;
  w.panels_per_wavelength = 6;
  w.panels_per_short_wavelength = 0;
  w.domain_wavelengths = 1.5;
  w.beach_wavelengths = 0.6;
  w.forward_speed_mps = 0.3 * std::sqrt(g);
  w.free = true;
  w.motion.mass.diagonal() << 2146, 2146, 2146, 500, 500, 500;
  w.motion.restoring(2, 2) = 1025.0 * g * pi;
  w.motion.free = {false, false, true, false, false, false};
  w.system.deterministic = deterministic;
  const double we = EncounterFrequency(w.omega_radps, w.direction_rad, w.forward_speed_mps, g);
  ls.dt_s = 2 * pi / we / 20;
  ls.ramp_periods = 1;
  auto lw = LiveWorker::Create(body, ls);
  if (!lw) {
    std::fprintf(stderr, "panel_det_probe: %s\n", lw.error().c_str());
    return 1;
  }
  WaveEnvironment sea;
  sea.height_m = 0.1, sea.period_s = 2 * pi / w.omega_radps, sea.direction_rad = 0.2 * pi;
  Fnv h;
  WorkerResult r;
  for (int n = 0; n <= 60; ++n) {
    WorkerSnapshot s;
    s.t_s = n * ls.dt_s;
    s.u_mps = w.forward_speed_mps, s.v_mps = 0.02, s.r_radps = 0.05;
    s.psi_rad = s.r_radps * s.t_s;
    s.x_m = s.u_mps * s.t_s;  // (the track's exactness does not matter here: the same snapshots in every run)
    s.waves = sea;
    (*lw)->Compute(s, &r);
    h.AddAll(r.wave_forces);
    for (double m : r.motions) h.Add(m);
  }
  char name[64];
  std::snprintf(name, sizeof name, "%s.live", p);
  Print(name, h);
  return 0;
}

}  // namespace

// glibc's functions (deliberately <cmath>'s here), over arguments like the influence integrals' and the meshes'
Fnv GlibcHash() {
  Fnv f;
  double x = 0.1;
  for (int i = 0; i < 200000; ++i) {
    x = std::fmod(x * 1.618033988749895 + 0.1234567, 7.0) - 3.5;
    f.Add(std::log(1.0 + std::fabs(x) * 3.1));
    f.Add(std::atan2(x, 1.3));
    f.Add(std::sin(x));
    f.Add(std::cos(x));
  }
  return f;
}

int main() {
  Print("glibc", GlibcHash());
  const Mesh body = MakeHemisphere(1.0, 16, 6);
  FreeSurfaceSpec spec;
  spec.outer_distance_m = 8.0;
  spec.max_panel_m = 0.5;
  spec.beach_width_m = 3.0;
  const Mesh fs = MakeFreeSurface(body, spec);
  Fnv mesh;
  for (const Mesh* m : {&body, &fs}) {
    for (const auto& v : m->vertices) mesh.AddAll(v);
    for (const Panel& q : m->panels) {
      mesh.AddAll(q.centroid);
      mesh.AddAll(q.normal);
      mesh.Add(q.area_m2);
      mesh.AddAll(q.second_moment);
    }
  }
  Print("mesh", mesh);
  Eigen::MatrixXd a, r;
  AssembleBoundaryMatrices(body, fs, 4.0, 2, a, r);
  Fnv asm_hash;
  asm_hash.AddAll(a);
  asm_hash.AddAll(r);
  Print("assembly", asm_hash);
  if (int rc = Run(body, fs, true)) return rc;
  if (int rc = Run(body, fs, false)) return rc;
  if (int rc = RunLive(true)) return rc;
  return RunLive(false);
}
