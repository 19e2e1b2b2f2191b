// Hydrostatics of a body mesh (see hydrostatics.h): tetrahedra from the origin for the volume, Green's theorem on the
// waterline polygon for the waterplane.
#include "rt_core/panel/hydrostatics.h"

#include <vector>

#include "rt_core/panel/free_surface_mesh.h"
#include "rt_core/panel/mesh_internal.h"

namespace shipsim::panel {

using Eigen::Vector3d;
using mesh_detail::VertexCount;

Hydrostatics ComputeHydrostatics(const Mesh& body, double rho_kgpm3, double g_mps2, double z_g_m) {
  Hydrostatics h;
  // Tetrahedra from the origin, which lies on the waterplane: the waterplane's own tetrahedra have no volume.
  double v6 = 0;
  Vector3d m24 = Vector3d::Zero();
  for (const Panel& p : body.panels) {
    const int nv = VertexCount(p);
    for (int t = 0; t + 2 < nv; ++t) {
      const Vector3d& a = body.vertices[p.v[0]];
      const Vector3d& b = body.vertices[p.v[t + 1]];
      const Vector3d& c = body.vertices[p.v[t + 2]];
      const double vol6 = a.dot(b.cross(c));
      v6 += vol6;
      m24 += vol6 * (a + b + c);
    }
  }
  h.volume_m3 = v6 / 6.0;
  if (v6 != 0) h.centre_of_buoyancy_m = m24 / (4.0 * v6);
  // Waterplane integrals of the waterline polygon (Green's theorem).
  double area = 0, sx = 0, sy = 0, sxx = 0, syy = 0;
  const std::vector<int> loop = WaterlineLoop(body);
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vector3d& a = body.vertices[loop[i]];
    const Vector3d& b = body.vertices[loop[(i + 1) % loop.size()]];
    const double cr = a.x() * b.y() - b.x() * a.y();
    area += cr / 2;
    sx += (a.x() + b.x()) * cr / 6;
    sy += (a.y() + b.y()) * cr / 6;
    sxx += (a.x() * a.x() + a.x() * b.x() + b.x() * b.x()) * cr / 12;  // int x^2 dA
    syy += (a.y() * a.y() + a.y() * b.y() + b.y() * b.y()) * cr / 12;  // int y^2 dA
  }
  h.waterplane_area_m2 = area;
  const double rg = rho_kgpm3 * g_mps2;
  const double z_b = h.centre_of_buoyancy_m.z();
  if (area > 0) {
    h.lcf_m = sx / area;
    const double y_f = sy / area;
    if (h.volume_m3 > 0) {
      h.bm_t_m = (syy - area * y_f * y_f) / h.volume_m3;
      h.bm_l_m = (sxx - area * h.lcf_m * h.lcf_m) / h.volume_m3;
    }
  }
  h.c33 = rg * area;
  h.c35 = -rg * sx;
  h.c44 = rg * (syy + h.volume_m3 * (z_b - z_g_m));
  h.c55 = rg * (sxx + h.volume_m3 * (z_b - z_g_m));
  h.gm_t_m = z_b + h.bm_t_m - z_g_m;
  h.gm_l_m = z_b + h.bm_l_m - z_g_m;
  return h;
}

}  // namespace shipsim::panel
