// Analysis of a quad mesh (DESIGN.md §4.9): valences and discrete curvature, the combinatorial Gauss–Bonnet
// identity, colorability and bipartiteness, the IMR 2017 singularity-index formula for faces with boundary
// (seed 003) and, for closed quad meshes of genus ≥ 1, the Abel–Jacobi residual μ(D_Q − 4(φ)) in the Jacobian of
// the quad-mesh Riemann surface M_Q (every quad a unit square; seed 001). Pure C++ (Eigen), no VTK.
//
// Conventions (see Documentation/QuadMeshAnalysis.md):
//  - valence k(v) = number of edges at v; q(v) = number of quads at v (q = k inside, q = k − 1 on the boundary).
//  - curvature K(v) = (π/2)(4 − k) at interior vertices, the turning angle (π/2)(2 − q) at boundary vertices, so
//    Σ K = 2πχ exactly: GaussBonnetResidual = Σ_int (4 − k) + Σ_bd (2 − q) − 4χ is an integer, 0 on every valid
//    quad mesh (it is an identity of V − E + F).
//  - singularity index (IMR 2017): k − 4 at interior vertices (valence 5 → +1, valence 3 → −1); on the boundary the
//    corner type n_c = round(θ/(π/2)) from the geometric interior angle θ (sum of the incident quads' angles) and
//    the boundary index q − n_c (0 when the mesh follows the corner's type).
#pragma once

#include "HolomorphicForms.h"
#include "MeshTopology.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <complex>
#include <map>
#include <string>
#include <vector>

namespace cm
{

struct QuadAnalysisOptions
{
  /// Compute the Abel–Jacobi residual (closed, connected, genus ≥ 1 only).
  bool ComputeAbelJacobi = true;
  /// Which holomorphic form φ: -1 (default) picks among the candidates ζ_i, ζ_i ± ζ_j, ζ_i ± iζ_j the one whose
  /// zeros are simple and farthest (in the quad graph) from the singular vertices and from each other; k ≥ 0 uses
  /// candidate k (0..g-1 are ζ_1..ζ_g).
  int Form = -1;
  /// Locate each zero of φ inside a flat chart of its vertex's neighbourhood (polynomial fit of the forms), and
  /// integrate ζ to it; off: zeros at the vertices found by the sign-change index.
  bool RefineZeros = true;
  /// Radius (in quad rings) of the chart used for the sub-vertex location, and the degree of the fitted
  /// polynomials f(z) in φ = f(z) dz.
  int ChartRings = 2;
  int FitDegree = 3;
  HodgeStarEstimate HodgeStar = HodgeStarEstimate::Symmetrized;
};

/// IMR 2017 (seed 003, eq. 17) for one connected face region with boundary.
struct BoundaryRegionResult
{
  int Component = 0;
  int EulerCharacteristic = 0;
  int BoundaryLoops = 0;
  /// −4χ + Σ_j (2 − n_cj) over the region's boundary vertices (n_c from the corner angles).
  int Predicted = 0;
  /// Σ (k − 4) over the region's interior vertices.
  int Found = 0;
  /// Σ (q − n_c) over the boundary vertices (boundary singularities: the mesh does not follow a corner's type).
  int BoundaryIndexSum = 0;
  /// Boundary vertices with n_c ≠ 2 (corners) and with q ≠ n_c.
  int Corners = 0;
  int MismatchedCorners = 0;
  /// Predicted == Found: the interior singularities are those the boundary angles require.
  bool Holds() const { return this->Predicted == this->Found; }
};

struct ZeroLocation
{
  int Vertex = -1;   // vertex found by the sign-change index
  int Order = 0;
  bool Refined = false;          // located in a flat chart (else at the vertex)
  std::complex<double> Offset{}; // position relative to the vertex in the chart (quad edge = 1)
  int GraphDistanceToSingular = -1; // quad-graph distance from Vertex to the nearest irregular vertex
};

struct AbelJacobiResult
{
  bool Computed = false;
  std::string Reason; // why it was not computed
  int Genus = 0;
  /// φ = Σ_i FormCoefficients[i] ζ_i, described by FormName (e.g. "zeta1+i*zeta2"); FormIndex in the candidates.
  int FormIndex = -1;
  std::string FormName;
  Eigen::VectorXcd FormCoefficients;
  std::vector<ZeroLocation> Zeros;
  /// μ(D_Q − 4(φ)) before reduction, and the reduced representative (μ − nearest lattice point).
  Eigen::VectorXcd Mu, Reduced;
  /// Distance to the nearest lattice point in the Jacobian's flat metric ‖z‖² = z* (Im Ω)⁻¹ z (invariant under a
  /// change of symplectic basis), the length of the shortest lattice vector, and their ratio (the residual).
  double Distance = 0.0;
  double ShortestLatticeVector = 0.0;
  double Residual = 0.0;
  /// The same residual with the zeros of φ placed at their vertices (no sub-vertex location).
  double VertexResidual = 0.0;
  /// Residual of every candidate form (same order as the candidates; NaN when its zeros were not simple).
  std::vector<double> CandidateResiduals;
  std::vector<std::string> CandidateNames;
  Eigen::MatrixXcd Omega;
  double SymmetryError = 0.0;
};

struct QuadMeshAnalysisResult
{
  int Vertices = 0, Edges = 0, Faces = 0;
  int EulerCharacteristic = 0;
  int BoundaryLoops = 0;
  int Components = 0;
  int Genus = 0; // sum over components
  bool Closed = true;
  /// Per vertex (unused vertices: valence 0, not boundary).
  std::vector<int> Valence, IncidentQuads;
  std::vector<char> OnBoundary;
  std::vector<double> Curvature;  // K(v), radians
  std::vector<int> Index;         // singularity index: k − 4 inside, q − n_c on the boundary
  std::vector<int> CornerType;    // n_c on the boundary, -1 inside
  std::vector<double> CornerAngle; // θ on the boundary (radians), 0 inside
  /// valence → number of used vertices with that many edges.
  std::map<int, int> ValenceHistogram;
  int GaussBonnetResidual = 0;
  /// All interior valences even (closed meshes: all valences); bipartite vertex graph.
  bool Colorable = false;
  bool Bipartite = false;
  std::vector<int> VertexColor; // BFS 2-colouring (proper iff Bipartite)
  std::vector<BoundaryRegionResult> BoundaryRegions; // one per component with boundary
  AbelJacobiResult AbelJacobi;
};

/// Analyses a quad mesh (closed or with boundary; several components allowed). Returns false with `error` set
/// (a message a user can act on) when the mesh is not a valid oriented manifold quad mesh.
bool AnalyzeQuadMesh(const SurfaceMesh& mesh, const QuadAnalysisOptions& options, QuadMeshAnalysisResult& result,
  std::string& error);

/// Each quad split into 2×2 (edge midpoints and face centroids added): the same quad-mesh surface M_Q, finer.
SurfaceMesh RefineQuads(const SurfaceMesh& quads);

/// μ reduced modulo Z^g + Ω Z^g: returns the distance to the nearest lattice point in the metric
/// ‖z‖² = z* (Im Ω)⁻¹ z and writes the reduced vector.
double LatticeDistance(const Eigen::MatrixXcd& omega, const Eigen::VectorXcd& mu, Eigen::VectorXcd* reduced);
/// Length of the shortest non-zero vector of Z^g + Ω Z^g in the same metric (enumerated over small coefficients).
double ShortestLatticeVector(const Eigen::MatrixXcd& omega);

} // namespace cm
