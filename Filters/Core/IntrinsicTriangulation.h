// Intrinsic triangulations of a triangle surface (DESIGN.md §4.10): the surface's own metric is given by edge
// lengths only, edges are flipped to the intrinsic Delaunay triangulation on the same vertex set (Bobenko–Springborn
// 2007) and every intrinsic edge keeps an integer chain of input edges homotopic to it rel endpoints, so closed
// 1-forms of the input transfer exactly. Cotan weights, Laplacian, codifferential and inner product are computed
// from the lengths. Pure C++ (Eigen), no VTK.
//
// The connectivity is halfedge based and allows what intrinsic flips create: self-edges (both ends at one vertex)
// and several edges between the same two vertices (a Δ-complex, not a simplicial complex). Intrinsic edge ids are
// stable under flips (a flip rewrites its edge in place), so there are as many intrinsic edges as input edges.
#pragma once

#include "MeshTopology.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace cm
{

struct IntrinsicDelaunayOptions
{
  /// An interior edge is flipped when its opposite angles α, β sum past π by more than this much, measured as
  /// cos α + cos β < −Tolerance (= −2 sin((α+β−π)/2) cos((α−β)/2); scale free, and rounding on exactly
  /// cocircular quads stays far below it).
  double Tolerance = 1e-12;
  /// Upper bound on the number of flips; 0: 50 × the edge count + 1000. Exact arithmetic always terminates; the
  /// bound only stops a degenerate input from looping on rounding.
  long long MaxFlips = 0;
};

struct IntrinsicDelaunayReport
{
  int Flips = 0;
  /// False when the flip bound was hit; NonDelaunayEdges then counts the interior edges still not Delaunay.
  bool Converged = true;
  int NonDelaunayEdges = 0;
  /// Interior edges that are not Delaunay but cannot be flipped (both sides in one face, or a degenerate quad).
  int UnflippableEdges = 0;
  /// Longest input-edge chain of an intrinsic edge (1 when nothing was flipped).
  int LongestChain = 1;
};

class IntrinsicTriangulation
{
public:
  /// One input edge with its integer coefficient; the input edge is oriented low→high (DESIGN.md §3).
  using ChainTerm = std::pair<int, int>;

  /// The input triangulation with the lengths of its straight edges. Throws std::invalid_argument unless the
  /// topology is an oriented manifold triangle mesh (closed or with boundary).
  IntrinsicTriangulation(const MeshTopology& topology, const std::vector<Eigen::Vector3d>& points);
  /// The same with given edge lengths (one per input edge, satisfying the triangle inequality on every face).
  IntrinsicTriangulation(const MeshTopology& topology, const Eigen::VectorXd& edgeLengths);

  int NumberOfVertices() const { return this->NumVertices; }
  int NumberOfEdges() const { return static_cast<int>(this->Lengths.size()); }
  int NumberOfFaces() const { return static_cast<int>(this->FaceHalfedges.size()); }
  int NumberOfInputEdges() const { return this->NumInputEdges; }

  /// Halfedges 2e and 2e + 1 are the two sides of edge e; edge e is oriented along halfedge 2e (for an unflipped
  /// edge: the input orientation, low→high id).
  static int Twin(int h) { return h ^ 1; }
  static int Edge(int h) { return h >> 1; }
  /// Next halfedge counterclockwise in its face (-1 on the outer side of a boundary edge).
  int Next(int h) const { return this->NextHalfedge[h]; }
  int Face(int h) const { return this->HalfedgeFace[h]; }
  int Tail(int h) const { return this->TailVertex[h]; }
  int Head(int h) const { return this->TailVertex[h ^ 1]; }
  int FaceHalfedge(int f) const { return this->FaceHalfedges[f]; }
  /// Tail and head of edge e (equal for a self-edge).
  std::array<int, 2> EdgeVertices(int e) const { return { this->Tail(2 * e), this->Head(2 * e) }; }
  double Length(int e) const { return this->Lengths[e]; }
  bool IsBoundaryEdge(int e) const { return this->HalfedgeFace[2 * e] < 0 || this->HalfedgeFace[2 * e + 1] < 0; }

  /// Cotangent of the angle opposite halfedge h in its face (0 on the outer side of a boundary edge).
  double OppositeCotan(int h) const;
  /// Area of face f from its three lengths.
  double FaceArea(int f) const;
  /// Whether interior edge e is locally Delaunay: cos α + cos β ≥ −tolerance (boundary edges always are).
  bool IsDelaunay(int e, double tolerance) const;

  /// Flips edge e (the diagonal ij of triangles (i, j, k), (j, i, l) becomes kl, its length from the unfolded
  /// quad). Returns false, changing nothing, on a boundary edge, an edge with one face on both sides, or when the
  /// new edge would not cross ij strictly inside it (the quad is not convex at i or j). A degenerate triangle with
  /// its apex on ij (angle π) may be flipped: both new triangles have positive area.
  bool FlipEdge(int e);
  /// Flips edge e in Penner coordinates (Ptolemy: |kl| = (|ki| |lj| + |jk| |il|) / |ij|), the flip of a discrete
  /// conformal class (Springborn 2019; Gillespie–Springborn–Crane 2021): it commutes with the scaling
  /// l_ij ↦ e^{(u_i + u_j)/2} l_ij, and equals FlipEdge on a cyclic quad. Returns false, changing nothing, on a
  /// boundary edge or an edge with one face on both sides. The lengths need not be Euclidean for the current u.
  bool PtolemyFlip(int e);
  /// Lengths of all intrinsic edges (Penner coordinates after Ptolemy flips).
  const std::vector<double>& GetLengths() const { return this->Lengths; }
  /// Flips non-Delaunay edges (a FIFO queue seeded with every edge, each flip re-queues the quad's four sides)
  /// until every interior edge is Delaunay or the flip bound is reached.
  IntrinsicDelaunayReport FlipToDelaunay(const IntrinsicDelaunayOptions& options = {});

  /// Chain of input edges homotopic rel endpoints to intrinsic edge e (oriented along halfedge 2e), sorted by
  /// input edge id, no zero coefficients.
  std::vector<ChainTerm> EdgeChain(int e) const;
  /// T (intrinsic edges × input edges) with T(e, ·) = EdgeChain(e): Tω is the closed input cochain ω evaluated on
  /// the intrinsic edges, exactly (the difference of two homotopic paths is a boundary, where ω vanishes).
  Eigen::SparseMatrix<double> TransferMatrix() const;
  /// Tω for the columns of `forms` (input cochains), without forming T.
  Eigen::MatrixXd Transfer(const Eigen::MatrixXd& forms) const;

  /// w_e = ½ (cot α + cot β) from the edge lengths (one angle on a boundary edge); all ≥ 0 on interior edges of a
  /// Delaunay triangulation.
  Eigen::VectorXd CotanWeights() const;
  /// L = Σ_e w_e (δ_tail − δ_head)(δ_tail − δ_head)ᵀ on the vertices (self-edges contribute nothing).
  Eigen::SparseMatrix<double> Laplacian(const Eigen::VectorXd& weights) const;
  /// L restricted to the vertices with unknown[v] ≥ 0 (their index); the others are pinned to 0.
  Eigen::SparseMatrix<double> ReducedLaplacian(
    const Eigen::VectorXd& weights, const std::vector<int>& unknown, int numUnknowns) const;
  /// (δα)_v = Σ_e w_e α(e) (+1 at e's head, −1 at its tail), for every column of `forms` (intrinsic cochains).
  Eigen::MatrixXd Codifferential(const Eigen::VectorXd& weights, const Eigen::MatrixXd& forms) const;
  /// d f: f(head) − f(tail) on every intrinsic edge.
  Eigen::MatrixXd Differential(const Eigen::MatrixXd& functions) const;
  /// ⟨α, β⟩ = Σ_e w_e α(e) β(e) between the columns of two intrinsic cochain matrices.
  static Eigen::MatrixXd InnerProduct(
    const Eigen::VectorXd& weights, const Eigen::MatrixXd& alpha, const Eigen::MatrixXd& beta);
  /// max over faces of |Σ_{halfedges of f} ±α(e)| per column (0 for closed intrinsic cochains).
  Eigen::VectorXd MaxFaceCirculation(const Eigen::MatrixXd& forms) const;

  /// Checks the halfedge invariants (next/face/tail consistency, triangle inequality); empty when valid.
  std::string CheckConsistency() const;

private:
  void Build(const MeshTopology& topology);
  /// Lays out the quad of interior edge e in the plane; false when it cannot be flipped. `newLength`: |kl|.
  bool FlipLength(int e, double& newLength) const;
  /// Rotates edge e inside its quad to the other diagonal, with this length; keeps its chain homotopic.
  void ReplaceDiagonal(int e, double newLength);
  /// Chain of halfedge h (the edge's chain, negated for odd halfedges), appended with coefficient `sign`.
  void AppendHalfedgeChain(int h, int sign, std::vector<ChainTerm>& out) const;

  int NumVertices = 0;
  int NumInputEdges = 0;
  std::vector<int> NextHalfedge, HalfedgeFace, TailVertex, FaceHalfedges;
  std::vector<double> Lengths;
  /// Chains of flipped edges; an edge never flipped has the identity chain {(e, +1)}.
  std::vector<char> Flipped;
  std::vector<std::vector<ChainTerm>> Chains;
};

} // namespace cm
