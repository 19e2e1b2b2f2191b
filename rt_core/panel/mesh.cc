// Panel meshes: generators, panel geometry, quality checks and hydrostatics (see mesh.h for the conventions).
#include "rt_core/panel/mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace shipsim::panel {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;

std::string Num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
  return std::string(buf, r.ptr);
}

int VertexCount(const Panel& p) { return p.v[3] == p.v[2] ? 3 : 4; }

// ---- building ----------------------------------------------------------------------------------------------------

// Collects vertices (welding coincident ones, so that neighbouring panels share their edges and the topology checks
// see one surface) and panels (collapsing repeated corners to triangles, dropping what has no area left).
class MeshBuilder {
 public:
  explicit MeshBuilder(std::string name) { mesh_.name = std::move(name); }

  int Vertex(const Vector3d& p) {
    // 0.1 um: far below any panel size, far above the rounding noise of coordinates computed by the same formula
    constexpr double kWeld = 1e-7;
    const Key key{std::llround(p.x() / kWeld), std::llround(p.y() / kWeld), std::llround(p.z() / kWeld)};
    const auto [it, inserted] = index_.try_emplace(key, static_cast<int>(mesh_.vertices.size()));
    if (inserted) mesh_.vertices.push_back(p);
    return it->second;
  }

  // a-b-c-d counter-clockwise seen from the side the normal points to. Returns false when nothing was added.
  bool Add(int a, int b, int c, int d) {
    std::array<int, 4> in{a, b, c, d};
    std::vector<int> v;
    for (int k = 0; k < 4; ++k) {
      if (in[k] != in[(k + 1) % 4]) v.push_back(in[k]);
    }
    // a corner repeated non-consecutively (a, b, a, c) leaves no proper polygon either
    for (size_t i = 0; i < v.size(); ++i) {
      for (size_t j = i + 1; j < v.size(); ++j) {
        if (v[i] == v[j]) v.clear();
      }
    }
    if (v.size() < 3) {
      ++dropped_;
      return false;
    }
    const auto& x = mesh_.vertices;
    const Vector3d d13 = x[v[2]] - x[v[0]];
    const Vector3d d24 = x[v.size() == 4 ? v[3] : v[2]] - x[v[1]];
    const double diag = std::max(d13.norm(), d24.norm());
    if (d13.cross(d24).norm() <= 1e-12 * diag * diag) {  // collinear corners: no area
      ++dropped_;
      return false;
    }
    Panel p;
    p.v = {v[0], v[1], v[2], v.size() == 4 ? v[3] : v[2]};
    mesh_.panels.push_back(p);
    return true;
  }

  int dropped() const { return dropped_; }

  // The grid structure is kept only when every grid panel made it.
  Mesh Finish(int rows, int cols, bool periodic, bool grid_complete) {
    if (grid_complete && rows > 0 && cols > 0) {
      mesh_.rows = rows;
      mesh_.cols = cols;
      mesh_.periodic_cols = periodic;
    }
    ComputePanelGeometry(mesh_);
    return std::move(mesh_);
  }

 private:
  using Key = std::array<long long, 3>;
  Mesh mesh_;
  std::map<Key, int> index_;
  int dropped_ = 0;
};

// A hull described by stations (x, aft to fore) each with the same number of points (half-breadth y >= 0, z in the
// mesh frame) from the waterline down to the keel, the last on the centreline. Builds both sides as one grid
// (starboard aft to fore, then port fore to aft: counter-clockwise from above) and closes an end of finite
// breadth with a flat ladder of panels.
Mesh BuildTwoSidedHull(std::string name, const std::vector<double>& xs, const std::vector<std::vector<Vector2d>>& sec) {
  const int n = static_cast<int>(xs.size()) - 1;
  const int ng = static_cast<int>(sec.front().size()) - 1;
  MeshBuilder b(std::move(name));
  // vertex (side, station, girth point); the waterline first
  std::vector<int> sb((n + 1) * (ng + 1)), pt((n + 1) * (ng + 1));
  auto at = [&](int k, int i) { return k * (ng + 1) + i; };
  for (int i = 0; i <= ng; ++i) {
    for (int k = 0; k <= n; ++k) sb[at(k, i)] = b.Vertex({xs[k], -sec[k][i].x(), sec[k][i].y()});
    for (int k = n; k >= 0; --k) pt[at(k, i)] = b.Vertex({xs[k], sec[k][i].x(), sec[k][i].y()});
  }
  const int cols = 2 * n;
  for (int i = 0; i < ng; ++i) {
    for (int j = 0; j < cols; ++j) {
      if (j < n) {  // starboard, from station j to j + 1
        b.Add(sb[at(j, i + 1)], sb[at(j + 1, i + 1)], sb[at(j + 1, i)], sb[at(j, i)]);
      } else {
        // Port, from station k to k - 1. The same cycle started one corner later, so that v0-v2 (the diagonal the
        // hydrostatics split a quad along) mirrors the starboard one and the polyhedron stays symmetric.
        const int k = 2 * n - j;
        b.Add(pt[at(k - 1, i + 1)], pt[at(k - 1, i)], pt[at(k, i)], pt[at(k, i + 1)]);
      }
    }
  }
  const bool grid_complete = b.dropped() == 0;
  auto breadth = [&](int k) {
    double m = 0;
    for (const auto& p : sec[k]) m = std::max(m, p.x());
    return m;
  };
  const double tiny = 1e-9 * std::max(1.0, std::abs(xs.back() - xs.front()));
  const bool aft_open = breadth(0) > tiny, fwd_open = breadth(n) > tiny;
  for (int i = 0; i < ng && aft_open; ++i) {  // seen from astern: starboard on the right
    b.Add(sb[at(0, i + 1)], sb[at(0, i)], pt[at(0, i)], pt[at(0, i + 1)]);
  }
  for (int i = 0; i < ng && fwd_open; ++i) {  // seen from ahead: port on the right
    b.Add(sb[at(n, i)], sb[at(n, i + 1)], pt[at(n, i + 1)], pt[at(n, i)]);
  }
  return b.Finish(ng, cols, !aft_open && !fwd_open, grid_complete);
}

