// Tangential gradients and waterline values of panel-centroid fields (see surface_gradient.h).
#include "rt_core/panel/surface_gradient.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <utility>

#include "rt_core/det_math.h"
#include "rt_core/panel/free_surface_mesh.h"
#include "rt_core/panel/mesh_internal.h"

namespace shipsim::panel {

using Eigen::Vector3d;
using mesh_detail::FormatNumber;
using mesh_detail::VertexCount;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string PanelName(const Mesh& m, int i) {
  std::string s = "panel " + std::to_string(i);
  if (m.rows > 0 && i < m.rows * m.cols) {
    s.append(" (row ").append(std::to_string(i / m.cols)).append(", column ").append(std::to_string(i % m.cols));
    s.push_back(')');
  }
  s.append(" at (")
      .append(FormatNumber(m.panels[i].centroid.x()))
      .append(", ")
      .append(FormatNumber(m.panels[i].centroid.y()))
      .append(", ")
      .append(FormatNumber(m.panels[i].centroid.z()))
      .append(") of ")
      .append(m.name.empty() ? std::string("the mesh") : m.name);
  return s;
}

// Sparse row-major mat-vec without temporaries.
void MatVec(const Eigen::SparseMatrix<double, Eigen::RowMajor>& a, const double* f, double* out, Eigen::Index stride) {
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* val = a.valuePtr();
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    double s = 0;
    for (int k = outer[i]; k < outer[i + 1]; ++k) s += val[k] * f[inner[k]];
    out[i * stride] = s;
  }
}

// The rows `wanted` (the first ones) of the least-squares pseudo-inverse of the weighted design matrix a (m x p):
// coefficients = out * rhs. By the normal equations and a cyclic Jacobi eigen-decomposition of them (fixed code, the
// same bits on every machine: Eigen's SVD would go to LAPACK here). Directions with an eigenvalue below drop_ratio of
// the largest are dropped (a flat neighbourhood leaves the normal slope undetermined: the minimum-norm solution sets it
// to 0); false when such a direction involves one of the first `checked` coefficients (a singular fit).
bool PseudoInverseRows(const Eigen::MatrixXd& a, int wanted, int checked, double drop_ratio, Eigen::MatrixXd* out) {
  const int p = static_cast<int>(a.cols()), rows = static_cast<int>(a.rows());
  // plain loops (Eigen would hand these products to BLAS, whose kernels depend on the CPU)
  Eigen::MatrixXd m(p, p);
  for (int i = 0; i < p; ++i) {
    for (int j = 0; j < p; ++j) {
      double sum = 0;
      for (int r = 0; r < rows; ++r) sum += a(r, i) * a(r, j);
      m(i, j) = sum;
    }
  }
  Eigen::MatrixXd v = Eigen::MatrixXd::Identity(p, p);
  for (int sweep = 0; sweep < 60; ++sweep) {
    double off = 0, diag = 0;
    for (int i = 0; i < p; ++i) {
      diag += m(i, i) * m(i, i);
      for (int j = i + 1; j < p; ++j) off += m(i, j) * m(i, j);
    }
    if (off <= 1e-32 * diag) break;
    for (int i = 0; i < p; ++i) {
      for (int j = i + 1; j < p; ++j) {
        if (m(i, j) == 0) continue;
        const double theta = (m(j, j) - m(i, i)) / (2 * m(i, j));
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), sn = t * c;
        for (int k = 0; k < p; ++k) {  // m <- m J (columns i, j)
          const double mi = m(k, i), mj = m(k, j);
          m(k, i) = c * mi - sn * mj;
          m(k, j) = sn * mi + c * mj;
        }
        for (int k = 0; k < p; ++k) {  // m <- J^T m (rows i, j)
          const double mi = m(i, k), mj = m(j, k);
          m(i, k) = c * mi - sn * mj;
          m(j, k) = sn * mi + c * mj;
        }
        for (int k = 0; k < p; ++k) {
          const double vi = v(k, i), vj = v(k, j);
          v(k, i) = c * vi - sn * vj;
          v(k, j) = sn * vi + c * vj;
        }
      }
    }
  }
  double lmax = 0;
  for (int i = 0; i < p; ++i) lmax = std::max(lmax, m(i, i));
  if (!(lmax > 0)) return false;
  Eigen::MatrixXd pinv_m = Eigen::MatrixXd::Zero(wanted, p);  // rows of (A^T A)^+
  for (int k = 0; k < p; ++k) {
    if (m(k, k) > drop_ratio * lmax) {
      for (int i = 0; i < wanted; ++i) {
        for (int j = 0; j < p; ++j) pinv_m(i, j) += v(i, k) / m(k, k) * v(j, k);
      }
    } else {
      double involved = 0;
      for (int i = 0; i < checked; ++i) involved += v(i, k) * v(i, k);
      if (involved > 1e-12) return false;
    }
  }
  out->resize(wanted, rows);
  for (int i = 0; i < wanted; ++i) {
    for (int r = 0; r < rows; ++r) {
      double sum = 0;
      for (int j = 0; j < p; ++j) sum += pinv_m(i, j) * a(r, j);
      (*out)(i, r) = sum;
    }
  }
  return true;
}

}  // namespace

