// Flat metrics with cone angles kπ/2 in the conformal class of a triangle surface (DESIGN.md §4.11, seed 001).
//
// A quad mesh is a flat metric whose cones have angles kπ/2 (k quads at a vertex). Given a divisor of cones
// (vertex, valence k), the discrete conformal factor u (lengths l_ij ↦ e^{(u_i + u_j)/2} l_ij) with angle sum
// Θ_v = k_v π/2 at every vertex is the minimiser of the convex energy of Springborn–Schröder–Pinkall 2008: its
// gradient is Θ − (angle sums), its Hessian the cotan Laplacian of the scaled metric. Newton's method on it, with
// the triangulation kept Delaunay for the scaled metric by Ptolemy flips (the discrete conformal class in Penner
// coordinates, Gillespie–Springborn–Crane 2021), so that every iterate is a Euclidean metric and a solution
// exists for every divisor that satisfies Gauss–Bonnet. The start is the intrinsic Delaunay triangulation of the
// input (Euclidean flips in its own metric, §4.10).
//
// Whether a quad mesh with these cones can exist is then checked two ways, which agree in the continuum: the
// rotational holonomy of the flat metric on a canonical homology basis must be a multiple of π/2 (seed 001's
// holonomy condition), and the Abel–Jacobi residual μ(D − 4(φ)) of the divisor D = Σ (k_v − 4) v must vanish in
// the Jacobian J(M) (seed 001, "Quad-Mesh Abel–Jacobi Condition"). Pure C++ (Eigen), no VTK.
#pragma once

#include "IntrinsicTriangulation.h"
#include "MeshTopology.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <array>
#include <complex>
#include <memory>
#include <string>
#include <vector>

namespace cm
{

/// A cone of the divisor: the vertex gets angle Valence · π/2 (Valence quads meet there). Vertices that are not
/// listed are regular: valence 4 inside, 2 on the boundary (angle 2π, resp. a straight boundary).
struct Cone
{
  int Vertex = -1;
  int Valence = 4;
};

struct ConeMetricOptions
{
  /// Newton stops when every angle sum is within this of its target (radians).
  double Tolerance = 1e-10;
  int MaxIterations = 100;
  /// Closed surfaces of genus ≥ 1: compute the holonomy on the canonical basis and the Abel–Jacobi residual.
  bool ComputeHolonomy = true;
  bool ComputeAbelJacobi = true;
};

/// Rotation of parallel transport once around a canonical basis loop, modulo π/2 in (−π/4, π/4]. Only this is
/// defined by the homology class: loops of one class differ by loops around cones, which rotate by kπ/2.
struct LoopHolonomy
{
  std::string Name; // "a1", ..., "bg"
  double Rotation = 0.0;
  /// The loop on the input as a closed vertex walk (HolomorphicForms::ACycles / BCycles).
  std::vector<int> Walk;
};

struct ConeMetric
{
  /// Set when ComputeConeMetric refused its input (several components, an invalid divisor) rather than failed.
  bool InvalidInput = false;
  /// Target valence per vertex (Θ_v = Valence[v] π/2).
  std::vector<int> Valence;
  /// Σ_inside (4 − k) + Σ_boundary (2 − k), and 4χ: equal for a divisor that satisfies Gauss–Bonnet.
  int DivisorIndex = 0, FourChi = 0;
  /// Log conformal factor per vertex, shifted so that the flat surface has the input's area.
  Eigen::VectorXd U;
  /// The Delaunay triangulation of the flat metric (same vertices as the input; its lengths are Penner
  /// coordinates) and the flat length of each of its edges, e^{(u_i + u_j)/2} l_e.
  std::shared_ptr<IntrinsicTriangulation> Triangulation;
  Eigen::VectorXd FlatLengths;
  int Iterations = 0;
  bool Converged = false;
  /// Ptolemy flips made while solving (after the Euclidean flips to the intrinsic Delaunay start).
  long long Flips = 0;
  /// max_v |Θ_v − angle sum at v| of the flat metric (radians).
  double CurvatureError = 0.0;
  /// ln(max e^{2u} / min e^{2u}) over the vertices that are not cones: how unevenly the flat metric scales area
  /// (what cone placement reduces).
  double LogAreaFactorSpread = 0.0;
  /// Genus ≥ 1, closed: the holonomy on a_1..a_g, b_1..b_g and the largest |Rotation|.
  std::vector<LoopHolonomy> Holonomy;
  double MaxHolonomyDeviation = 0.0;
  /// Abel–Jacobi residual of the divisor: μ(D − 4(φ)) in C^g for the normalised forms ζ (∮_{a_j} ζ_i = δ_ij), φ =
  /// ζ_1 with its zeros at vertices, reduced modulo Z^g + Ω Z^g; Residual is its distance to the lattice over the
  /// shortest lattice vector. AbelJacobiReason says why it was not computed.
  bool AbelJacobiComputed = false;
  std::string AbelJacobiReason;
  Eigen::VectorXcd AbelJacobiValue;
  double AbelJacobiResidual = 0.0;
  /// The same residual read from the holonomy (AbelJacobiFromHolonomy: hol(a_i) ≡ −(π/2) Y_i, hol(b_i) ≡ (π/2) X_i
  /// for r = X + Ω Y), over the shortest lattice vector: exact for the discrete metric, whereas AbelJacobiResidual
  /// puts the zeros of φ at vertices (an error of the order of the edge length on genus ≥ 2).
  double HolonomyResidual = 0.0;
  double SolveMs = 0.0, FormsMs = 0.0;
};

/// Computes the flat cone metric of a connected, oriented manifold triangle mesh (closed or with boundary) that
/// passed ValidateSurface. Returns false with `error` set when the divisor is invalid (a vertex out of range or
/// listed twice, a valence < 1, Gauss–Bonnet violated: the message gives both sides) or Newton's method fails.
bool ComputeConeMetric(const SurfaceMesh& mesh, const MeshTopology& topology, const std::vector<Cone>& cones,
  const ConeMetricOptions& options, ConeMetric& result, std::string& error);

/// Angles of a triangle with side lengths a, b, c opposite each, extended continuously past the triangle
/// inequality (angle π opposite a side longer than the other two together, 0 at the other corners).
std::array<double, 3> TriangleAngles(double a, double b, double c);

} // namespace cm
