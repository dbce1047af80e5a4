// Density-equalizing map of the sphere (Documentation/GenusZero.md, "Density-equalizing step"): moves the vertices
// of a bijective spherical map so that every triangle's image takes the same fraction of the sphere as its target
// (by default its area on the surface). Composed with the conformal map it undoes the exponential shrinking of
// protrusions, so a layout that samples the sphere uniformly samples the surface uniformly. Pure C++ (Eigen).
//
// Method, in two stages:
//  1. Specks. While some face's image is shrunken below SpeckRatio of its share, a zonal equalization about that
//     face's image: every vertex keeps its direction from the pole and moves to the polar angle whose cap holds
//     the target mass nearer to the pole (binned in log tan(θ/2), the log of the stereographic radius, which is
//     scale-free like the specks). A monotone map of the polar angle is a homeomorphism of the sphere, and it
//     resolves a speck of any size (the conformal map's are 1e-6 across) in one step; the move is blended in
//     log tan(θ/2) and halved until no chord triangle flips.
//  2. The diffusion flow of Choi–Rycroft (2018), on the sphere as in Lyu–Choi et al. (spherical density-equalizing
//     maps): with the density ρ = target fraction / image fraction, diffuse ρ_t = Δρ and move the points with the
//     velocity v = −∇ρ/ρ; at the steady state ρ is uniform. Each step recomputes ρ from the current image (per
//     vertex: the target mass of its star over the image area of its star; in the continuum the advected and the
//     recomputed density obey the same equation, and recomputing removes the discretization drift), takes one
//     implicit step (M + δt L) ρ̃ = M ρ with the cotan Laplacian L and lumped mass M of the current chord
//     triangles (one sparse Cholesky factorization per step), and moves the vertices by δt v in their tangent
//     planes, shortened so that no vertex moves more than MaxRelativeMove of its smallest image altitude and
//     halved until no triangle flips. So the map stays bijective throughout.
// Stage 2 converges geometrically on smooth densities (1 + 0.8 z on the sphere, a 4:2:1 ellipsoid) but stalls on
// the conformal maps of real models: its one global step is bounded by the worst sliver.
#pragma once

#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace cm
{

struct DensityEqualizingOptions
{
  /// Diffusion time of one step on the unit sphere (whose slowest diffusion mode decays like e^{−2t}).
  double TimeStep = 0.5;
  int MaxIterations = 100;
  /// Zonal equalizations about the worst speck while a face's area ratio is below SpeckRatio.
  int MaxZonalSteps = 20;
  double SpeckRatio = 0.05;
  /// Largest move of a vertex in one step, as a fraction of its smallest altitude in the image triangles.
  double MaxRelativeMove = 0.3;
  /// Stop when the target-weighted mean of |log(image fraction / target fraction)| over the faces is below this.
  double Tolerance = 0.05;
};

struct DensityEqualizingMap
{
  /// Unit vectors, one per vertex.
  std::vector<Eigen::Vector3d> Sphere;
  /// Per face: image fraction / target fraction (1 when equalized).
  std::vector<double> AreaRatio;
  double MinAreaRatio = 0.0, MaxAreaRatio = 0.0;
  /// Target-weighted mean |log AreaRatio| at the start and at the end.
  double InitialLogDeviation = 0.0, LogDeviation = 0.0;
  double InitialMinAreaRatio = 0.0;
  int ZonalSteps = 0;
  int Iterations = 0;
  /// Moves halved to keep every triangle positively oriented.
  int StepHalvings = 0;
  int FlippedFaces = 0;
  /// Σ of the signed solid angles of the image triangles / 4π.
  double Degree = 0.0;
  bool Bijective = false;
  double TotalMs = 0.0;
};

/// Moves `sphere` (unit vectors per vertex of the closed triangle surface `mesh`, a bijective map) so that the
/// image area of face f is ∝ target[f] (> 0). False with `error` on bad arguments or when the start is not
/// bijective.
bool ComputeDensityEqualizingMap(const SurfaceMesh& mesh, const std::vector<Eigen::Vector3d>& sphere,
  const std::vector<double>& target, const DensityEqualizingOptions& options, DensityEqualizingMap& result,
  std::string& error);

/// The same with the surface's triangle areas as the target: an area-preserving map up to a global scale.
bool ComputeAreaEqualizingMap(const SurfaceMesh& mesh, const std::vector<Eigen::Vector3d>& sphere,
  const DensityEqualizingOptions& options, DensityEqualizingMap& result, std::string& error);

/// Signed solid angle of the spherical triangle (a, b, c) (unit vectors; Van Oosterom–Strackee).
double SolidAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

} // namespace cm
