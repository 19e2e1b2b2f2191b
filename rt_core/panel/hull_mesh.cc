// Ship hulls from their offsets (see hull_mesh.h): each section cut at the draft and re-sampled by girth, stations
// placed on the sections, both sides built as one grid.
#include "rt_core/panel/hull_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rt_core/panel/mesh_internal.h"

namespace shipsim::panel {

using Eigen::Vector2d;
using mesh_detail::BuildTwoSidedHull;
using mesh_detail::FormatNumber;
using mesh_detail::MeshBuilder;

namespace mesh_detail {

Mesh BuildTwoSidedHull(std::string name, const std::vector<double>& xs, const std::vector<std::vector<Vector2d>>& sec,
                       int end_columns) {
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
  // The end patches: m panels across (their vertices on the straight line between the two sides' ones), so that the
  // cross flow round a bluff end (a bulb cut at the FP, a transom) is resolved across its width, not one panel.
  const int m = std::max(1, end_columns);
  auto across = [&](int k, int i, int c) {  // vertex c of m across station k's girth point i
    if (c == 0) return sb[at(k, i)];
    if (c == m) return pt[at(k, i)];
    const Vector2d q = sec[k][i];
    return b.Vertex({xs[k], -q.x() + 2.0 * q.x() * c / m, q.y()});
  };
  for (int i = 0; i < ng && aft_open; ++i) {  // seen from astern: starboard on the right
    for (int c = 0; c < m; ++c)
      b.Add(across(0, i + 1, c), across(0, i, c), across(0, i, c + 1), across(0, i + 1, c + 1));
  }
  for (int i = 0; i < ng && fwd_open; ++i) {  // seen from ahead: port on the right
    for (int c = 0; c < m; ++c)
      b.Add(across(n, i, c), across(n, i + 1, c), across(n, i + 1, c + 1), across(n, i, c + 1));
  }
  return b.Finish(ng, cols, !aft_open && !fwd_open, grid_complete);
}

}  // namespace mesh_detail

namespace {

std::string SectionName(const HullOffsets::Section& s) {
  return (s.id != 0 ? "section " + std::to_string(s.id) : std::string("section")) + " at x = " + FormatNumber(s.x_m) + " m";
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
    throw std::invalid_argument(SectionName(s) + ": reaches only " + FormatNumber(top) + " m above base, below the draft " +
                                FormatNumber(draft) + " m");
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

}  // namespace

Mesh MakeShipHull(const HullOffsets& offsets, double draft_m, int n_length, int n_girth, int end_columns) {
  const std::string who = "MakeShipHull(" + (offsets.name.empty() ? std::string("hull") : offsets.name) + "): ";
  if (!(draft_m > 0) || n_length < 1 || n_girth < 1 || end_columns < 1) {
    throw std::invalid_argument(who + "needs draft > 0, n_length >= 1, n_girth >= 1, end_columns >= 1");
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
  if (first < 0) throw std::invalid_argument(who + "every section is above the draft " + FormatNumber(draft_m) + " m");
  for (int i = first; i <= last; ++i) {
    if (w[i].dry) {
      throw std::invalid_argument(who + SectionName(s[i]) + " is dry (keel " + FormatNumber(w[i].keel_z) +
                                  " m above base, draft " + FormatNumber(draft_m) + " m) between wetted sections");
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
  return BuildTwoSidedHull(offsets.name.empty() ? "ship hull" : offsets.name, xs, sec, end_columns);
}

}  // namespace shipsim::panel
