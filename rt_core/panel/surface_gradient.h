// Derivatives of panel-centroid fields on a body mesh, for the second-order (mean drift) pressure of
// drift.h: the tangential gradient on the body surface and the waterline values of a field.
//
// SurfaceGradient: the gradient of a field f given at the panel centroids, in the panel's tangent plane, by a
// weighted least-squares fit over the panel's neighbourhood (the panels sharing a vertex with it, and their
// neighbours when that is too few points for the fit): the fit is a polynomial in the local tangent-plane
// coordinates (u, v) of panel i, f(u, v) = f_i + a u + b v (+ c u^2 + d uv + e v^2), and the gradient is a t_u + b t_v.
// (u, v, w) are the components of the neighbour centroid's offset c_j - c_i along t_u, t_v and the panel normal n_i;
// the linear part of the fit is the full 3-D f_i + (a, b, g) . (u, v, w), so that fields linear in x, y, z have exact
// gradients on any mesh, curved or creased (projecting on the tangent plane alone aliases their normal slope into
// the fit through the curvature). It is fitted in two steps: g from the 3-D plane fit (undetermined and 0 on a flat
// neighbourhood), then a, b (and the quadratic) from f_j - f_i - g w_j in (u, v); fitting g jointly with the
// quadratic is ill-conditioned (w is nearly quadratic in (u, v) on a smooth surface) and was measured 2-3 times less
// accurate on the hemisphere. g itself is not used: the normal derivative is not this class's business. Weights
// 1/|c_j - c_i|^2. Neighbourhoods do not cross creases (SurfaceGradientOptions::crease_angle_deg), so the fit is
// one-sided at a crease; where that fails (a face one panel wide like a narrow transom, or two wide, which leaves
// the quadratic undetermined across it, or a stencil that amplifies data more than 20 times |f| / h) the fit is
// retried across creases, then as a plane. Deterministic: plain loops and a Jacobi eigen-solver, no BLAS/LAPACK.
// Measured accuracy: docs/seakeeping.md ("Gradients on the body and the waterline").
// Works on any closed or open panel mesh (structured grids, the ship hull's end patches, triangles), not only on
// structured grids (spline_gradient.h is for the structured free surface). The normal component of the full
// gradient is not this class's business: the body boundary condition gives it (drift.h adds it).
// Build() allocates (off the real-time path); Tangential() allocates nothing, takes no locks, throws nothing.
//
// WaterlineOperator: the body's waterline as the edges of WaterlineLoop(body) (free_surface_mesh.h), in that order
// (edge j runs from loop[j] to loop[j + 1]; the free surface's column j starts on it), with for each edge its
// midpoint on z = 0, its length, the normal for the waterline integral and the weights that extrapolate a
// panel-centroid field of the body to the edge's midpoint (from the panels of the body column below the edge:
// row 0, 1, 2 of a structured grid). Extrapolate() allocates nothing.
// The column is found topologically (from the owning panel through the edge opposite the one it is entered by), so
// it is row 0, 1, 2 of a structured grid's column (panel i * cols + j) and the ladder of a ship hull's end patch;
// it stops at a triangle (the hemisphere's pole). The weights are Lagrange in the arc length s along the column's
// centre line (edge midpoint, centroid, edge midpoint, ... from the waterline), evaluated at s = 0; a column shorter
// than order + 1 panels takes the order it has (at least 1). The normal is the column's normals extrapolated with
// the same weights, its component along the edge removed.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <expected>
#include <string>
#include <vector>

#include "rt_core/panel/mesh.h"

namespace shipsim::panel {

struct SurfaceGradientOptions {
  bool quadratic = true;   // fit a quadratic (5 coefficients) rather than a plane (2)
  int min_neighbours = 8;  // grow the neighbourhood by a ring until it has at least this many panels
  // A neighbour joins the neighbourhood only through a panel whose normal is within this angle of its own: the
  // neighbourhood does not cross a crease (a cylinder's bottom edge, a hull's stem, its end patches). Smooth meshes
  // have dihedral angles of the order of the panel's angular size, well below this.
  double crease_angle_deg = 60;
};

class SurfaceGradient {
 public:
  // Errors: an empty mesh, a panel without enough neighbours for the fit (named), a singular fit.
  static std::expected<SurfaceGradient, std::string> Build(const Mesh& mesh, const SurfaceGradientOptions& o = {});

  int size() const { return static_cast<int>(dx_.rows()); }
  // grad (3 x n) = the tangential gradient of f (n values at the centroids), in the mesh frame. grad with other than
  // n columns is left alone; f of the wrong size gives NaN.
  void Tangential(const Eigen::Ref<const Eigen::VectorXd>& f, Eigen::Ref<Eigen::Matrix3Xd> grad) const;

  // The three n x n sparse operators (grad_x f = dx() f, ...), for tests.
  const Eigen::SparseMatrix<double, Eigen::RowMajor>& dx() const { return dx_; }
  const Eigen::SparseMatrix<double, Eigen::RowMajor>& dy() const { return dy_; }
  const Eigen::SparseMatrix<double, Eigen::RowMajor>& dz() const { return dz_; }

 private:
  Eigen::SparseMatrix<double, Eigen::RowMajor> dx_, dy_, dz_;
};

struct WaterlineEdge {
  Eigen::Vector3d midpoint = Eigen::Vector3d::Zero();  // on z = 0
  double length_m = 0;
  // The normal for the waterline integral -1/2 rho g oint zeta_r^2 n dl: the body normal at the waterline (out of
  // the body) divided by the length of its horizontal part, so that n dl integrates over the wetted strip between
  // z = 0 and zeta_r on a flared side (exactly the horizontal normal on a wall-sided one).
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  int panel = -1;                        // the body panel owning the edge (row 0)
  std::array<int, 3> panels{-1, -1, -1};  // the panels whose centroid values are extrapolated (unused: -1)
  std::array<double, 3> weights{0, 0, 0};
};

class WaterlineOperator {
 public:
  // order 1: linear extrapolation from two panels of the column, 2: quadratic from three.
  // Errors: no closed waterline, a waterline edge without a body column below it.
  static std::expected<WaterlineOperator, std::string> Build(const Mesh& body, int order = 2);

  const std::vector<WaterlineEdge>& edges() const { return edges_; }
  int size() const { return static_cast<int>(edges_.size()); }
  // at_edges (size()) = the field extrapolated to each edge's midpoint (at_edges of another size is left alone; a
  // body_field too short for the operator gives NaN).
  void Extrapolate(const Eigen::Ref<const Eigen::VectorXd>& body_field, Eigen::Ref<Eigen::VectorXd> at_edges) const;

 private:
  std::vector<WaterlineEdge> edges_;
};

}  // namespace shipsim::panel
