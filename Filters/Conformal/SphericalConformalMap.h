// Spherical conformal map of a closed genus-0 triangle surface (DESIGN.md §4.12): a bijective, Möbius-normalized
// map of the vertices to the unit sphere, linear on each triangle onto the chord triangle of its image. Pure C++
// (Eigen), no VTK.
//
// Method (Documentation/GenusZero.md):
//  1. Puncture the most regular face N; the rest is a disk. Fix N's vertices at a triangle similar to N and solve
//     the discrete harmonic (cotan) map of the disk to the plane (one sparse factorization). A harmonic map with
//     a conformal boundary condition is conformal; this one is not near N, where the boundary was imposed.
//  2. Pick the face S deepest inside the planar image (far from N, where step 1 is conformal), invert the plane
//     about S (q = 1/(z − z_S), a Möbius map) and solve again with S's vertices fixed at their inverted positions:
//     the only boundary condition is now one that is conformal to discretization error (Choi–Lam–Lui 2015 do the
//     same with a Beltrami solver, which for Beltrami coefficient 0 is this cotan system).
//  3. Inverse stereographic projection, then Möbius centring: Newton iterations of the hyperbolic translation
//     x ↦ ((1 − |c|²)(x − c) − |x − c|² c) / |x − c|² until the surface-area-weighted centroid of the image
//     vertices is at the origin (Baden–Crane–Kazhdan 2018, "Möbius registration"). The result is unique up to a
//     rotation.
// With cotan weights ≥ 0 step 1 and 2 are Tutte embeddings into a triangle, bijective by Floater's theorem. When
// the cotan map flips a triangle (negative weights of badly shaped meshes), the map is recomputed with the
// weights clamped to a small positive floor, which keeps it bijective at some cost in conformality (reported).
#pragma once

#include "MeshTopology.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace cm
{

struct SphericalMapOptions
{
  /// Stop the Möbius centring when |centroid| is below this.
  double CentringTolerance = 1e-12;
  int MaxCentringIterations = 100;
  /// When the cotan map flips triangles, retry with weights max(w, floor · mean |w|) (floors 1e-3, 1e-2, 1e-1).
  bool ClampWeightsOnFlips = true;
  /// Alternating Schwarz sweeps over the two overlapping hemispheres that remove the pole's distortion.
  int SchwarzIterations = 8;
};

struct SphericalMap
{
  /// Unit vectors, one per vertex (zero for unused vertices).
  std::vector<Eigen::Vector3d> Sphere;
  /// Per face σ₁/σ₂ ≥ 1 of the linear map from the surface triangle to its chord triangle on the sphere (1:
  /// conformal, angles kept).
  std::vector<double> Distortion;
  /// Per face (chord area / sphere total) / (surface area / surface total): < 1 where the map shrinks.
  std::vector<double> AreaRatio;
  double MeanDistortion = 0.0; // area-weighted mean over faces
  double MaxDistortion = 0.0;
  double MinAreaRatio = 0.0, MaxAreaRatio = 0.0;
  /// Faces whose image is negatively oriented (det(a, b, c) ≤ 0: the chord triangle faces the origin).
  int FlippedFaces = 0;
  /// Faces flipped before the local untangling on the sphere (sliver chord triangles), which then removed them.
  int UntangledFaces = 0;
  /// Σ of the signed solid angles of the image triangles / 4π (1 for a bijection onto the sphere).
  double Degree = 0.0;
  bool Bijective = false;
  /// |Σ A_v x_v| / Σ A_v after centring, and the Newton steps taken.
  double CentroidNorm = 0.0;
  int CentringIterations = 0;
  int PunctureFace = -1, AnchorFace = -1;
  int NegativeWeights = 0;
  /// 0 for the cotan weights, else the floor max(w, floor) that gave a bijective map.
  double WeightFloor = 0.0;
  /// "dipole+schwarz" (Angenent–Haker pole, then the hemisphere sweeps: discrete harmonic everywhere) or the
  /// fallbacks "tutte+schwarz" and "tutte" (two Dirichlet solves into a triangle).
  std::string Method;
  double FactorizationMs = 0.0, TotalMs = 0.0;
};

/// Maps a closed, connected, oriented manifold genus-0 triangle surface (passed ValidateSurface) to the unit
/// sphere. Returns false with `error` set when the surface is not genus 0 or on a numerical failure. A map that is
/// not bijective even with clamped weights is returned (true) with Bijective false and FlippedFaces > 0.
bool ComputeSphericalConformalMap(const SurfaceMesh& mesh, const MeshTopology& topology,
  const SphericalMapOptions& options, SphericalMap& result, std::string& error);

/// The Möbius transformation of the sphere that moves c (|c| < 1) to the origin:
/// x ↦ ((1 − |c|²)(x − c) − |x − c|² c) / |x − c|².
Eigen::Vector3d CentringMobius(const Eigen::Vector3d& c, const Eigen::Vector3d& x);

/// Vertex areas (a third of the adjacent triangles' areas).
std::vector<double> VertexAreas(const SurfaceMesh& mesh);

/// σ₁/σ₂ of the linear map taking triangle (a, b, c) to (A, B, C) (both in R³); +inf when degenerate.
double TriangleConformalDistortion(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
  const Eigen::Vector3d& A, const Eigen::Vector3d& B, const Eigen::Vector3d& C);

} // namespace cm