// ---- ship sections -----------------------------------------------------------------------------------------------

std::string SectionName(const HullOffsets::Section& s) {
  return (s.id != 0 ? "section " + std::to_string(s.id) : std::string("section")) + " at x = " + Num(s.x_m) + " m";
}

// A section cut at the draft: points (y, z above base) from the waterline down to the keel on the centreline.
struct WetSection {
  double x = 0;
  bool dry = false;   // the keel is at or above the draft
  double keel_z = 0;  // height of the keel (the centreline end) above base
  std::vector<Vector2d> curve;
};

WetSection CutAtDraft(const HullOffsets::Section& s, double draft) {
  if (s.points.size() < 2) throw std::invalid_argument(SectionName(s) + ": fewer than 2 points");
  std::vector<Vector2d> p = s.points;
  for (const auto& q : p) {
    if (!std::isfinite(q.x()) || !std::isfinite(q.y()) || q.x() < 0) {
      throw std::invalid_argument(SectionName(s) + ": a point is not finite or has a negative half-breadth");
    }
  }
  if (p.front().y() < p.back().y()) std::ranges::reverse(p);  // top first
  if (p.back().x() > 0) p.emplace_back(0.0, p.back().y());    // close flat to the centreline
  double top = -std::numeric_limits<double>::infinity();
  for (const auto& q : p) top = std::max(top, q.y());
  const double tol = 1e-9 * std::max(1.0, draft);
  if (top < draft - tol) {
    throw std::invalid_argument(SectionName(s) + ": reaches only " + Num(top) + " m above base, below the draft " +
                                Num(draft) + " m");
  }
  WetSection w;
  w.x = s.x_m;
  w.keel_z = p.back().y();
  if (w.keel_z >= draft - tol) {
    w.dry = true;
    return w;
  }
  // The wetted part is the one connected to the keel: walk up from the keel to the first point above the draft.
  int above = -1;
  for (int i = static_cast<int>(p.size()) - 1; i >= 0; --i) {
    if (p[i].y() > draft) {
      above = i;
      break;
    }
  }
  if (above < 0) {
    w.curve = p;  // the top point is at the draft (within tol)
    w.curve.front().y() = draft;
  } else {
    const Vector2d& a = p[above];
    const Vector2d& c = p[above + 1];
    const double t = (a.y() - draft) / (a.y() - c.y());
    w.curve.push_back(a + t * (c - a));
    w.curve.back().y() = draft;
    for (size_t i = above + 1; i < p.size(); ++i) {
      if ((p[i] - w.curve.back()).norm() > tol) w.curve.push_back(p[i]);
    }
  }
  return w;
}

// n + 1 points equally spaced in girth (arc length) along the curve.
std::vector<Vector2d> ResampleByGirth(const std::vector<Vector2d>& c, int n) {
  std::vector<double> s(c.size(), 0.0);
  for (size_t i = 1; i < c.size(); ++i) s[i] = s[i - 1] + (c[i] - c[i - 1]).norm();
  std::vector<Vector2d> out;
  size_t seg = 0;
  for (int k = 0; k <= n; ++k) {
    const double target = s.back() * k / n;
    if (k == n || c.size() == 1) {
      out.push_back(k == n ? c.back() : c.front());
      continue;
    }
    while (seg + 2 < c.size() && s[seg + 1] < target) ++seg;
    const double len = s[seg + 1] - s[seg];
    const double t = len > 0 ? std::clamp((target - s[seg]) / len, 0.0, 1.0) : 0.0;
    out.push_back(c[seg] + t * (c[seg + 1] - c[seg]));
  }
  return out;
}

// Station positions: every knot when there are enough panels (extra panels go, one at a time, to the interval whose
// panels are currently longest), else uniform over the knots' range.
std::vector<double> Stations(const std::vector<double>& knots, int n) {
  const int intervals = static_cast<int>(knots.size()) - 1;
  std::vector<double> xs;
  if (n < intervals) {
    for (int k = 0; k <= n; ++k) xs.push_back(knots.front() + (knots.back() - knots.front()) * k / n);
    return xs;
  }
  std::vector<int> count(intervals, 1);
  for (int extra = n - intervals; extra > 0; --extra) {
    int best = 0;
    for (int i = 1; i < intervals; ++i) {
      if ((knots[i + 1] - knots[i]) / count[i] > (knots[best + 1] - knots[best]) / count[best]) best = i;
    }
    ++count[best];
  }
  xs.push_back(knots.front());
  for (int i = 0; i < intervals; ++i) {
    for (int k = 1; k <= count[i]; ++k) {
      xs.push_back(k == count[i] ? knots[i + 1] : knots[i] + (knots[i + 1] - knots[i]) * k / count[i]);
    }
  }
  return xs;
}

// ---- free surface ------------------------------------------------------------------------------------------------

double Smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

Vector2d Hermite(const Vector2d& p0, const Vector2d& t0, const Vector2d& p1, const Vector2d& t1, double t) {
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * t0 + (-2 * t3 + 3 * t2) * p1 + (t3 - t2) * t1;
}

