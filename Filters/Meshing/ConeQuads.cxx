#include "ConeQuads.h"

#include "CubeMapQuads.h" // MinQuadScaledJacobian
#include "DomainGeometry.h"
#include "IntegerGridMap.h" // GridMapWorkBudget
#include "QuadSurfaceRelaxation.h"
#include "StarRefinement.h"
#include "Timing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <tuple>

namespace cm
{

namespace
{

// The input, subdivided at its edge midpoints `subdivisions` times, then refined in the stars of the cones of
// valence ≥ 5 so that no edge subtends more than angleFactor · 4π/k at a cone of valence k (0: not refined;
// cones of valence 3 shrink the angles: never refined). Null when that is the input itself.
std::unique_ptr<RefinedMesh> RefineConeStars(const SurfaceMesh& mesh, const MeshTopology& topology,
  const std::vector<Cone>& cones, int subdivisions, double angleFactor)
{
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(topology.NumberOfEdges());
  std::vector<RefinedFace> faces = InitialFaces(topology, none, none);
  std::vector<Eigen::Vector3d> points = mesh.Points;
  auto refined = std::make_unique<RefinedMesh>();
  for (int i = 0; i < subdivisions; ++i)
  {
    SubdivideAtMidpoints(points, faces);
    refined->Splits += static_cast<int>(faces.size());
  }
  for (const Cone& cone : cones)
  {
    if (cone.Valence > 4 && angleFactor > 0.0)
    {
      refined->Splits += RefineStar(points, faces, cone.Vertex, angleFactor * 4.0 * M_PI / cone.Valence, 64);
    }
  }
  if (refined->Splits == 0)
  {
    return nullptr;
  }
  AssembleRefinedMesh(points, faces, *refined);
  return refined;
}

// ConeQuadsOptions::QualityTarget: the worst quads' points moved on the surface while that raises them. A quad
// next to two close cones or on a sharp bend can come out of the rounding with a corner of 8° although its
// neighbours would let it open; moving its points evens the angles out. The gate is run again.
void ImproveWorstQuads(const SurfaceMesh& mesh, const MeshTopology& topology, const ConeQuadsOptions& options,
  ConeQuadsResult& result)
{
  QuadMesh& quads = result.Quads;
  result.MinScaledJacobianBeforeQuality = MinQuadScaledJacobian(quads.Points, quads.Quads);
  if (options.QualitySweeps <= 0 || !(result.MinScaledJacobianBeforeQuality < options.QualityTarget))
  {
    return;
  }
  const QuadMesh before = quads;
  const std::vector<std::array<int, 3>> triangles = TriangulateFaces(mesh);
  QuadSurfaceRelaxation moves(mesh.Points, triangles, quads.Quads, quads.Points, quads.PointFace,
    quads.PointBarycentric);
  result.QualitySweeps = moves.RaiseWorstQuads(options.QualityTarget, options.QualitySweeps);
  for (size_t p = 0; p < quads.Points.size(); ++p)
  {
    result.QualityMovedPoints += quads.Points[p] != before.Points[p] ? 1 : 0;
  }
  const QuadMeshGate gate =
    GateConeQuadMesh(mesh, quads, result.Check, result.Map.Cones, topology.EulerCharacteristic());
  if (!gate.Passed)
  {
    quads = before; // the moves never fold a corner, so this is a safeguard
    result.QualityMovedPoints = 0;
    return;
  }
  result.Gate = gate;
}

// The attempts made for one divisor: (subdivisions, splits, scale, rigid disks). A refinement that splits as many
// faces as another gives the same mesh (the splits are deterministic), so each (mesh, scale, disks) is tried once.
using AttemptsTried = std::set<std::tuple<int, int, double, bool>>;

// The grid maps of the cones in result.Cones, attempt after attempt (those not in `tried`), until quads pass the
// gate or the work bound is reached.
bool QuadsOfCones(const SurfaceMesh& mesh, const MeshTopology& topology, const ConeQuadsOptions& options,
  GridMapWorkBudget& budget, AttemptsTried& tried, ConeQuadsResult& result, std::string& error)
{
  // Attempts (ConeQuads.h): the input, its cone stars refined ever finer, then subdivided; each at the target
  // scale and a slightly larger one, without and with rigid disks around the cones. The first to pass is kept.
  struct Attempt
  {
    int Subdivisions;
    double AngleFactor; // 0: no star refinement
    double ScaleFactor;
    bool RigidDisks;
  };
  const Attempt attempts[] = { { 0, 0.0, 1.0, false }, { 0, 0.8, 1.0, false }, { 0, 0.0, 1.0, true },
    { 0, 0.8, 1.0, true }, { 0, 0.0, 1.04, false }, { 0, 0.0, 1.04, true }, { 0, 0.8, 1.04, false },
    { 0, 0.6, 1.0, false }, { 0, 0.6, 1.0, true }, { 0, 0.45, 1.0, false }, { 1, 0.0, 1.0, false },
    { 1, 0.0, 1.0, true }, { 1, 0.8, 1.0, false }, { 1, 0.8, 1.0, true } };
  // The refined meshes, one per (subdivisions, angle factor): the attempts alternate between them (null: the input).
  std::map<std::pair<int, double>, std::unique_ptr<RefinedMesh>> refinedMeshes;
  const int numAttempts = static_cast<int>(std::size(attempts));
  for (int index = 0; index < numAttempts; ++index)
  {
    const Attempt& attempt = attempts[index];
    // The grid maps are the second half of the work (placement the first).
    if (options.Progress && !options.Progress(0.5 + 0.5 * index / numAttempts))
    {
      error = "aborted";
      return false;
    }
    // Subdividing helps a mesh coarse against the grid only (fewer than 4 triangles per quad); on a fine one it
    // would only cost time and memory.
    if (attempt.Subdivisions > 0 && mesh.NumberOfFaces() >= 4.0 * options.TargetQuadCount)
    {
      continue;
    }
    auto [entry, isNew] = refinedMeshes.try_emplace({ attempt.Subdivisions, attempt.AngleFactor });
    if (isNew)
    {
      entry->second = RefineConeStars(mesh, topology, result.Cones, attempt.Subdivisions, attempt.AngleFactor);
    }
    const RefinedMesh* refined = entry->second.get();
    const int splits = refined ? refined->Splits : 0;
    const auto key = std::make_tuple(attempt.Subdivisions, splits, attempt.ScaleFactor, attempt.RigidDisks);
    if (tried.count(key) > 0)
    {
      continue;
    }
    const SurfaceMesh& current = refined ? refined->Mesh : mesh;
    const MeshTopology& currentTopology = refined ? *refined->Topology : topology;
    ConeGridMapOptions mapOptions;
    // No map starts that could exceed the bound: at most the fit, the disks' refit and every stiffening solve.
    const long long mostWork =
      static_cast<long long>(2 + mapOptions.StiffeningIterations) * currentTopology.NumberOfVertices();
    if (budget.Used + mostWork > budget.Limit)
    {
      result.WorkBoundReached = true;
      continue; // a later attempt on a smaller mesh may still fit
    }
    tried.insert(key);
    auto start = std::chrono::steady_clock::now();
    mapOptions.TargetQuadCount = options.TargetQuadCount * attempt.ScaleFactor * attempt.ScaleFactor;
    mapOptions.ConeDiskWeight = attempt.RigidDisks ? 100.0 : 1.0;
    mapOptions.AreaBalance = options.AreaBalance;
    ++result.Attempts;
    if (!ComputeConeGridMap(current, currentTopology, result.Cones, mapOptions, result.Map, error))
    {
      if (result.Map.InvalidDivisor)
      {
        return false; // the same on every attempt
      }
      continue; // a numerical failure of this attempt
    }
    result.RefinedFaces = refined ? static_cast<int>(refined->Parent.size()) - mesh.NumberOfFaces() : 0;
    result.GridMapMs += MillisecondsSince(start);
    const int factorizations = 1 + (result.Map.DiskFaces > 0 ? 1 : 0) + result.Map.StiffeningIterations;
    budget.Used += static_cast<long long>(factorizations) * currentTopology.NumberOfVertices();
    if (result.Map.InvertedFaces > 0)
    {
      error = "the grid map of the cones folds " + std::to_string(result.Map.InvertedFaces) + " triangles";
      continue;
    }
    start = std::chrono::steady_clock::now();
    const bool extracted = ExtractQuads(current, currentTopology, result.Map.Atlas, result.Quads, error);
    if (extracted && refined)
    {
      MapToParentFaces(*refined, result.Quads.PointFace, result.Quads.PointBarycentric, result.Quads.QuadFace);
    }
    if (extracted)
    {
      result.Check = CheckQuadMesh(result.Quads);
      result.Gate =
        GateConeQuadMesh(mesh, result.Quads, result.Check, result.Map.Cones, topology.EulerCharacteristic());
      error = result.Gate.Passed ? "" : "the quads fail their check: " + result.Gate.Reason;
    }
    result.ExtractionMs += MillisecondsSince(start);
    if (extracted && result.Gate.Passed)
    {
      ImproveWorstQuads(mesh, topology, options, result);
      result.Layout = ComputeQuadLayout(static_cast<int>(result.Quads.Points.size()), result.Quads.Quads);
      return true;
    }
  }
  error = "no valid quad mesh of these cones after " + std::to_string(result.Attempts) +
    " grid maps (the input, its cone stars refined, subdivided, two scales, rigid disks" +
    (result.WorkBoundReached ? "; then the work bound was reached" : "") + "); the last: " + error;
  return false;
}

} // namespace

bool QuadMeshFromCones(const SurfaceMesh& mesh, const MeshTopology& topology, const ConeQuadsOptions& options,
  ConeQuadsResult& result, std::string& error)
{
  result = ConeQuadsResult();
  if (!(options.TargetQuadCount >= 1.0))
  {
    error = "the target quad count must be at least 1";
    return false;
  }
  if (!(options.WorkPerVertex > 0.0) || !(options.WorkFloor >= 0.0))
  {
    error = "the work bound needs WorkPerVertex > 0 and WorkFloor >= 0";
    return false;
  }
  GridMapWorkBudget budget;
  budget.Limit = static_cast<long long>(options.WorkPerVertex * mesh.NumberOfPoints() + options.WorkFloor);
  if (!options.Cones.empty())
  {
    for (const Cone& cone : options.Cones)
    {
      if (cone.Valence != 4)
      {
        result.Cones.push_back(cone);
      }
    }
    AttemptsTried tried;
    const bool made = QuadsOfCones(mesh, topology, options, budget, tried, result, error);
    result.WorkUsed = budget.Used;
    return made;
  }
  // Placed cones: kept SeparationInTargetEdges target quad edges apart first (genus ≥ 1), then, if no grid map of
  // those passes, Placement.MinSeparation apart.
  std::vector<double> separations;
  const double inEdges = options.SeparationInTargetEdges / std::sqrt(options.TargetQuadCount);
  if (topology.Genus() >= 1 && options.SeparationInTargetEdges > 0.0 && inEdges < options.Placement.MinSeparation)
  {
    separations.push_back(inEdges);
  }
  separations.push_back(options.Placement.MinSeparation);
  std::string firstError;
  double placementMs = 0.0, gridMapMs = 0.0, extractionMs = 0.0;
  int attempts = 0;
  bool boundReached = false;
  std::vector<std::pair<int, int>> previousDivisor; // (vertex, valence), sorted
  AttemptsTried tried;
  const long long limit = budget.Limit;
  for (size_t placementIndex = 0; placementIndex < separations.size(); ++placementIndex)
  {
    const double separation = separations[placementIndex];
    // The first of two placements may use half of the work, so that the second always gets its share.
    budget.Limit = placementIndex + 1 == separations.size() ? limit : limit / 2;
    if (options.Progress && !options.Progress(0.0))
    {
      error = "aborted";
      return false;
    }
    const auto start = std::chrono::steady_clock::now();
    ConePlacementOptions placement = options.Placement;
    placement.MinSeparation = separation;
    result = ConeQuadsResult();
    if (!PlaceCones(mesh, topology, placement, result.Placement, error))
    {
      return false;
    }
    result.Cones = result.Placement.Cones;
    result.Placed = true;
    result.Separation = separation;
    placementMs += MillisecondsSince(start);
    // The grid maps are deterministic: when the wider separation did not bind, the maps of its cones are the
    // ones already made, so only the attempts not made yet are made (with the whole budget).
    std::vector<std::pair<int, int>> divisor;
    for (const Cone& cone : result.Cones)
    {
      divisor.emplace_back(cone.Vertex, cone.Valence);
    }
    std::sort(divisor.begin(), divisor.end());
    if (divisor != previousDivisor)
    {
      tried.clear();
      previousDivisor = divisor;
    }
    const bool made = QuadsOfCones(mesh, topology, options, budget, tried, result, error);
    // Both placements' work is reported.
    result.Attempts = attempts += result.Attempts;
    result.WorkUsed = budget.Used;
    result.WorkBoundReached = boundReached = boundReached || result.WorkBoundReached;
    result.PlacementMs = placementMs;
    result.GridMapMs = gridMapMs += result.GridMapMs;
    result.ExtractionMs = extractionMs += result.ExtractionMs;
    if (made)
    {
      return true;
    }
    firstError = firstError.empty() ? error : firstError;
  }
  if (separations.size() > 1)
  {
    std::ostringstream both;
    both << "cones " << options.SeparationInTargetEdges << " target quad edges apart: " << firstError << "; "
         << options.Placement.MinSeparation << " sqrt(area) apart: " << error;
    error = both.str();
  }
  return false;
}

} // namespace cm
