// Hydrostatics of a body mesh by the divergence theorem: volume, centre of buoyancy, waterplane, BM, GM and the
// restoring coefficients C33, C35, C44, C55 (frame: mesh_types.h).
#pragma once

#include <Eigen/Core>

#include "rt_core/panel/mesh_types.h"

namespace shipsim::panel {

// Computed on the vertices as given, not on the projected flat panels: each panel is split into the triangles
// (v0, v1, v2), (v0, v2, v3), and volume and centre of buoyancy are exact for the polyhedron these triangles make
// with the flat waterplane polygon (WaterlineLoop of free_surface_mesh.h) that closes them; waterplane quantities
// are exact for that polygon. Rotations are right-handed about the mesh axes: roll about +x (starboard side down),
// pitch about +y (bow down). Restoring force/moment = -C * (heave up, roll, pitch):
//   C33 = rho g Aw,  C35 = -rho g int x dA,  C44 = rho g (int y^2 dA + V (z_B - z_g)),
//   C55 = rho g (int x^2 dA + V (z_B - z_g)),  waterplane integrals about the mesh origin, the mass taken as rho V.
// With the origin elsewhere than at the reference point wanted, translate the mesh first.
struct Hydrostatics {
  double volume_m3 = 0;
  Eigen::Vector3d centre_of_buoyancy_m = Eigen::Vector3d::Zero();  // in the mesh frame (z < 0)
  double waterplane_area_m2 = 0;
  double lcf_m = 0;                // x of the waterplane centroid (+ forward)
  double bm_t_m = 0, bm_l_m = 0;   // I_T / V, I_L / V (about the centre of flotation)
  // Hydrostatic restoring about the origin of the mesh frame, with the centre of gravity at z_g (mesh frame) and
  // mass rho V: C33, C35, C44, C55 (N/m, N, N m/rad).
  double c33 = 0, c35 = 0, c44 = 0, c55 = 0;
  double gm_t_m = 0, gm_l_m = 0;   // KB + BM - KG
};
Hydrostatics ComputeHydrostatics(const Mesh& body, double rho_kgpm3, double g_mps2, double z_g_m);

}  // namespace shipsim::panel
