// What the mesh files share (see mesh_internal.h).
#include "rt_core/panel/mesh_internal.h"

#include <charconv>

namespace shipsim::panel::mesh_detail {

std::string FormatNumber(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
  return std::string(buf, r.ptr);
}

std::map<std::pair<int, int>, EdgeUse> Edges(const Mesh& m) {
  std::map<std::pair<int, int>, EdgeUse> edges;
  for (int pi = 0; pi < m.size(); ++pi) {
    const Panel& p = m.panels[pi];
    const int nv = VertexCount(p);
    for (int k = 0; k < nv; ++k) {
      const int a = p.v[k], b = p.v[(k + 1) % nv];
      if (a == b) continue;
      auto& e = edges[{std::min(a, b), std::max(a, b)}];
      if (e.count < 2) e.first[static_cast<std::size_t>(e.count)] = pi;
      ++e.count;
      if (a < b) ++e.forward;
      e.panel = pi;
      e.from = a;
      e.to = b;
    }
  }
  return edges;
}

bool OnWaterplane(const Mesh& m, int a, double tol) { return std::abs(m.vertices[a].z()) <= tol; }

}  // namespace shipsim::panel::mesh_detail