// A polyline with its cumulative arc length, evaluated at an arc length.
struct Polyline {
  std::vector<Vector2d> p;
  std::vector<double> s;
  double length() const { return s.back(); }
  Vector2d At(double target) const {
    auto it = std::ranges::upper_bound(s, target);
    size_t i = std::clamp<size_t>(static_cast<size_t>(it - s.begin()), 1, s.size() - 1);
    const double len = s[i] - s[i - 1];
    const double t = len > 0 ? std::clamp((target - s[i - 1]) / len, 0.0, 1.0) : 0.0;
    return p[i - 1] + t * (p[i] - p[i - 1]);
  }
};

// ---- quality -----------------------------------------------------------------------------------------------------

double AspectRatio(const Mesh& m, const Panel& p) {
  const auto& x = m.vertices;
  if (!(p.area_m2 > 0)) return std::numeric_limits<double>::infinity();
  if (VertexCount(p) == 3) {
    double e = 0;
    for (int k = 0; k < 3; ++k) e = std::max(e, (x[p.v[(k + 1) % 3]] - x[p.v[k]]).norm());
    return e * e / (2.0 * p.area_m2);  // longest edge over the height onto it
  }
  const Vector3d m1 = 0.5 * (x[p.v[0]] + x[p.v[1]]) - 0.5 * (x[p.v[2]] + x[p.v[3]]);
  const Vector3d m2 = 0.5 * (x[p.v[1]] + x[p.v[2]]) - 0.5 * (x[p.v[3]] + x[p.v[0]]);
  const double l = std::max(m1.norm(), m2.norm());
  return l * l / p.area_m2;
}

struct EdgeUse {
  int count = 0;
  int forward = 0;       // uses in the direction low index -> high index
  int panel = -1;        // a panel using it (for an open edge: the only one)
  int from = 0, to = 0;  // its direction in that panel
};

