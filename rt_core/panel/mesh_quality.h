// Quality checks of a body mesh: panel shape, topology (closed, manifold, consistently oriented), normals pointing
// out of the body, one closed waterline.
#pragma once

#include <string>
#include <vector>

#include "rt_core/panel/mesh_types.h"

namespace shipsim::panel {

struct MeshQuality {
  // longest / shortest panel extent: quads (longest line joining opposite edge midpoints)^2 / area, 1 for a square;
  // triangles longest edge / height onto it
  double max_aspect_ratio = 0;
  double min_area_m2 = 0, max_area_m2 = 0;
  double max_non_planarity = 0;    // largest vertex distance from the panel plane / panel diameter
  // body panels whose normal points into the body (should be 0): a ray from just off the panel centroid along its
  // normal crosses the surface closed by the waterplane an odd number of times
  int inward_normals = 0;
  bool closed_waterline = false;   // the body's open edges form one closed loop on z = 0
  // `problems` also names non-manifold edges, edges whose two panels disagree on orientation, open edges below the
  // waterline (holes), panels of zero area and aspect ratios above the limit
  std::vector<std::string> problems;  // human-readable, empty when every check passes
};
MeshQuality CheckQuality(const Mesh& body, double max_aspect_ratio = 10.0);

}  // namespace shipsim::panel
