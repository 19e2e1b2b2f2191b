// Benchmark of the Rankine panel solver (not a test): for N = 1,000 .. 6,000 unknowns, the
// influence assembly, the LU factorisation, the solution operator and one time step, with GFLOP/s and memory, and
// the floors beside them measured in the same run: an Eigen/OpenBLAS LU of a random matrix of the same N, and the
// time to stream the factors (N^2 doubles) once at the memory bandwidth measured here, now.
//
//   bench_panel [--sizes 1000,2000,...] [--steps 40] [--json FILE] [--no-det] [--threads T]
//
// The goal: a time step <= 1.3x the streaming floor, and N = 3,000 steps in <= 20 ms.
//
// Then the same system in the deterministic mode (BoundarySystemOptions::deterministic: detla's fixed loops instead
// of OpenBLAS/LAPACKE, det_linalg.h): its factorisation, operator and steps, as ratios to the OpenBLAS path measured
// in the same run (a second table; --no-det leaves it out). --threads: the assembly's and detla's threads (default: all
// cores); with OPENBLAS_NUM_THREADS=1 and --threads 1 the two paths compare core for core.
#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "bench/read_bandwidth.h"
#include "rt_core/panel/bvp.h"
#include "rt_core/panel/mesh.h"
#include "rt_core/panel/time_domain.h"