std::expected<SurfaceGradient, std::string> SurfaceGradient::Build(const Mesh& mesh, const SurfaceGradientOptions& o) {
  const int n = mesh.size();
  if (n == 0) return std::unexpected("SurfaceGradient: the mesh " + mesh.name + " has no panels");
  if (o.min_neighbours < 1) return std::unexpected(std::string("SurfaceGradient: min_neighbours must be >= 1"));
  if (!(o.crease_angle_deg > 0) || !(o.crease_angle_deg <= 180)) {
    return std::unexpected(std::string("SurfaceGradient: crease_angle_deg must be in (0, 180]"));
  }
  const double cos_crease = dmath::Cos(o.crease_angle_deg * std::numbers::pi / 180.0);
  // vertex -> panels
  std::vector<std::vector<int>> at_vertex(mesh.vertices.size());
  for (int i = 0; i < n; ++i) {
    const Panel& p = mesh.panels[i];
    for (int k = 0; k < VertexCount(p); ++k) {
      if (p.v[k] < 0 || p.v[k] >= static_cast<int>(mesh.vertices.size())) {
        return std::unexpected("SurfaceGradient: " + PanelName(mesh, i) + " has a vertex index out of range");
      }
      at_vertex[p.v[k]].push_back(i);
    }
    if (!(p.normal.squaredNorm() > 0.5) || !(p.area_m2 > 0)) {
      return std::unexpected("SurfaceGradient: " + PanelName(mesh, i) + " has no area");
    }
  }
  constexpr int kMaxRings = 6;
  std::vector<char> in_set(n, 0);
  std::vector<int> ring, frontier;
  // The neighbourhood of panel i: rings of panels sharing a vertex until there are `needed`; unless cross_creases, a
  // neighbour joins only through a ring panel whose normal is within crease_angle_deg of its own.
  auto neighbourhood = [&](int i, int needed, bool cross_creases, std::vector<int>* hood) {
    hood->clear();
    frontier.assign(1, i);
    in_set[i] = 1;
    for (int r = 0; r < kMaxRings && static_cast<int>(hood->size()) < needed && !frontier.empty(); ++r) {
      ring.clear();
      for (int p : frontier) {
        const Panel& pp = mesh.panels[p];
        for (int k = 0; k < VertexCount(pp); ++k) {
          for (int q : at_vertex[pp.v[k]]) {
            if (in_set[q] || (!cross_creases && mesh.panels[q].normal.dot(pp.normal) < cos_crease)) continue;
            in_set[q] = 1;
            ring.push_back(q);
          }
        }
      }
      std::sort(ring.begin(), ring.end());
      hood->insert(hood->end(), ring.begin(), ring.end());
      frontier.swap(ring);
    }
    in_set[i] = 0;
    for (int q : *hood) in_set[q] = 0;
  };

  // The fit of panel i over `hood`: gradient weights per neighbour (the centre's is minus their sum). Two steps:
  // (1) the 3-D plane f_i + (a, b, g) . (u, v, w), whose g (the normal slope, a first estimate) makes linear fields
  // exact; (2) the fit in (u, v) (plane or quadratic) of f_j - f_i - g w_j. Fitting g jointly with the quadratic
  // terms instead would be ill-conditioned (w is nearly a quadratic in (u, v) on a smooth surface) and measured
  // several times less accurate at the waterline row.
  std::vector<int> hood;
  std::vector<Vector3d> weights, best_weights;
  std::vector<int> best_hood;
  auto fit = [&](int i, bool quadratic) -> double {  // the stencil's amplification, or -1 when singular
    const Panel& pi = mesh.panels[i];
    const int m = static_cast<int>(hood.size());
    const int p = quadratic ? 5 : 2;
    if (m < p + 1) return -1.0;
    const Vector3d nn = pi.normal;
    Vector3d e = Vector3d::UnitX();
    if (std::abs(nn.y()) < std::abs(nn.x()) && std::abs(nn.y()) <= std::abs(nn.z())) {
      e = Vector3d::UnitY();
    } else if (std::abs(nn.z()) < std::abs(nn.x()) && std::abs(nn.z()) < std::abs(nn.y())) {
      e = Vector3d::UnitZ();
    }
    const Vector3d tu = (e - e.dot(nn) * nn).normalized();
    const Vector3d tv = nn.cross(tu);
    double h = 0;
    for (int q : hood) h += (mesh.panels[q].centroid - pi.centroid).norm();
    h /= m;
    Eigen::MatrixXd a1(m, 3), a2(m, p);
    Eigen::VectorXd sw(m), w(m);
    for (int r = 0; r < m; ++r) {
      const Vector3d d = (mesh.panels[hood[r]].centroid - pi.centroid) / h;
      const double u = d.dot(tu), v = d.dot(tv);
      w[r] = d.dot(nn);
      sw[r] = 1.0 / std::max(d.norm(), 1e-12);  // least-squares weight 1 / distance^2
      a1.row(r) << u * sw[r], v * sw[r], w[r] * sw[r];
      a2(r, 0) = u * sw[r];
      a2(r, 1) = v * sw[r];
      if (quadratic) {
        a2(r, 2) = u * u * sw[r];
        a2(r, 3) = u * v * sw[r];
        a2(r, 4) = v * v * sw[r];
      }
    }
    Eigen::MatrixXd p1, p2;
    // step 1 may leave g undetermined (flat); step 2 must be well-conditioned in every coefficient (a face two panels
    // wide leaves the quadratic nearly undetermined across it: then the next attempt)
    if (!PseudoInverseRows(a1, 3, 2, 1e-14, &p1) || !PseudoInverseRows(a2, 2, p, 1e-9, &p2)) return -1.0;
    // g = p1.row(2) S df; (a, b) = p2 S (df - g w) = p2 S df - (p2 S w) g
    Eigen::Vector2d pw = Eigen::Vector2d::Zero();
    for (int r = 0; r < m; ++r) pw += p2.col(r) * (sw[r] * w[r]);
    weights.resize(m);
    for (int r = 0; r < m; ++r) {
      const double ca = (p2(0, r) - pw[0] * p1(2, r)) * sw[r], cb = (p2(1, r) - pw[1] * p1(2, r)) * sw[r];
      weights[r] = (ca * tu + cb * tv) / h;
    }
    double amp = 0;  // the gradient of data of size 1 at distance h: O(1) for a well-posed stencil
    for (const Vector3d& wr : weights) amp += wr.squaredNorm();
    return std::sqrt(amp) * h;
  };

  std::vector<Eigen::Triplet<double>> tx, ty, tz;
  const int needed_quadratic = std::max(o.min_neighbours, 6), needed_plane = std::max(o.min_neighbours, 3);
  for (int i = 0; i < n; ++i) {
    // The requested fit on this side of any crease; else across creases (a face one panel wide, the transom); else
    // the plane fit (a face two panels wide leaves the quadratic undetermined across it). The first whose stencil
    // amplifies data by at most kMaxAmplification (|gradient weights| h, about 1 for a centred stencil, 2-3 for a
    // one-sided one) is taken, else the least amplifying one.
    constexpr double kMaxAmplification = 20.0;
    double best_amp = -1;
    for (int attempt = 0; attempt < 4; ++attempt) {
      const bool quadratic = o.quadratic && attempt < 2;
      if (!o.quadratic && attempt >= 2) break;
      neighbourhood(i, quadratic ? needed_quadratic : needed_plane, attempt % 2 == 1, &hood);
      const double amp = fit(i, quadratic);
      if (amp >= 0 && (best_amp < 0 || amp < best_amp)) {
        best_amp = amp;
        best_hood = hood;
        best_weights = weights;
      }
      if (amp >= 0 && amp <= kMaxAmplification) break;
    }
    if (best_amp < 0) {
      return std::unexpected("SurfaceGradient: singular fit at " + PanelName(mesh, i) + " (" +
                             std::to_string(hood.size()) + " neighbours, too few or collinear)");
    }
    hood.swap(best_hood);
    weights.swap(best_weights);
    Vector3d diag = Vector3d::Zero();
    for (size_t r = 0; r < hood.size(); ++r) {
      tx.emplace_back(i, hood[r], weights[r].x());
      ty.emplace_back(i, hood[r], weights[r].y());
      tz.emplace_back(i, hood[r], weights[r].z());
      diag -= weights[r];
    }
    tx.emplace_back(i, i, diag.x());
    ty.emplace_back(i, i, diag.y());
    tz.emplace_back(i, i, diag.z());
  }
  SurfaceGradient out;
  out.dx_.resize(n, n);
  out.dy_.resize(n, n);
  out.dz_.resize(n, n);
  out.dx_.setFromTriplets(tx.begin(), tx.end());
  out.dy_.setFromTriplets(ty.begin(), ty.end());
  out.dz_.setFromTriplets(tz.begin(), tz.end());
  out.dx_.makeCompressed();
  out.dy_.makeCompressed();
  out.dz_.makeCompressed();
  return out;
}

