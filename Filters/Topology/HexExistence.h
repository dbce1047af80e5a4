// Does a boundary quad mesh admit a hex mesh? (Erickson 2014, DESIGN.md §4.8.) A quad mesh Q of ∂Ω, Ω ⊂ R³
// compact (boundary possibly disconnected), is the boundary of a topological hex mesh of Ω iff every connected
// component of Ω is bounded by an even number of quads and every subgraph of Q that is null-homologous in Ω (Z2
// coefficients) has an even number of edges. Edge parity is Z2-linear on H1(∂Ω) (faces have 4 edges), so it is
// checked on a basis of the loops that bound in Ω (Σ genus of the boundary components of them), found by linking
// numbers of pushed-off generator loops or by the Z2 homology of a TetGen tetrahedralization. Pure C++.
#pragma once

#include "DomainGeometry.h"
#include "HomologyBasis.h"
#include "IntegerLattice.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace cm
{

enum class HexCheckMethod
{
  Linking = 0,  ///< linking numbers of pushed-off generators (no volume mesh)
  Homology = 1, ///< Z2 homology of a TetGen tetrahedralization
  Both = 2,     ///< both; any disagreement is an internal error
};

/// "linking", "homology" or "both".
const char* HexCheckMethodName(HexCheckMethod method);

struct HexCheckOptions
{
  HexCheckMethod Method = HexCheckMethod::Linking;
  /// Detect self-intersections first (a uniform-grid triangle-pair test, about linear time; always done by the
  /// homology method, which needs an embedded surface); self-intersecting input is rejected with HexInputError.
  bool DetectSelfIntersections = true;
  /// The homology method also runs TetGen's own detection (-d) before tetrahedralizing, since TetGen cannot
  /// recover from input it finds self-intersecting. Much slower on large coplanar patches; turn it off only for
  /// surfaces known to be embedded.
  bool TetGenSelfIntersectionCheck = true;
  /// TetGen switches of the homology method's tetrahedralization; must preserve the boundary ("Y").
  std::string TetGenSwitches = "pYQ";
  /// Push-off distance of the linking method, as a fraction of the shortest edge at each vertex (at most 0.25).
  double PushOffFraction = 0.05;
  /// Replace the witness by the shortest odd bounding closed walk through its vertices (BFS in a Z2 cover).
  bool ShortenWitness = true;
  /// Called with the fraction done (0..1) after each phase, if set.
  std::function<void(double)> Progress;
};

/// A cycle of Q that bounds in Ω (a handle cycle).
struct HandleCycle
{
  /// Coordinates in the generator loops (HexCheckResult::Generators.Loops), integers.
  Eigen::VectorXi Coefficients;
  /// Closed vertex walks (first vertex not repeated), one per boundary component the cycle touches.
  std::vector<std::vector<int>> Walks;
  int Edges = 0; // total number of edges of the walks
  bool Odd = false;
};

struct HexCheckResult
{
  bool AdmitsHexMesh = false;
  /// "odd number of quads", "odd cycle bounding in the domain" or "admits".
  std::string Reason;
  int Quads = 0;
  bool EvenQuadCount = false; // every component of Ω has an even number of quads (Ω connected: the total)

  int BoundaryComponents = 0;
  std::vector<int> ComponentGenus;
  std::vector<int> ComponentQuads;
  DomainDecomposition Domain;  // which component of Ω each boundary component bounds, orientations
  std::vector<int> DomainQuads; // quads per component of Ω

  bool Bipartite = false; // the vertex graph is 2-colorable
  bool Colorable = false; // every vertex has even valence (edges 2-colorable, opposite edges alike)
  std::vector<int> Valence;     // per vertex (0 for unused vertices)
  std::vector<int> VertexColor; // a BFS 2-coloring (proper iff Bipartite), −1 for unused vertices

  HomologyGenerators Generators;
  IntegerMatrix LinkingMatrix; // L_ij = lk(γ_i⁻, γ_j⁺), linking method only

  /// A Z2 basis of the cycles that bound in Ω (Σ genus elements); at most one is odd, and then it is the witness.
  std::vector<HandleCycle> HandleCycles;
  int Witness = -1; // index into HandleCycles, −1 when every bounding cycle is even

  std::string Method;
  std::vector<std::pair<std::string, double>> TimingsMs;
  std::vector<std::string> Warnings;
  int Tetrahedra = 0; // homology method: tetrahedra of Ω
};

/// Checks that `mesh` is a closed, manifold, oriented quad surface (any number of components), without repeated
/// point coordinates; throws HexInputError with the validation messages otherwise. Returns warnings.
std::vector<std::string> ValidateQuadSurface(const SurfaceMesh& mesh);

/// The whole check. Throws HexInputError for bad input (invalid surface, self-intersections, orientation that
/// does not describe a domain) and std::runtime_error for internal failures (including a disagreement of the two
/// methods).
HexCheckResult CheckHexExistence(const SurfaceMesh& mesh, const HexCheckOptions& options = {});

/// The walks of Σ coefficients[k] · loop k, one reduced closed walk per boundary component involved.
std::vector<std::vector<int>> HandleWalks(
  const MeshTopology& topology, const HomologyGenerators& generators, const Eigen::VectorXi& coefficients);

} // namespace cm