namespace {
using namespace shipsim::panel;
using Clock = std::chrono::steady_clock;
using shipsim::bench::ReadBandwidth;

double Since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A floating hemisphere (radius 1 m) with a free surface sized so that body + free surface has about n unknowns.
std::pair<Mesh, Mesh> MeshesOfSize(int n) {
  const Mesh body = MakeHemisphere(1.0, 48, 16);
  FreeSurfaceSpec spec;
  spec.max_panel_m = 0.25;
  spec.growth = 1.1;
  double lo = 1.0, hi = 200.0;
  Mesh fs;
  for (int it = 0; it < 40; ++it) {
    spec.outer_distance_m = 0.5 * (lo + hi);
    spec.beach_width_m = 0.3 * spec.outer_distance_m;
    fs = MakeFreeSurface(body, spec);
    if (body.size() + fs.size() < n) lo = spec.outer_distance_m; else hi = spec.outer_distance_m;
    if (std::abs(body.size() + fs.size() - n) <= 48) break;
  }
  return {body, fs};
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes = {1000, 2000, 3000, 4000, 5000, 6000};
  int steps = 40;
  std::string json;
  bool det = true;
  int threads = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--sizes" && i + 1 < argc) {
      sizes.clear();
      for (std::string s = argv[++i]; !s.empty();) {
        const auto c = s.find(',');
        sizes.push_back(std::atoi(s.substr(0, c).c_str()));
        s = c == std::string::npos ? "" : s.substr(c + 1);
      }
    } else if (a == "--steps" && i + 1 < argc) {
      steps = std::atoi(argv[++i]);
    } else if (a == "--json" && i + 1 < argc) {
      json = argv[++i];
    } else if (a == "--no-det") {
      det = false;
    } else if (a == "--threads" && i + 1 < argc) {
      threads = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: bench_panel [--sizes N,N,...] [--steps K] [--json FILE] [--no-det] [--threads T]\n");
      return 2;
    }
  }
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::fprintf(stderr, "measuring memory bandwidth ...\n");
  const double bw1 = ReadBandwidth(std::size_t{1} << 29, 1, 5), bw = ReadBandwidth(std::size_t{1} << 29, hw, 5);
  std::printf("read bandwidth: %.1f GB/s (1 thread), %.1f GB/s (%d threads)\n", bw1 * 1e-9, bw * 1e-9, hw);
  std::printf("%6s %8s %8s %8s %9s %9s %8s %9s %9s %9s %7s %7s %8s\n", "N", "assem_s", "LU_s", "LUref_s", "LU_GF/s",
              "oper_s", "step_ms", "stepLU_ms", "floor_ms", "step_GB/s", "ratio", "ratioLU", "mem_MB");
  std::string out = "{\n  \"bandwidth_GBps_1thread\": " + std::to_string(bw1 * 1e-9) +
                    ",\n  \"bandwidth_GBps\": " + std::to_string(bw * 1e-9) + ",\n  \"rows\": [\n";
  std::string det_table;
  for (std::size_t si = 0; si < sizes.size(); ++si) {
    const auto [body, fs] = MeshesOfSize(sizes[si]);
    const int n = body.size() + fs.size();
    std::fprintf(stderr, "N = %d: assembling ...\n", n);
    BoundarySystemOptions o;
    o.mode = SolveMode::kLu;
    o.assembly_threads = threads > 0 ? threads : hw;
    auto sys = BoundarySystem::Build(body, fs, o);
    if (!sys) {
      std::fprintf(stderr, "%s\n", sys.error().c_str());
      return 1;
    }
    const auto timings_lu = sys->timings();
    // LU floor: the same factorisation of a random matrix of the same size
    Eigen::MatrixXd rnd = Eigen::MatrixXd::Random(n, n);
    rnd.diagonal().array() += n;
    auto t0 = Clock::now();
    Eigen::PartialPivLU<Eigen::MatrixXd> ref(rnd);
    const double lu_ref_s = Since(t0);
    rnd.resize(0, 0);
    TimeDomainOptions to;
    to.dt_s = 0.05;
    to.beach_nu_max_1ps = 3.0;
    const PrescribedMotion motion{2, 0.01, 3.13, 1.0};
    auto time_steps = [&](BoundarySystem system, double& mem_mb) {
      mem_mb = static_cast<double>(system.memory_bytes()) / 1e6;
      auto td = RankineTimeDomain::Create(body, fs, std::move(system), to);
      if (!td) {
        std::fprintf(stderr, "%s\n", td.error().c_str());
        std::exit(1);
      }
      if (!td->SetPrescribedMotion(motion)) std::exit(1);
      for (int k = 0; k < 3; ++k) td->Step();
      std::vector<double> ts;
      for (int k = 0; k < steps; ++k) {
        const auto s0 = Clock::now();
        td->Step();
        ts.push_back(Since(s0));
      }
      return std::pair{Median(ts), std::move(td->system())};
    };
    double mem_lu = 0, mem_op = 0;
    auto [step_lu, sys_back] = time_steps(std::move(*sys), mem_lu);
    sys_back.FormOperator();
    const double oper_s = sys_back.timings().operator_s;
    auto [step_op, unused] = time_steps(std::move(sys_back), mem_op);
    (void)unused;
    // the deterministic mode: the same meshes and options, detla instead of OpenBLAS
    double det_lu_s = 0, det_oper_s = 0, det_step_op = 0, det_step_lu = 0, det_gf = 0;
    if (det) {
      std::fprintf(stderr, "N = %d: deterministic mode ...\n", n);
      BoundarySystemOptions od = o;
      od.deterministic = true;
      auto dsys = BoundarySystem::Build(body, fs, od);
      if (!dsys) {
        std::fprintf(stderr, "%s\n", dsys.error().c_str());
        return 1;
      }
      det_lu_s = dsys->timings().factor_s;
      det_gf = 2.0 / 3.0 * std::pow(n, 3) / det_lu_s * 1e-9;
      double mem = 0;
      auto [dstep_lu, dsys_back] = time_steps(std::move(*dsys), mem);
      det_step_lu = dstep_lu;
      dsys_back.FormOperator();
      det_oper_s = dsys_back.timings().operator_s;
      auto [dstep_op, dunused] = time_steps(std::move(dsys_back), mem);
      (void)dunused;
      det_step_op = dstep_op;
      char line[300];
      std::snprintf(line, sizeof line, "%6d %8.2f %9.1f %8.2f %9.2f %8.2f %8.2f %8.2f %9.2f %9.2f %8.2f\n", n,
                    det_lu_s, det_gf, det_lu_s / timings_lu.factor_s, det_oper_s, det_oper_s / oper_s,
                    det_step_op * 1e3, det_step_op / step_op, det_step_lu * 1e3, det_step_lu / step_lu,
                    det_step_op / (8.0 * n * static_cast<double>(n) / bw));
      det_table += line;
    }
    const double floor_s = 8.0 * n * static_cast<double>(n) / bw;
    const double lu_gf = 2.0 / 3.0 * std::pow(n, 3) / timings_lu.factor_s * 1e-9;
    std::printf("%6d %8.2f %8.2f %8.2f %9.1f %9.2f %8.2f %9.2f %9.2f %9.1f %7.2f %7.2f %8.0f\n", n,
                timings_lu.assembly_s, timings_lu.factor_s, lu_ref_s, lu_gf, oper_s, step_op * 1e3, step_lu * 1e3,
                floor_s * 1e3, 8.0 * n * n / step_op * 1e-9, step_op / floor_s, step_lu / floor_s, mem_op);
    std::fflush(stdout);
    char row[900];
    std::snprintf(row, sizeof row,
                  "    {\"n\": %d, \"n_body\": %d, \"n_fs\": %d, \"assembly_s\": %.4f, \"lu_s\": %.4f, "
                  "\"lu_reference_s\": %.4f, \"lu_gflops\": %.2f, \"operator_s\": %.4f, \"step_operator_ms\": %.4f, "
                  "\"step_lu_ms\": %.4f, \"stream_floor_ms\": %.4f, \"ratio_operator\": %.3f, \"ratio_lu\": %.3f, "
                  "\"memory_operator_mode_MB\": %.1f, \"memory_lu_mode_MB\": %.1f, \"det_lu_s\": %.4f, "
                  "\"det_operator_s\": %.4f, \"det_step_operator_ms\": %.4f, \"det_step_lu_ms\": %.4f}%s\n",
                  n, body.size(), fs.size(), timings_lu.assembly_s, timings_lu.factor_s, lu_ref_s, lu_gf, oper_s,
                  step_op * 1e3, step_lu * 1e3, floor_s * 1e3, step_op / floor_s, step_lu / floor_s, mem_op, mem_lu,
                  det_lu_s, det_oper_s, det_step_op * 1e3, det_step_lu * 1e3, si + 1 < sizes.size() ? "," : "");
    out += row;
  }
  out += "  ]\n}\n";
  if (det) {
    std::printf("\ndeterministic mode (detla), x = ratio to the OpenBLAS path above:\n");
    std::printf("%6s %8s %9s %8s %9s %8s %8s %8s %9s %9s %8s\n", "N", "LU_s", "LU_GF/s", "LU_x", "oper_s", "oper_x",
                "step_ms", "step_x", "stepLU_ms", "stepLU_x", "ratio");
    std::fputs(det_table.c_str(), stdout);
  }
  if (!json.empty()) {
    if (FILE* f = std::fopen(json.c_str(), "w")) {
      std::fputs(out.c_str(), f);
      std::fclose(f);
    }
  }
  return 0;
}