void SurfaceGradient::Tangential(const Eigen::Ref<const Eigen::VectorXd>& f, Eigen::Ref<Eigen::Matrix3Xd> grad) const {
  const Eigen::Index n = size();
  if (grad.cols() != n) return;
  if (f.size() != n) {
    grad.setConstant(kNaN);
    return;
  }
  // Eigen::Ref<const VectorXd> has unit inner stride; Matrix3Xd columns are contiguous, rows 3 apart.
  const Eigen::Index stride = grad.outerStride();
  MatVec(dx_, f.data(), grad.data(), stride);
  MatVec(dy_, f.data(), grad.data() + 1, stride);
  MatVec(dz_, f.data(), grad.data() + 2, stride);
}

// ------------------------------------------------------------------------------------------------------------------

std::expected<WaterlineOperator, std::string> WaterlineOperator::Build(const Mesh& body, int order) {
  if (order != 1 && order != 2) return std::unexpected(std::string("WaterlineOperator: order must be 1 or 2"));
  const std::vector<int> loop = WaterlineLoop(body);
  if (loop.empty()) {
    return std::unexpected("WaterlineOperator: the body " + body.name + " has no closed waterline on z = 0");
  }
  const auto edges = mesh_detail::Edges(body);
  std::map<std::pair<int, int>, std::vector<int>> edge_panels;
  for (int i = 0; i < body.size(); ++i) {
    const Panel& pp = body.panels[i];
    const int nv = VertexCount(pp);
    for (int k = 0; k < nv; ++k) {
      const int x0 = pp.v[k], x1 = pp.v[(k + 1) % nv];
      edge_panels[{std::min(x0, x1), std::max(x0, x1)}].push_back(i);
    }
  }
  const int nl = static_cast<int>(loop.size());
  WaterlineOperator out;
  out.edges_.reserve(nl);
  for (int j = 0; j < nl; ++j) {
    const int a = loop[j], b = loop[(j + 1) % nl];
    const auto it = edges.find({std::min(a, b), std::max(a, b)});
    if (it == edges.end() || it->second.count != 1) {
      return std::unexpected("WaterlineOperator: waterline edge " + std::to_string(j) + " of " + body.name +
                             " is not an open panel edge");
    }
    WaterlineEdge e;
    const Vector3d& pa = body.vertices[a];
    const Vector3d& pb = body.vertices[b];
    e.midpoint = 0.5 * (pa + pb);
    e.midpoint.z() = 0;
    e.length_m = (pb - pa).norm();
    e.panel = it->second.panel;
    // The column below the edge: from the owning panel through the edge opposite the one it enters by (rows 0, 1, 2 of
    // a structured grid, i * cols + j; the ladder of a ship hull's end patch), stopping at a triangle. Arc length s
    // along the column's centre line (edge midpoint, centroid, edge midpoint, ...) from the waterline.
    std::array<int, 3> col{-1, -1, -1};
    std::array<double, 3> s{0, 0, 0};
    int count = 0;
    int p = e.panel, ea = a, eb = b;
    Vector3d top = 0.5 * (pa + pb);
    double s_top = 0;
    while (p >= 0 && count < order + 1) {
      const Panel& pp = body.panels[p];
      col[count] = p;
      s[count] = s_top + (pp.centroid - top).norm();
      ++count;
      if (VertexCount(pp) != 4) break;
      int k = 0;  // the position of the entry edge (ea, eb) in the panel's cycle, in either direction
      while (k < 4 && !((pp.v[k] == ea && pp.v[(k + 1) % 4] == eb) || (pp.v[k] == eb && pp.v[(k + 1) % 4] == ea))) ++k;
      if (k == 4) break;
      const int c = pp.v[(k + 2) % 4], d = pp.v[(k + 3) % 4];
      const Vector3d bottom = 0.5 * (body.vertices[c] + body.vertices[d]);
      s_top = s[count - 1] + (bottom - pp.centroid).norm();
      top = bottom;
      // the other panel on that edge (none on an open edge, ambiguous on a non-manifold one: the column ends)
      const auto next = edge_panels.find({std::min(c, d), std::max(c, d)});
      int other = -1;
      if (next != edge_panels.end() && next->second.size() == 2) {
        other = next->second[0] == p ? next->second[1] : next->second[0];
      }
      p = other;
      ea = c;
      eb = d;
    }
    if (count < 2) {
      return std::unexpected("WaterlineOperator: waterline edge " + std::to_string(j) + " of " + body.name +
                             " has no body column of at least two panels below it (" + PanelName(body, e.panel) + ")");
    }
    // Lagrange weights in s, evaluated at s = 0.
    for (int k = 0; k < count; ++k) {
      double w = 1;
      for (int l = 0; l < count; ++l) {
        if (l != k) w *= (0 - s[l]) / (s[k] - s[l]);
      }
      e.panels[k] = col[k];
      e.weights[k] = w;
    }
    // The normal at the waterline: the column's normals extrapolated the same way, without its component along the
    // edge, over the length of its horizontal part.
    Vector3d nw = Vector3d::Zero();
    for (int k = 0; k < count; ++k) nw += e.weights[k] * body.panels[col[k]].normal;
    Vector3d t = pb - pa;
    t.z() = 0;
    if (t.norm() > 0) {
      t.normalize();
      nw -= nw.dot(t) * t;
    }
    const double hn = nw.head<2>().norm();
    if (!(hn > 1e-6 * nw.norm())) {
      return std::unexpected("WaterlineOperator: the body normal at waterline edge " + std::to_string(j) + " of " +
                             body.name + " is vertical");
    }
    e.normal = nw / hn;
    out.edges_.push_back(e);
  }
  return out;
}

void WaterlineOperator::Extrapolate(const Eigen::Ref<const Eigen::VectorXd>& body_field,
                                    Eigen::Ref<Eigen::VectorXd> at_edges) const {
  if (at_edges.size() != size()) return;
  for (int j = 0; j < size(); ++j) {
    const WaterlineEdge& e = edges_[j];
    double v = 0;
    for (int k = 0; k < 3; ++k) {
      if (e.panels[k] < 0) continue;
      if (e.panels[k] >= body_field.size()) {
        v = kNaN;
        break;
      }
      v += e.weights[k] * body_field[e.panels[k]];
    }
    at_edges[j] = v;
  }
}

}  // namespace shipsim::panel
