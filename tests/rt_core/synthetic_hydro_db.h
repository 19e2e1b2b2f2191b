// Small hydrodynamic databases built in code for the reduced-order seakeeping tests: known drift and RAOs in the
// conventions of rt_core/seakeeping/hydro_db.h, so that what the tick makes of them can be checked by hand.
#pragma once

#include <cmath>
#include <complex>
#include <functional>
#include <numbers>

#include "rt_core/seakeeping/hydro_db.h"

namespace shipsim::testing {

// Axes: speeds `speeds`, directions every `dbeta_deg` over [0, 360), frequencies w0, w0 + dw, ... w1.
// drift(s, beta, omega, dof) and rao(s, beta, omega, dof) give the values (seakeeping frame, per unit amplitude).
inline seakeeping::HydroDatabase SyntheticDb(
    std::vector<double> speeds, double dbeta_deg, double w0, double dw, double w1,
    const std::function<double(double, double, double, int)>& drift,
    const std::function<std::complex<double>(double, double, double, int)>& rao) {
  seakeeping::HydroDatabase db;
  db.body_name = "synthetic";
  db.provenance = "built in the test";
  db.rho_kgpm3 = 1025, db.g_mps2 = 9.81, db.water_depth_m = INFINITY;
  db.forward_speed_mps = std::move(speeds);
  for (double b = 0; b < 360 - 1e-9; b += dbeta_deg) db.wave_direction_rad.push_back(b * std::numbers::pi / 180);
  for (double w = w0; w <= w1 + 1e-9; w += dw) db.omega_radps.push_back(w);
  const size_t n = db.ns() * db.nb() * db.nw() * 6;
  if (drift) db.drift.resize(n);
  if (rao) db.rao.resize(n);
  for (size_t s = 0; s < db.ns(); ++s)
    for (size_t b = 0; b < db.nb(); ++b)
      for (size_t w = 0; w < db.nw(); ++w)
        for (int d = 0; d < 6; ++d) {
          const size_t i = db.Index(s, b, w, d);
          if (drift) db.drift[i] = drift(db.forward_speed_mps[s], db.wave_direction_rad[b], db.omega_radps[w], d);
          if (rao) db.rao[i] = rao(db.forward_speed_mps[s], db.wave_direction_rad[b], db.omega_radps[w], d);
        }
  return db;
}

}  // namespace shipsim::testing
