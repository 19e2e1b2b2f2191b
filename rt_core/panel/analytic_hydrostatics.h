// Hydrostatics of the smooth bodies that the generators of body_meshes.h inscribe, for comparing a mesh's own
// (hydrostatics.h) against. Same frame as the meshes: origin on the calm waterplane at the body's centre, z up, so
// the centre of buoyancy has z < 0; the body floats at its draft.
#pragma once

#include <optional>

#include "rt_core/panel/body_meshes.h"

namespace shipsim::panel {

struct AnalyticHydrostatics {
  double volume_m3 = 0;
  double waterplane_area_m2 = 0;
  double centre_of_buoyancy_z_m = 0;      // mesh frame (< 0)
  std::optional<double> bm_t_m, bm_l_m;   // I_T / V, I_L / V about the centre of flotation; absent for the Wigley form
};

// Hemisphere of radius a: V = (2/3) pi a^3, A_w = pi a^2, z_B = -3a/8, BM_T = BM_L = (pi a^4 / 4) / V = 3a/8.
AnalyticHydrostatics HemisphereHydrostatics(double radius_m);

// Truncated vertical cylinder of radius a and draft T: V = pi a^2 T, A_w = pi a^2, z_B = -T/2,
// BM_T = BM_L = (pi a^4 / 4) / V = a^2 / (4T).
AnalyticHydrostatics VerticalCylinderHydrostatics(double radius_m, double draft_m);

// Box of waterplane L x B and draft T: V = L B T, A_w = L B, z_B = -T/2, BM_T = B^2 / (12T), BM_L = L^2 / (12T).
AnalyticHydrostatics BoxHydrostatics(double length_m, double beam_m, double draft_m);

// The modified Wigley form (WigleyHalfBreadth) integrated by the midpoint rule on n x n points in (x, z) (n along
// the length for the waterplane): volume, waterplane area and z_B; no BM.
AnalyticHydrostatics WigleyHydrostatics(const WigleyForm& form, int n = 400);

// GM = KB + BM - KG, with KB = draft + z_B (z_B in the mesh frame) and KG above the keel.
double MetacentricHeight(double draft_m, double centre_of_buoyancy_z_m, double bm_m, double kg_m);

}  // namespace shipsim::panel
