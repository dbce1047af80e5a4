// Linking numbers of closed polygons (exact Gauss integral per segment pair) and the linking-number test of which
// surface loops bound inside the solid Ω (DESIGN.md §4.6, method 1): push the homology generators of S = ∂Ω
// slightly into Ω (γ⁻) and out of it (γ⁺); a combination Σ c_i γ_i bounds in Ω iff cᵀL = 0 with
// L_ij = lk(γ_i⁻, γ_j⁺) (Alexander duality; H₁(Ω; Z) has no torsion). Pure C++ (no VTK types).
#pragma once

#include "HomologyBasis.h"
#include "IntegerLattice.h"
#include "MeshTopology.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace cm
{

using Polygon = std::vector<Eigen::Vector3d>;

/// The Gauss linking integral (1/4π) ∮∮ (x − y)·(dx × dy)/|x − y|³ of two disjoint closed polygons (last vertex
/// joined to the first), evaluated exactly per pair of segments: the pair contributes the signed solid angle of the
/// planar parallelogram {y − x} seen from the origin, over 4π. A real number equal to an integer up to rounding.
double GaussLinkingIntegral(const Polygon& a, const Polygon& b);

/// The linking number: GaussLinkingIntegral rounded. Throws std::runtime_error when the integral is not within
/// `tolerance` of an integer (the polygons intersect or nearly do).
int LinkingNumber(const Polygon& a, const Polygon& b, double tolerance = 1e-6);

/// Pushes closed vertex walks on an oriented closed surface (its faces triangulated by AppendFaceTriangles) off
/// the surface: side −1 into the region behind the faces (Ω for an outward-oriented boundary), side +1 in front.
/// Each vertex is first moved along a normal (the angle-weighted normal, or the incident face normal that leaves
/// the surface best) by `fraction` times its shortest edge. Every pushed segment is then tested exactly against
/// the triangles around its end vertices; where one crosses the surface, the walk is routed around the vertex
/// instead: along the fan of triangles between its incoming and outgoing edges, through points at half the
/// shortest edge from the vertex on each fan edge, lifted along the edge's wedge bisector (the sum of its two face
/// normals), so that it hugs the surface on the requested side; offsets are halved where still needed.
class SurfacePushOff
{
public:
  explicit SurfacePushOff(const SurfaceMesh& mesh, double fraction = 0.05);

  /// Throws std::runtime_error when no valid push-off is found (folded or needle-like geometry).
  Polygon Push(const std::vector<int>& walk, int side) const;

private:
  struct Direction
  {
    Eigen::Vector3d Normal;
    double Step;
  };
  const Direction& VertexDirection(int v) const;
  double StarSolidAngle(const std::vector<int>& triangles, const Eigen::Vector3d& p) const;
  std::vector<int> Star(int v) const;
  double ShortestEdge(int v) const;
  /// Unit sum of the unit normals of the (two) triangles at the triangulation edge v–x.
  Eigen::Vector3d EdgeBisector(int v, int x) const;
  /// The link vertices of v from a to b following the triangles' orientation (a first, b last), or the other way
  /// around, whichever is shorter.
  std::vector<int> FanBetween(int v, int a, int b) const;
  bool SegmentCrosses(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const std::vector<int>& triangles) const;

  const SurfaceMesh& Mesh;
  double Fraction;
  std::vector<std::array<int, 3>> Triangles;
  std::vector<int> StarOffsets, StarTriangles; // triangles around each vertex
  mutable std::vector<Direction> Directions;
  mutable std::vector<char> HasDirection;
};

/// The linking-number analysis of the generator loops of a closed oriented surface bounding Ω.
class LinkingAnalysis
{
public:
  LinkingAnalysis(const SurfaceMesh& mesh, const HomologyGenerators& generators, double pushOffFraction = 0.05);

  /// The outward push-offs γ_j⁺ of the generator loops.
  const std::vector<Polygon>& OutwardLoops() const { return this->Outward; }

  /// L_ij = lk(γ_i⁻, γ_j⁺) over the generator loops γ (2g × 2g), computed as lk(γ_i, γ_j⁺): the loop on the
  /// surface is disjoint from the outward push-off and homotopic to γ_i⁻ without meeting it.
  const IntegerMatrix& LinkingMatrix() const { return this->Linking; }
  /// Z-basis (rows, Hermite normal form) of the combinations c of generator loops that bound in Ω: cᵀL = 0.
  IntegerMatrix BoundingCombinations() const { return IntegerLeftKernel(this->Linking); }
  /// lk(z, γ_j⁺) = lk(z⁻, γ_j⁺) for a 1-cycle z on the surface given as closed vertex walks, for every generator j.
  Eigen::Matrix<std::int64_t, Eigen::Dynamic, 1> LinkingWithGenerators(
    const std::vector<std::vector<int>>& walks) const;
  /// Whether the cycle bounds in Ω with integer coefficients (all lk(z⁻, γ_j⁺) = 0) or, when `mod2`, with Z2
  /// coefficients (all even) — the sense of Erickson's theorem.
  bool Bounds(const std::vector<std::vector<int>>& walks, bool mod2 = false) const;

private:
  Polygon OnSurface(const std::vector<int>& walk) const;

  const SurfaceMesh& Mesh;
  SurfacePushOff PushOff;
  std::vector<Polygon> Outward;
  IntegerMatrix Linking;
};

} // namespace cm
