// The waves a seakeeping solver adds to the incident sea round the ship - the diffracted and radiated waves of the
// live panel solver (rt_core/panel/live_worker.h) - on a grid a publisher can read while the solver's thread writes
// it: the DDS bridge adds them to the sea state's elevation in WaveField (bridge/dds_bridge.h), so that a bridge
// console sees the wave pattern round the turning ship (the source paper's Fig. 3) and not only the incident waves.
//
// Layout: WaveField's. An n x n grid of the loop's earth frame (x north, y east), spacing_m apart, centred at
// (center_x_m, center_y_m) - the ship's position at t_s - row i at x = center_x_m + (i - (n - 1) / 2) spacing_m, column
// j at y = center_y_m + (j - (n - 1) / 2) spacing_m, elevation_m[i * n + j] in metres (z up, the WaveField's sense),
// at loop time t_s. Zero where the solver's free surface does not reach (beyond its domain, inside the waterline).
#pragma once

#include <vector>

namespace shipsim::seakeeping {

struct DisturbanceGrid {
  double t_s = 0;
  double center_x_m = 0, center_y_m = 0, spacing_m = 0;
  int n = 0;
  std::vector<float> elevation_m;
};

class DisturbanceWaveSource {
 public:
  virtual ~DisturbanceWaveSource() = default;
  // Copies the latest grid into `out` (reusing its storage); false while there is none (not asked for, the solver
  // warming up or where it has no answer). Safe to call from any thread while the solver runs.
  virtual bool LatestDisturbance(DisturbanceGrid* out) const = 0;
};

}  // namespace shipsim::seakeeping