std::map<std::pair<int, int>, EdgeUse> Edges(const Mesh& m) {
  std::map<std::pair<int, int>, EdgeUse> edges;
  for (int pi = 0; pi < m.size(); ++pi) {
    const Panel& p = m.panels[pi];
    const int nv = VertexCount(p);
    for (int k = 0; k < nv; ++k) {
      const int a = p.v[k], b = p.v[(k + 1) % nv];
      if (a == b) continue;
      auto& e = edges[{std::min(a, b), std::max(a, b)}];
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

// Moller-Trumbore: distance along the ray to the triangle, or -1.
double RayTriangle(const Vector3d& o, const Vector3d& d, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const Vector3d e1 = b - a, e2 = c - a;
  const Vector3d pv = d.cross(e2);
  const double det = e1.dot(pv);
  if (std::abs(det) < 1e-300) return -1;
  const double inv = 1.0 / det;
  const Vector3d tv = o - a;
  const double u = tv.dot(pv) * inv;
  if (u < 0 || u > 1) return -1;
  const Vector3d qv = tv.cross(e1);
  const double v = d.dot(qv) * inv;
  if (v < 0 || u + v > 1) return -1;
  return e2.dot(qv) * inv;
}

// A bounding-volume hierarchy over the body's triangles, so that the orientation check costs N log N, not N^2.
class TriangleTree {
 public:
  TriangleTree(const Mesh& m, std::vector<std::array<int, 3>> tris, std::vector<int> owner)
      : m_(m), tris_(std::move(tris)), owner_(std::move(owner)) {
    order_.resize(tris_.size());
    for (size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int>(i);
    centre_.resize(tris_.size());
    for (size_t i = 0; i < tris_.size(); ++i) {
      centre_[i] = (m_.vertices[tris_[i][0]] + m_.vertices[tris_[i][1]] + m_.vertices[tris_[i][2]]) / 3.0;
    }
    if (!tris_.empty()) Build(0, static_cast<int>(tris_.size()));
  }

  // Crossings of the ray o + t d, t > 0, with the triangles of every panel but `skip`.
  int Crossings(const Vector3d& o, const Vector3d& d, int skip) const {
    if (nodes_.empty()) return 0;
    const Vector3d inv = d.cwiseInverse();
    int hits = 0;
    std::vector<int> stack{0};
    while (!stack.empty()) {
      const Node& n = nodes_[stack.back()];
      stack.pop_back();
      if (!Hits(n.box, o, inv)) continue;
      if (n.left < 0) {
        for (int k = n.first; k < n.first + n.count; ++k) {
          const int t = order_[k];
          if (owner_[t] == skip) continue;
          const auto& v = tris_[t];
          if (RayTriangle(o, d, m_.vertices[v[0]], m_.vertices[v[1]], m_.vertices[v[2]]) > 0) ++hits;
        }
      } else {
        stack.push_back(n.left);
        stack.push_back(n.right);
      }
    }
    return hits;
  }

 private:
  struct Node {
    Eigen::AlignedBox3d box;
    int left = -1, right = -1, first = 0, count = 0;
  };

  static bool Hits(const Eigen::AlignedBox3d& b, const Vector3d& o, const Vector3d& inv) {
    double t0 = 0, t1 = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      double lo = (b.min()[a] - o[a]) * inv[a], hi = (b.max()[a] - o[a]) * inv[a];
      if (lo > hi) std::swap(lo, hi);
      t0 = std::max(t0, lo);
      t1 = std::min(t1, hi);
    }
    return t0 <= t1 * (1 + 1e-12) + 1e-12;
  }

  int Build(int first, int count) {
    const int index = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    Eigen::AlignedBox3d box, centres;
    for (int k = first; k < first + count; ++k) {
      for (int v : tris_[order_[k]]) box.extend(m_.vertices[v]);
      centres.extend(centre_[order_[k]]);
    }
    // a little slack: the ray test must not lose a triangle lying flat in the box's face
    const Vector3d pad = Vector3d::Constant(1e-9 * (1 + box.diagonal().norm()));
    box.extend(Vector3d(box.min() - pad));
    box.extend(Vector3d(box.max() + pad));
    nodes_[index].box = box;
    if (count <= 4) {
      nodes_[index].first = first;
      nodes_[index].count = count;
      return index;
    }
    int axis = 0;
    centres.diagonal().maxCoeff(&axis);
    const int mid = first + count / 2;
    std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count,
                     [&](int a, int b) { return centre_[a][axis] < centre_[b][axis]; });
    const int left = Build(first, mid - first);
    const int right = Build(mid, first + count - mid);
    nodes_[index].left = left;
    nodes_[index].right = right;
    return index;
  }

  const Mesh& m_;
  std::vector<std::array<int, 3>> tris_;
  std::vector<int> owner_;
  std::vector<int> order_;
  std::vector<Vector3d> centre_;
  std::vector<Node> nodes_;
};

}  // namespace

// ---- geometry ------------------------------------------------------------------------------------------------------

void ComputePanelGeometry(Mesh& mesh) {
  for (Panel& p : mesh.panels) {
    const int nv = VertexCount(p);
    std::array<Vector3d, 4> x;
    for (int k = 0; k < 4; ++k) x[k] = mesh.vertices[p.v[k]];
    double diameter = 0;
    for (int i = 0; i < nv; ++i) {
      for (int j = i + 1; j < nv; ++j) diameter = std::max(diameter, (x[i] - x[j]).norm());
    }
    p.diameter_m = diameter;
    // For a triangle (x3 == x2) the diagonals' cross product is the ordinary (x1 - x0) x (x2 - x0).
    const Vector3d cross = (x[2] - x[0]).cross(x[3] - x[1]);
    const double len = cross.norm();
    Vector3d mean = Vector3d::Zero();
    for (int k = 0; k < nv; ++k) mean += x[k];
    mean /= nv;
    if (!(len > 0)) {
      p.normal = Vector3d::Zero();
      p.area_m2 = 0;
      p.centroid = mean;
      p.second_moment.setZero();
      continue;
    }
    const Vector3d n = cross / len;
    p.normal = n;
    std::array<Vector3d, 4> q;  // projected on the mean plane
    for (int k = 0; k < 4; ++k) q[k] = x[k] - (x[k] - mean).dot(n) * n;
    // Fan of triangles from q0; signed areas along n keep a non-convex quad right.
    const int ntri = nv - 2;
    std::array<std::array<Vector3d, 3>, 2> tri;
    std::array<double, 2> area{};
    double total = 0;
    Vector3d first = Vector3d::Zero();
    for (int t = 0; t < ntri; ++t) {
      tri[t] = {q[0], q[t + 1], q[t + 2]};
      area[t] = 0.5 * (tri[t][1] - tri[t][0]).cross(tri[t][2] - tri[t][0]).dot(n);
      total += area[t];
      first += area[t] * (tri[t][0] + tri[t][1] + tri[t][2]) / 3.0;
    }
    p.area_m2 = total;
    p.centroid = total != 0 ? Vector3d(first / total) : mean;
    // Exact for each triangle: int u u^T dA = A/12 (sum_k u_k u_k^T + S S^T), u about the centroid, S = sum_k u_k.
    Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
    for (int t = 0; t < ntri; ++t) {
      Vector3d s = Vector3d::Zero();
      Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
      for (const auto& v : tri[t]) {
        const Vector3d u = v - p.centroid;
        s += u;
        sum += u * u.transpose();
      }
      j += area[t] / 12.0 * (sum + s * s.transpose());
    }
    p.second_moment = j;
  }
}

// ---- bodies --------------------------------------------------------------------------------------------------------

Mesh MakeHemisphere(double radius_m, int n_azimuth, int n_polar) {
  if (!(radius_m > 0) || n_azimuth < 3 || n_polar < 1) {
    throw std::invalid_argument("MakeHemisphere: needs radius > 0, n_azimuth >= 3, n_polar >= 1");
  }
  MeshBuilder b("hemisphere");
  std::vector<std::vector<int>> ring(n_polar);
  for (int i = 0; i < n_polar; ++i) {  // polar angle from the waterline down; ring 0 on z = 0
    const double th = 0.5 * kPi * i / n_polar;
    for (int j = 0; j < n_azimuth; ++j) {
      const double ph = 2 * kPi * j / n_azimuth;
      ring[i].push_back(b.Vertex({radius_m * std::cos(th) * std::cos(ph), radius_m * std::cos(th) * std::sin(ph),
                                  i == 0 ? 0.0 : -radius_m * std::sin(th)}));
    }
  }
  const int pole = b.Vertex({0, 0, -radius_m});
  for (int i = 0; i < n_polar; ++i) {
    for (int j = 0; j < n_azimuth; ++j) {
      const int jn = (j + 1) % n_azimuth;
      if (i + 1 < n_polar) {
        b.Add(ring[i + 1][j], ring[i + 1][jn], ring[i][jn], ring[i][j]);
      } else {
        b.Add(pole, pole, ring[i][jn], ring[i][j]);
      }
    }
  }
  return b.Finish(n_polar, n_azimuth, true, b.dropped() == 0);
}

Mesh MakeBox(double length_m, double beam_m, double draft_m, int nx, int ny, int nz) {
  if (!(length_m > 0) || !(beam_m > 0) || !(draft_m > 0) || nx < 1 || ny < 1 || nz < 1) {
    throw std::invalid_argument("MakeBox: needs positive dimensions and at least one panel each way");
  }
  auto xi = [&](int i) { return -0.5 * length_m + length_m * i / nx; };
  auto yi = [&](int i) { return -0.5 * beam_m + beam_m * i / ny; };
  // The waterline counter-clockwise from above, from the starboard stern corner.
  std::vector<Vector2d> loop;
  for (int i = 0; i < nx; ++i) loop.emplace_back(xi(i), yi(0));
  for (int i = 0; i < ny; ++i) loop.emplace_back(xi(nx), yi(i));
  for (int i = nx; i > 0; --i) loop.emplace_back(xi(i), yi(ny));
  for (int i = ny; i > 0; --i) loop.emplace_back(xi(0), yi(i));
  const int cols = static_cast<int>(loop.size());
  MeshBuilder b("box");
  std::vector<std::vector<int>> g(nz + 1);
  for (int k = 0; k <= nz; ++k) {
    for (const auto& p : loop) g[k].push_back(b.Vertex({p.x(), p.y(), k == 0 ? 0.0 : -draft_m * k / nz}));
  }
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < cols; ++j) {
      const int jn = (j + 1) % cols;
      b.Add(g[k + 1][j], g[k + 1][jn], g[k][jn], g[k][j]);
    }
  }
  const bool grid_complete = b.dropped() == 0;
  for (int i = 0; i < nx; ++i) {  // bottom, normal -z: counter-clockwise seen from below
    for (int l = 0; l < ny; ++l) {
      b.Add(b.Vertex({xi(i), yi(l), -draft_m}), b.Vertex({xi(i), yi(l + 1), -draft_m}),
            b.Vertex({xi(i + 1), yi(l + 1), -draft_m}), b.Vertex({xi(i + 1), yi(l), -draft_m}));
    }
  }
  return b.Finish(nz, cols, true, grid_complete);
}

