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
#include <utility>
#include <vector>

namespace cm
{

struct QuadAnalysisOptions
{
  /// Compute the Abel–Jacobi residual (closed, connected, genus ≥ 1 only).
  bool ComputeAbelJacobi = true;
  /// Which holomorphic form φ: -1 (default) picks among the candidates ζ_i, ζ_i ± ζ_j, ζ_i ± iζ_j the one whose
  /// zeros are all located, far (in the quad graph) from the singular vertices and well conditioned; k ≥ 0 uses
  /// candidate k (0..g-1 are ζ_1..ζ_g).
  int Form = -1;
  /// Locate the zeros of φ (found by the argument principle on the medial cells) inside flat charts of their
  /// neighbourhood (polynomial fits of the forms) and integrate ζ to them; off: zeros at their cells' vertices.
  bool RefineZeros = true;
  /// Radius (in quad rings) of the chart used for the sub-vertex location (zeros closer than this are located
  /// together), and the degree of the fitted polynomials f(z) in φ = f(z) dz.
  int ChartRings = 2;
  int FitDegree = 3;
  HodgeStarEstimate HodgeStar = HodgeStarEstimate::Symmetrized;
  /// The holomorphic forms of M_Q are solved on a triangulation of the unit squares (the flat cone metric, exact
  /// cotan weights), not on the quad graph itself: every quad is split Subdivision × Subdivision, every small
  /// square along a diagonal, and, with GradeCones, the triangles near each cone point of angle > 2π (valence
  /// k > 4) within GradingRadius are bisected (newest-vertex bisection) until their hypotenuse is at most
  /// max(GradingMinimumSize, (√2 / Subdivision)(r / GradingRadius)^γ), r the distance to the cone,
  /// γ = 1 − 0.8 · 4/k. The forms of the flat metric behave like z^(4/k − 1) dz at a cone: on a uniform grid the
  /// error they cause is first order everywhere (a dipole at each cone), graded meshes restore second order.
  /// Subdivision 1 without grading is the plain quad graph with unit edge weights. Lengths are in quad edges;
  /// GradingRadius 0 (default) is max(4, 0.075 √quads), a fixed fraction of the surface under refinement.
  int Subdivision = 2;
  /// Subdivision is lowered (down to 1) while quads × Subdivision² exceeds this.
  int MaximumSolverQuads = 400000;
  bool GradeCones = true;
  double GradingRadius = 0.0;
  double GradingMinimumSize = 1.0 / 256.0;
  /// Replaces D_Q = Σ (k − 4) v by this divisor (vertex, multiplicity); its degree must be 4(2g − 2) so that
  /// D − 4(φ) has degree 0. For negative controls: a divisor with one point moved is not a quad-mesh divisor.
  std::vector<std::pair<int, int>> Divisor;
  /// Canonical homology basis a_1..a_g, b_1..b_g as closed vertex walks along quad edges (e.g. a coarser mesh's
  /// AbelJacobiResult::Cycles through RefineWalks): the same basis ζ_1..ζ_g, hence the same candidate forms, on
  /// a refined mesh. Empty: tree-cotree on the quad mesh, reduced to a symplectic basis.
  std::vector<std::vector<int>> CanonicalCycles;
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
  int Vertex = -1;   // vertex of the cell found by the argument principle, or the chart centre when located
  int Order = 0;
  bool Refined = false;          // located in a flat chart (else at the vertex)
  std::complex<double> Offset{}; // position relative to the vertex in the chart (quad edge = 1)
  int GraphDistanceToSingular = -1; // quad-graph distance from Vertex to the nearest irregular vertex
  /// Zeros within ChartRings edges of each other form a cluster, located together in one chart (index of the
  /// cluster's first zero).
  int Cluster = -1;
  /// max |φ| over the mesh / max |f| on the unit circle around the cluster (φ = f dz in the chart; for a simple
  /// zero ≈ max|f| / |f'(z0)|): how far the located zeros move per relative error of φ. Infinity when not located.
  double Conditioning = 0.0;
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
  /// Size of the triangulation the forms were solved on (QuadAnalysisOptions::Subdivision, GradeCones).
  /// Subdivision and GradingRadius used (after QuadAnalysisOptions::MaximumSolverQuads and the automatic radius).
  int Subdivision = 1;
  double GradingRadius = 0.0;
  int SolverVertices = 0;
  int SolverTriangles = 0;
  /// The canonical basis used (closed vertex walks along quad edges): a_1..a_g, b_1..b_g.
  std::vector<std::vector<int>> Cycles;
  /// The quads are glued by translations only (trivial holonomy; true for vtkQuadFromFoliation's meshes): the
  /// quad charts' dz is then a global holomorphic 1-form with divisor D_Q / 4. In genus 2 the hyperelliptic
  /// involution of M_Q is then an automorphism of the quad mesh (z ↦ −z + c), and any computation that respects
  /// it gives μ(D_Q − 4(φ)) = 0 to rounding, whatever the discretization error.
  bool TranslationSurface = false;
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
/// The vertices keep their ids; the midpoint of edge e (MeshTopology numbering of `quads`) is vertex V + e.
SurfaceMesh RefineQuads(const SurfaceMesh& quads);

/// Closed vertex walks of `quads` as walks of RefineQuads(quads) (every edge through its midpoint).
std::vector<std::vector<int>> RefineWalks(const SurfaceMesh& quads, const std::vector<std::vector<int>>& walks);

/// dz of the quad charts as an edge cochain (oriented from lower to higher vertex id; each value ±1 or ±i), when
/// the quads of this closed connected mesh are glued by translations (trivial holonomy); empty otherwise.
Eigen::VectorXcd TranslationForm(const MeshTopology& topology);

} // namespace cm
