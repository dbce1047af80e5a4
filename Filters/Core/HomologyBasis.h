// Homology and cohomology bases of a closed oriented surface (DESIGN.md §4.2): tree-cotree generators
// (Eppstein 2003) with a shortest-path tree so the loops are short (greedy system of loops, Erickson–Whittlesey),
// the dual integer cohomology basis, algebraic intersection numbers and the reduction to a canonical
// (symplectic) basis a_1..a_g, b_1..b_g with a_i·b_j = δ_ij. Pure C++; works on any polygon mesh and on
// several components (each gets its own tree).
#pragma once

#include "MeshTopology.h"

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

namespace cm
{

struct HomologyGenerators
{
  /// Edges in neither the spanning tree nor the dual cotree: 2g_i per closed component i.
  std::vector<int> GeneratorEdges;
  /// Loops[k]: a simple closed vertex loop (first vertex not repeated at the end) through GeneratorEdges[k],
  /// traversing that edge from its lower to its higher vertex id; the rest of the loop runs in the tree.
  std::vector<std::vector<int>> Loops;
  /// Face component of each loop.
  std::vector<int> LoopComponent;
  /// Spanning forest: parent vertex and depth of every used vertex (-1 / 0 at each component's root).
  std::vector<int> TreeParent;
  std::vector<int> TreeDepth;
  /// Root vertex of each component's tree.
  std::vector<int> Roots;
};

/// Tree-cotree generators with a shortest-path (Dijkstra, edge lengths) spanning tree and a maximum-weight dual
/// cotree (weight = length of the loop an edge closes), so the generator loops are short.
HomologyGenerators TreeCotreeGenerators(const MeshTopology& topology, const std::vector<Eigen::Vector3d>& points);

/// E × 2g integer-valued closed cochains θ_k (one value per edge, oriented low→high) with ∮_{loop j} θ_k = δ_jk:
/// 1 on generator edge k, 0 on the tree and the other generators, the cotree edges solved from face closedness by
/// peeling the cotree's leaves.
Eigen::MatrixXd DualCohomologyBasis(const MeshTopology& topology, const HomologyGenerators& generators);

/// ∫ α_i ∧ α_j for the columns of `forms` (closed cochains), with the Whitney wedge on a fan triangulation of
/// each face. For closed cochains this is the cup-product pairing: an integer matrix when the forms are integral.
Eigen::MatrixXd WedgeMatrix(const MeshTopology& topology, const Eigen::MatrixXd& forms);

/// Algebraic intersection numbers I_ij = γ_i·γ_j of the loops dual to an integral cohomology basis
/// (∮_{γ_j} θ_k = δ_jk): I = −W⁻¹ with W the (integer) wedge matrix of the θ_k. Throws std::runtime_error when W
/// is not an integer unimodular matrix (the cochains are not a closed integral basis).
Eigen::MatrixXi IntersectionMatrix(const MeshTopology& topology, const Eigen::MatrixXd& cohomologyBasis);
/// The same from the wedge matrix W of the cohomology basis (rounded to integers after checking it is integral).
Eigen::MatrixXi IntersectionMatrixFromWedge(const Eigen::MatrixXd& wedge);

/// An integer matrix P with P I Pᵀ = J = [[0, Id], [−Id, 0]] for a unimodular antisymmetric integer matrix I
/// (symplectic Gram–Schmidt over the integers, Euclid on each pivot row). Row i of P expresses canonical cycle i
/// (a_1..a_g then b_1..b_g) in the generators. Throws std::runtime_error when I is not unimodular antisymmetric.
Eigen::MatrixXi SymplecticBasis(const Eigen::MatrixXi& intersection);

/// A 1-chain with integer coefficients: edge id → coefficient (edge oriented low→high).
using Chain = std::map<int, int>;

/// The chain of a closed vertex walk (consecutive vertices, and the last and the first, must share an edge).
/// Returns false with `error` naming the first pair that is not an edge.
bool ChainOfClosedWalk(const MeshTopology& topology, const std::vector<int>& walk, Chain& chain, std::string& error);

/// ∮_chain α for every column α of `forms`.
Eigen::VectorXd Periods(const Chain& chain, const Eigen::MatrixXd& forms);

/// The closed walk Σ_k coefficients[k] · (loop k based at its component's root), with backtracks cancelled and
/// cyclically reduced; first vertex not repeated at the end. Coefficients must only involve loops of one
/// component. Empty when the combination reduces to a point.
std::vector<int> CombinedClosedWalk(
  const MeshTopology& topology, const HomologyGenerators& generators, const Eigen::VectorXi& coefficients);

} // namespace cm