Mesh MakeVerticalCylinder(double radius_m, double draft_m, int n_azimuth, int n_vertical, int n_bottom_radial) {
  if (!(radius_m > 0) || !(draft_m > 0) || n_azimuth < 3 || n_vertical < 1 || n_bottom_radial < 1) {
    throw std::invalid_argument(
        "MakeVerticalCylinder: needs radius, draft > 0, n_azimuth >= 3, n_vertical >= 1, n_bottom_radial >= 1");
  }
  auto at = [&](double r, int j, double z) {
    const double ph = 2 * kPi * j / n_azimuth;
    return Vector3d(r * std::cos(ph), r * std::sin(ph), z);
  };
  MeshBuilder b("vertical cylinder");
  std::vector<std::vector<int>> g(n_vertical + 1);
  for (int k = 0; k <= n_vertical; ++k) {
    for (int j = 0; j < n_azimuth; ++j) {
      g[k].push_back(b.Vertex(at(radius_m, j, k == 0 ? 0.0 : -draft_m * k / n_vertical)));
    }
  }
  for (int k = 0; k < n_vertical; ++k) {
    for (int j = 0; j < n_azimuth; ++j) {
      const int jn = (j + 1) % n_azimuth;
      b.Add(g[k + 1][j], g[k + 1][jn], g[k][jn], g[k][j]);
    }
  }
  const bool grid_complete = b.dropped() == 0;
  for (int m = 0; m < n_bottom_radial; ++m) {  // outer ring first; the last ring closes on the centre (triangles)
    const double ro = radius_m * (n_bottom_radial - m) / n_bottom_radial;
    const double ri = radius_m * (n_bottom_radial - m - 1) / n_bottom_radial;
    for (int j = 0; j < n_azimuth; ++j) {
      const int jn = (j + 1) % n_azimuth;
      b.Add(b.Vertex(at(ro, j, -draft_m)), b.Vertex(at(ri, j, -draft_m)), b.Vertex(at(ri, jn, -draft_m)),
            b.Vertex(at(ro, jn, -draft_m)));
    }
  }
  return b.Finish(n_vertical, n_azimuth, true, grid_complete);
}

double WigleyHalfBreadth(const WigleyForm& f, double xi, double zeta) {
  const double xi2 = xi * xi, ze2 = zeta * zeta;
  return 0.5 * f.beam_m *
         ((1 - ze2) * (1 - xi2) * (1 + f.c1 * xi2 + f.c2 * xi2 * xi2) +
          f.c3 * ze2 * (1 - std::pow(ze2, 4)) * std::pow(1 - xi2, 4));
}

Mesh MakeWigley(const WigleyForm& f, int n_length, int n_depth) {
  if (!(f.length_m > 0) || !(f.beam_m > 0) || !(f.draft_m > 0) || n_length < 2 || n_depth < 1) {
    throw std::invalid_argument("MakeWigley: needs positive dimensions, n_length >= 2, n_depth >= 1");
  }
  std::vector<double> xs;
  std::vector<std::vector<Vector2d>> sec;
  for (int k = 0; k <= n_length; ++k) {
    const double x = -0.5 * f.length_m + f.length_m * k / n_length;
    const double xi = 2 * x / f.length_m;
    xs.push_back(x);
    std::vector<Vector2d> s;
    for (int i = 0; i <= n_depth; ++i) {
      const double z = i == 0 ? 0.0 : -f.draft_m * i / n_depth;
      double y = WigleyHalfBreadth(f, xi, z / f.draft_m);
      if (k == 0 || k == n_length || i == n_depth) y = 0;  // exactly on the centreline: both sides share the seam
      s.emplace_back(std::max(y, 0.0), z);
    }
    sec.push_back(std::move(s));
  }
  return BuildTwoSidedHull("wigley", xs, sec);
}

