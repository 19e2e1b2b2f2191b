#include "tools/session/worker_faults.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

namespace shipsim::tools {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// the kinds by their names on the command line and in the report
constexpr struct {
  const char* name;
  InjectedFault kind;
} kKinds[] = {{"nan", InjectedFault::kNan},
              {"diverge", InjectedFault::kDiverge},
              {"throw", InjectedFault::kThrow},
              {"stall", InjectedFault::kStall}};

const char* KindName(InjectedFault k) {
  for (const auto& e : kKinds)
    if (e.kind == k) return e.name;
  return "?";
}

// a number of seconds, optionally followed by "s"
std::expected<double, std::string> Seconds(std::string_view t, std::string_view what) {
  std::string_view n = t;
  if (!n.empty() && n.back() == 's') n.remove_suffix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(n.data(), n.data() + n.size(), v);
  if (n.empty() || ec != std::errc() || end != n.data() + n.size() || !std::isfinite(v))
    return std::unexpected(fmt::format("{} '{}' is not a number of seconds", what, t));
  if (v < 0) return std::unexpected(fmt::format("{} '{}' is negative", what, t));
  return v;
}
}  // namespace

std::expected<WorkerFaultSpec, std::string> ParseWorkerFault(std::string_view text) {
  const auto fail = [&](const std::string& why) {
    return std::unexpected(fmt::format("--worker-fault '{}': {} (KIND@START[:DURATION], seconds; KIND nan, diverge, "
                                       "throw or stall; e.g. throw@30:8, stall@40:3)",
                                       text, why));
  };
  WorkerFaultSpec f;
  f.text = std::string(text);
  const size_t at = text.find('@');
  if (at == std::string_view::npos) return fail("no '@START'");
  const std::string_view kind = text.substr(0, at);
  const auto* known = std::find_if(std::begin(kKinds), std::end(kKinds), [&](const auto& e) { return kind == e.name; });
  if (known == std::end(kKinds)) return fail(fmt::format("unknown kind '{}'", kind));
  f.kind = known->kind;
  std::string_view rest = text.substr(at + 1);
  const size_t colon = rest.find(':');
  const auto start = Seconds(rest.substr(0, colon), "START");
  if (!start) return fail(start.error());
  f.start_s = *start;
  f.duration_s = kInf;
  if (colon != std::string_view::npos) {
    const auto d = Seconds(rest.substr(colon + 1), "DURATION");
    if (!d) return fail(d.error());
    if (*d == 0) return fail("DURATION is zero");
    f.duration_s = *d;
  } else if (f.kind == InjectedFault::kStall) {
    return fail("a stall needs its DURATION (wall-clock seconds)");
  }
  return f;
}

FaultInjectingWorker::FaultInjectingWorker(SeakeepingWorker* inner, std::vector<WorkerFaultSpec> faults,
                                           const seakeeping::DisturbanceWaveSource* disturbance,
                                           const std::atomic<bool>* stop)
    : inner_(inner),
      faults_(std::move(faults)),
      disturbance_(disturbance),
      stop_(stop),
      injected_(faults_.size(), 0),
      stalled_(faults_.size(), false) {}

void FaultInjectingWorker::Compute(const WorkerSnapshot& s, WorkerResult* r) {
  // a stall comes first (the snapshot waits, then is answered as ever); then a throw replaces the answer
  for (size_t i = 0; i < faults_.size(); ++i) {
    const WorkerFaultSpec& f = faults_[i];
    if (f.kind != InjectedFault::kStall || stalled_[i] || s.t_s < f.start_s) continue;
    stalled_[i] = true;
    ++injected_[i];
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(f.duration_s);
    while (std::chrono::steady_clock::now() < until && !(stop_ && stop_->load(std::memory_order_acquire)))
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const auto active = [&](const WorkerFaultSpec& f) { return s.t_s >= f.start_s && s.t_s < f.start_s + f.duration_s; };
  for (size_t i = 0; i < faults_.size(); ++i) {
    if (faults_[i].kind == InjectedFault::kThrow && active(faults_[i])) {
      ++injected_[i];
      throw std::runtime_error(fmt::format("injected fault {} at t = {} s", faults_[i].text, s.t_s));
    }
  }
  inner_->Compute(s, r);
  for (size_t i = 0; i < faults_.size(); ++i) {
    const WorkerFaultSpec& f = faults_[i];
    if (!active(f)) continue;
    // both marked usable, and not dropped: a solver that believes its answer (kWorkerRestarted, if set, stays true)
    if (f.kind == InjectedFault::kNan) {
      r->wave_forces(1) = std::numeric_limits<double>::quiet_NaN();
      r->status &= ~(kWorkerNotReady | kWorkerDiverged);
      ++injected_[i];
    } else if (f.kind == InjectedFault::kDiverge) {
      const double g = 1e5 * std::pow(4.0, static_cast<double>(injected_[i]));
      r->wave_forces += Vector4d(g, g, g, 100 * g);
      r->status &= ~(kWorkerNotReady | kWorkerDiverged);
      ++injected_[i];
    }
  }
}

bool FaultInjectingWorker::LatestDisturbance(seakeeping::DisturbanceGrid* out) const {
  return disturbance_ && disturbance_->LatestDisturbance(out);
}

nlohmann::json FaultInjectingWorker::Report() const {
  nlohmann::json a = nlohmann::json::array();
  for (size_t i = 0; i < faults_.size(); ++i) {
    const WorkerFaultSpec& f = faults_[i];
    nlohmann::json j = {{"spec", f.text}, {"kind", KindName(f.kind)}, {"start_s", f.start_s},
                        {"injected", injected_[i]}};
    j["duration_s"] = std::isfinite(f.duration_s) ? nlohmann::json(f.duration_s) : nlohmann::json(nullptr);
    a.push_back(std::move(j));
  }
  return a;
}

}  // namespace shipsim::tools
