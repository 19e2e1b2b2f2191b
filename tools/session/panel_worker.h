// The live panel coupling's set-up for `shipsim run` (a scenario's `seakeeping.panel:` section, config/config.h
// PanelCouplingSpec): the hull mesh from the ship file, the body's mass, restoring and roll damping as `shipsim
// panel drift` builds them, the free surface sized for the scenario's initial (design) wave at the approach speed,
// the system assembled and factorised - all before the loop starts, with progress on stderr - and the loop's blend
// settings. docs/live_coupling.md.
#pragma once

#include <expected>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/config.h"
#include "rt_core/loop/loop_config.h"
#include "rt_core/panel/live_worker.h"
#include "tools/commands/panel_mesh_command.h"
#include "tools/session/panel_cache.h"

namespace shipsim::tools {

struct PanelWorkerSetup {
  std::unique_ptr<panel::LiveWorker> worker;
  std::unique_ptr<PanelMeshResult> body;  // the hull mesh and its facts (for the wave-pattern writer)
  nlohmann::json facts;  // what was built: panels, time step, design wave and encounter frequency, set-up time
};

// `deterministic`: CPU-independent linear algebra (detla), as the loop's deterministic mode needs for bits that do
// not depend on the CPU. `say`: progress and notes, one line each. Errors: text naming what failed.
// `snapshot_times_s`: loop times of wave-pattern snapshots (LiveWorkerSettings::snapshot_times_s).
// `cache`: where the factorised system is kept between starts (panel_cache.h; an empty dir: none). The facts
// say `system_cache` (off, hit, miss, unusable) and `system_cache_file`.
std::expected<PanelWorkerSetup, std::string> BuildPanelWorker(const config::Scenario& sc, bool deterministic,
                                                              const std::function<void(const std::string&)>& say,
                                                              std::vector<double> snapshot_times_s = {},
                                                              const PanelCache& cache = {});

// The loop's settings for the blended coupling with the panel worker (kBlend, its fade and staleness).
void ApplyPanelCoupling(const config::PanelCouplingSpec& p, LoopConfig* lc);

}  // namespace shipsim::tools