Mesh MakeShipHull(const HullOffsets& offsets, double draft_m, int n_length, int n_girth) {
  const std::string who = "MakeShipHull(" + (offsets.name.empty() ? std::string("hull") : offsets.name) + "): ";
  if (!(draft_m > 0) || n_length < 1 || n_girth < 1) {
    throw std::invalid_argument(who + "needs draft > 0, n_length >= 1, n_girth >= 1");
  }
  if (offsets.sections.size() < 2) throw std::invalid_argument(who + "needs at least 2 sections");
  std::vector<HullOffsets::Section> s = offsets.sections;
  std::ranges::stable_sort(s, {}, &HullOffsets::Section::x_m);
  for (size_t i = 1; i < s.size(); ++i) {
    if (!(s[i].x_m > s[i - 1].x_m)) {
      throw std::invalid_argument(who + SectionName(s[i]) + " has the same x as " + SectionName(s[i - 1]));
    }
  }
  std::vector<WetSection> w;
  try {
    for (const auto& sec : s) w.push_back(CutAtDraft(sec, draft_m));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(who + e.what());
  }
  int first = -1, last = -1;
  for (int i = 0; i < static_cast<int>(w.size()); ++i) {
    if (!w[i].dry) {
      if (first < 0) first = i;
      last = i;
    }
  }
  if (first < 0) throw std::invalid_argument(who + "every section is above the draft " + Num(draft_m) + " m");
  for (int i = first; i <= last; ++i) {
    if (w[i].dry) {
      throw std::invalid_argument(who + SectionName(s[i]) + " is dry (keel " + Num(w[i].keel_z) +
                                  " m above base, draft " + Num(draft_m) + " m) between wetted sections");
    }
  }
  // Knots: the wetted sections resampled by girth, plus, next to a dry neighbour, the point where the keel line
  // (interpolated linearly) crosses the draft: a section of zero breadth there.
  std::vector<double> knots;
  std::vector<std::vector<Vector2d>> shapes;
  const std::vector<Vector2d> point(n_girth + 1, Vector2d(0.0, draft_m));
  auto crossing = [&](const WetSection& wet, const WetSection& dry) {
    return wet.x + (draft_m - wet.keel_z) / (dry.keel_z - wet.keel_z) * (dry.x - wet.x);
  };
  if (first > 0) {
    knots.push_back(crossing(w[first], w[first - 1]));
    shapes.push_back(point);
  }
  for (int i = first; i <= last; ++i) {
    if (!knots.empty() && !(w[i].x > knots.back() + 1e-9)) continue;  // the crossing is at this very section
    knots.push_back(w[i].x);
    shapes.push_back(ResampleByGirth(w[i].curve, n_girth));
  }
  if (last + 1 < static_cast<int>(w.size())) {
    const double x = crossing(w[last], w[last + 1]);
    if (x > knots.back() + 1e-9) {
      knots.push_back(x);
      shapes.push_back(point);
    } else {
      shapes.back() = point;
    }
  }
  if (knots.size() < 2) throw std::invalid_argument(who + "the wetted hull has no length");
  const std::vector<double> xs = Stations(knots, n_length);
  std::vector<std::vector<Vector2d>> sec;
  size_t seg = 0;
  for (double x : xs) {
    while (seg + 2 < knots.size() && x > knots[seg + 1]) ++seg;
    const double t = std::clamp((x - knots[seg]) / (knots[seg + 1] - knots[seg]), 0.0, 1.0);
    std::vector<Vector2d> st;
    for (int i = 0; i <= n_girth; ++i) {
      Vector2d q = (1 - t) * shapes[seg][i] + t * shapes[seg + 1][i];
      q.y() = i == 0 ? 0.0 : q.y() - draft_m;  // mesh z; the waterline exactly on z = 0
      if (i == n_girth) q.x() = 0;             // the keel exactly on the centreline
      st.push_back(q);
    }
    sec.push_back(std::move(st));
  }
  return BuildTwoSidedHull(offsets.name.empty() ? "ship hull" : offsets.name, xs, sec);
}

// ---- free surface ------------------------------------------------------------------------------------------------

std::vector<int> WaterlineLoop(const Mesh& body, double tol_m) {
  // Open edges on z = 0, reversed: a body with outward normals runs its waterline clockwise seen from above.
  std::map<int, int> next;
  int edges = 0;
  for (const auto& [key, e] : Edges(body)) {
    if (e.count != 1 || !OnWaterplane(body, e.from, tol_m) || !OnWaterplane(body, e.to, tol_m)) continue;
    if (!next.emplace(e.to, e.from).second) return {};  // two edges leave one vertex: not a simple loop
    ++edges;
  }
  if (edges < 3) return {};
  std::vector<int> loop;
  const int start = next.begin()->first;  // the lowest vertex index: deterministic
  int v = start;
  do {
    loop.push_back(v);
    const auto it = next.find(v);
    if (it == next.end() || static_cast<int>(loop.size()) > edges) return {};
    v = it->second;
  } while (v != start);
  if (static_cast<int>(loop.size()) != edges) return {};  // more than one loop
  double area2 = 0;
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vector3d& a = body.vertices[loop[i]];
    const Vector3d& c = body.vertices[loop[(i + 1) % loop.size()]];
    area2 += a.x() * c.y() - c.x() * a.y();
  }
  if (area2 < 0) std::reverse(loop.begin() + 1, loop.end());  // inconsistent panels: still counter-clockwise
  return loop;
}

Mesh MakeFreeSurface(const Mesh& body, const FreeSurfaceSpec& spec) {
  const double dist = spec.outer_distance_m;
  if (!(dist > 0) || !(spec.max_panel_m > 0) || !(spec.growth >= 1) || !(spec.beach_width_m >= 0) ||
      spec.beach_width_m > dist) {
    throw std::invalid_argument(
        "MakeFreeSurface: needs outer_distance > 0, max_panel > 0, growth >= 1, 0 <= beach_width <= outer_distance");
  }
  const std::vector<int> loop = WaterlineLoop(body);
  if (loop.empty()) throw std::invalid_argument("MakeFreeSurface: the body's waterline is not one closed loop");
  const int nc = static_cast<int>(loop.size());
  std::vector<Vector2d> wl;
  Vector2d lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()), hi = -lo;
  double perimeter = 0;
  for (int v : loop) {
    wl.push_back(body.vertices[v].head<2>());
    lo = lo.cwiseMin(wl.back());
    hi = hi.cwiseMax(wl.back());
  }
  for (int j = 0; j < nc; ++j) perimeter += (wl[(j + 1) % nc] - wl[j]).norm();
  const Vector2d centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  if (!(half.x() > 0) || !(half.y() > 0)) throw std::invalid_argument("MakeFreeSurface: the waterline has no area");
  const double ea = half.x() + dist, eb = half.y() + dist;
  // Vertex normals of the waterline (outward: to the right of a counter-clockwise loop), the mean of the edges'.
  std::vector<Vector2d> edge_n(nc), normal(nc);
  for (int j = 0; j < nc; ++j) {
    const Vector2d d = wl[(j + 1) % nc] - wl[j];
    edge_n[j] = Vector2d(d.y(), -d.x()).normalized();
  }
  for (int j = 0; j < nc; ++j) normal[j] = (edge_n[(j + nc - 1) % nc] + edge_n[j]).normalized();
  // Outer points: the same elliptic angle as the waterline point has in its own bounding ellipse, which keeps the
  // order around the loop and spreads a slender waterline's columns over the whole ellipse.
  std::vector<Vector2d> outer(nc), outer_n(nc);
  for (int j = 0; j < nc; ++j) {
    const Vector2d r = wl[j] - centre;
    const double th = std::atan2(r.y() / half.y(), r.x() / half.x());
    outer[j] = centre + Vector2d(ea * std::cos(th), eb * std::sin(th));
    outer_n[j] = Vector2d(std::cos(th) / ea, std::sin(th) / eb).normalized();
  }
  const double h0 = std::min(perimeter / nc, spec.max_panel_m);
  // Two tries: columns that leave the waterline at right angles (Hermite curves), else straight lines.
  for (int attempt = 0; attempt < 2; ++attempt) {
    std::vector<Polyline> col(nc);
    double longest = 0;
    constexpr int kSamples = 400;
    for (int j = 0; j < nc; ++j) {
      const double chord = (outer[j] - wl[j]).norm();
      const Vector2d t0 = attempt == 0 ? Vector2d(chord * normal[j]) : Vector2d(outer[j] - wl[j]);
      const Vector2d t1 = attempt == 0 ? Vector2d(chord * outer_n[j]) : Vector2d(outer[j] - wl[j]);
      Polyline& c = col[j];
      for (int k = 0; k <= kSamples; ++k) {
        c.p.push_back(Hermite(wl[j], t0, outer[j], t1, static_cast<double>(k) / kSamples));
        c.s.push_back(k == 0 ? 0.0 : c.s.back() + (c.p[k] - c.p[k - 1]).norm());
      }
      longest = std::max(longest, c.length());
    }
    // Ring distances along the longest column: widths h0, h0 g, ... capped at max_panel, then scaled down to end
    // exactly at its length; every other column is the same sequence scaled to its own length (never wider).
    std::vector<double> d{0.0};
    for (double width = h0; d.back() < longest * (1 - 1e-12); width = std::min(width * spec.growth, spec.max_panel_m)) {
      d.push_back(d.back() + width);
    }
    for (double& v : d) v *= longest / d.back();
    const int rings = static_cast<int>(d.size()) - 1;
    Mesh fs;
    fs.name = "free surface";
    std::vector<double> remaining;  // distance left to the outer edge, per vertex
    for (int r = 0; r <= rings; ++r) {
      for (int j = 0; j < nc; ++j) {
        const double scale = col[j].length() / longest;
        if (r == 0) {
          fs.vertices.push_back(body.vertices[loop[j]]);
        } else {
          const Vector2d p = r == rings ? outer[j] : col[j].At(d[r] * scale);
          fs.vertices.emplace_back(p.x(), p.y(), 0.0);
        }
        remaining.push_back((longest - d[r]) * scale);
      }
    }
    for (int r = 0; r < rings; ++r) {
      for (int j = 0; j < nc; ++j) {
        const int jn = (j + 1) % nc;
        Panel p;
        p.v = {r * nc + j, (r + 1) * nc + j, (r + 1) * nc + jn, r * nc + jn};
        if (spec.beach_width_m > 0) {
          double e = 0;
          for (int v : p.v) e += remaining[v];
          p.beach_weight = Smoothstep(1.0 - 0.25 * e / spec.beach_width_m);
        }
        fs.panels.push_back(p);
      }
    }
    fs.rows = rings;
    fs.cols = nc;
    fs.periodic_cols = true;
    ComputePanelGeometry(fs);
    // A folded grid shows as a panel facing down (or of no area); also check each quad is convex.
    bool ok = true;
    for (const Panel& p : fs.panels) {
      if (!(p.area_m2 > 0) || !(p.normal.z() > 0.999)) ok = false;
      for (int k = 0; k < 4 && ok; ++k) {
        const Vector3d& a = fs.vertices[p.v[k]];
        const Vector3d& b = fs.vertices[p.v[(k + 1) % 4]];
        const Vector3d& c = fs.vertices[p.v[(k + 2) % 4]];
        if ((b - a).cross(c - b).z() <= 0) ok = false;
      }
      if (!ok) break;
    }
    if (ok) return fs;
  }
  throw std::invalid_argument("MakeFreeSurface: the O-grid folds for this waterline; increase outer_distance_m");
}

// ---- quality -----------------------------------------------------------------------------------------------------

MeshQuality CheckQuality(const Mesh& body, double max_aspect_ratio) {
  MeshQuality q;
  constexpr double kTol = 1e-9;
  if (body.panels.empty()) {
    q.problems.push_back("the mesh has no panels");
    return q;
  }
  q.min_area_m2 = std::numeric_limits<double>::infinity();
  int zero_area = 0, too_long = 0, worst = -1;
  for (int i = 0; i < body.size(); ++i) {
    const Panel& p = body.panels[i];
    q.min_area_m2 = std::min(q.min_area_m2, p.area_m2);
    q.max_area_m2 = std::max(q.max_area_m2, p.area_m2);
    if (!(p.area_m2 > 0)) ++zero_area;
    const double ar = AspectRatio(body, p);
    if (ar > max_aspect_ratio) ++too_long;
    if (ar > q.max_aspect_ratio) {
      q.max_aspect_ratio = ar;
      worst = i;
    }
    if (p.diameter_m > 0 && p.area_m2 > 0) {
      for (int k = 0; k < VertexCount(p); ++k) {
        const double off = std::abs((body.vertices[p.v[k]] - p.centroid).dot(p.normal));
        q.max_non_planarity = std::max(q.max_non_planarity, off / p.diameter_m);
      }
    }
  }
  if (zero_area > 0) q.problems.push_back(std::to_string(zero_area) + " panels of zero area");
  if (too_long > 0) {
    q.problems.push_back(std::to_string(too_long) + " panels with an aspect ratio above " + Num(max_aspect_ratio) +
                         " (largest " + Num(q.max_aspect_ratio) + ", panel " + std::to_string(worst) + ")");
  }
  // Topology: every edge used by two panels in opposite directions, except the waterline.
  int non_manifold = 0, flipped_edges = 0, holes = 0;
  std::vector<std::pair<Vector2d, Vector2d>> waterline;  // open edges on z = 0, for the even-odd test below
  for (const auto& [key, e] : Edges(body)) {
    if (e.count > 2) ++non_manifold;
    if (e.count == 2 && e.forward != 1) ++flipped_edges;
    if (e.count == 1) {
      if (OnWaterplane(body, e.from, kTol) && OnWaterplane(body, e.to, kTol)) {
        waterline.emplace_back(body.vertices[e.from].head<2>(), body.vertices[e.to].head<2>());
      } else {
        ++holes;
      }
    }
  }
  if (non_manifold > 0) q.problems.push_back(std::to_string(non_manifold) + " edges shared by more than two panels");
  if (flipped_edges > 0) {
    q.problems.push_back(std::to_string(flipped_edges) +
                         " edges whose two panels run it the same way (inconsistent orientation)");
  }
  if (holes > 0) q.problems.push_back(std::to_string(holes) + " open edges below the waterline (a hole in the mesh)");
  const bool one_loop = !WaterlineLoop(body, kTol).empty();
  q.closed_waterline = one_loop && holes == 0;
  if (!one_loop) q.problems.push_back("the open edges on z = 0 do not form one closed waterline");
  // Orientation: parity of a ray cast from just off each centroid along the normal, against the body's triangles
  // and the waterplane inside the waterline. Independent of the other panels' orientation. The direction is tilted
  // by a tiny fixed amount so that a ray of a symmetric mesh does not run exactly through an edge.
  const Vector3d tilt(0.7e-4, 1.3e-4, 0.3e-4);
  std::vector<std::array<int, 3>> tris;
  std::vector<int> tri_panel;
  for (int i = 0; i < body.size(); ++i) {
    const auto& v = body.panels[i].v;
    tris.push_back({v[0], v[1], v[2]});
    tri_panel.push_back(i);
    if (v[3] != v[2]) {
      tris.push_back({v[0], v[2], v[3]});
      tri_panel.push_back(i);
    }
  }
  const TriangleTree tree(body, std::move(tris), std::move(tri_panel));
  int first_inward = -1;
  for (int i = 0; i < body.size(); ++i) {
    const Panel& p = body.panels[i];
    if (!(p.area_m2 > 0)) continue;
    const Vector3d d = (p.normal + tilt).normalized();
    const Vector3d o = p.centroid + 1e-6 * p.diameter_m * d;
    int crossings = tree.Crossings(o, d, i);
    if (o.z() < 0 && d.z() > 0) {
      const Vector2d s = (o + (-o.z() / d.z()) * d).head<2>();
      bool inside = false;
      for (const auto& [a, b] : waterline) {
        if ((a.y() > s.y()) != (b.y() > s.y()) && s.x() < a.x() + (s.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x())) {
          inside = !inside;
        }
      }
      if (inside) ++crossings;
    }
    if (crossings % 2 == 1) {
      ++q.inward_normals;
      if (first_inward < 0) first_inward = i;
    }
  }
  if (q.inward_normals > 0) {
    q.problems.push_back(std::to_string(q.inward_normals) +
                         " panels with the normal pointing into the body (first: panel " +
                         std::to_string(first_inward) + ")");
  }
  return q;
}

// ---- hydrostatics --------------------------------------------------------------------------------------------------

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
