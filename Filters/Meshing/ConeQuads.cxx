#include "ConeQuads.h"

#include "StarRefinement.h"
#include "Timing.h"

#include <chrono>
#include <cmath>
#include <memory>

namespace cm
{

namespace
{

// The input refined in the stars of the cones of valence ≥ 5 so that no edge subtends more than
// angleFactor · 4π/k at a cone of valence k (cones of valence 3 shrink the angles: never refined).
std::unique_ptr<RefinedMesh> RefineConeStars(
  const SurfaceMesh& mesh, const MeshTopology& topology, const std::vector<Cone>& cones, double angleFactor)
{
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(topology.NumberOfEdges());
  std::vector<RefinedFace> faces = InitialFaces(topology, none, none);
  std::vector<Eigen::Vector3d> points = mesh.Points;
  auto refined = std::make_unique<RefinedMesh>();
  for (const Cone& cone : cones)
  {
    if (cone.Valence > 4)
    {
      refined->Splits += RefineStar(points, faces, cone.Vertex, angleFactor * 4.0 * M_PI / cone.Valence, 64);
    }
  }
  AssembleRefinedMesh(points, faces, *refined);
  return refined;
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
  auto start = std::chrono::steady_clock::now();
  if (options.Cones.empty())
  {
    if (!PlaceCones(mesh, topology, options.Placement, result.Placement, error))
    {
      return false;
    }
    result.Cones = result.Placement.Cones;
    result.Placed = true;
  }
  else
  {
    for (const Cone& cone : options.Cones)
    {
      if (cone.Valence != 4)
      {
        result.Cones.push_back(cone);
      }
    }
  }
  result.PlacementMs = MillisecondsSince(start);

  start = std::chrono::steady_clock::now();
  ConeGridMapOptions mapOptions;
  mapOptions.TargetQuadCount = options.TargetQuadCount;
  std::unique_ptr<RefinedMesh> refined;
  for (const double angleFactor : { 0.8, 0.6, 0.45 })
  {
    std::unique_ptr<RefinedMesh> next = RefineConeStars(mesh, topology, result.Cones, angleFactor);
    if (next->Splits == 0 && result.Attempts > 0)
    {
      continue; // nothing finer to try
    }
    const bool useRefined = next->Splits > 0;
    ConeGridMap map;
    ++result.Attempts;
    if (!ComputeConeGridMap(useRefined ? next->Mesh : mesh, useRefined ? *next->Topology : topology,
          result.Cones, mapOptions, map, error))
    {
      return false;
    }
    result.Map = std::move(map);
    refined = useRefined ? std::move(next) : nullptr;
    result.RefinedFaces = refined ? static_cast<int>(refined->Parent.size()) - mesh.NumberOfFaces() : 0;
    if (result.Map.InvertedFaces == 0)
    {
      break;
    }
  }
  result.GridMapMs = MillisecondsSince(start);
  if (result.Map.InvertedFaces > 0)
  {
    error = "the grid map of the cones folds " + std::to_string(result.Map.InvertedFaces) +
      " triangles after refining the cones' stars: no valid quad mesh";
    return false;
  }

  start = std::chrono::steady_clock::now();
  if (!ExtractQuads(refined ? refined->Mesh : mesh, refined ? *refined->Topology : topology, result.Map.Atlas,
        result.Quads, error))
  {
    return false;
  }
  if (refined)
  {
    for (size_t p = 0; p < result.Quads.PointFace.size(); ++p)
    {
      const int f = result.Quads.PointFace[p];
      result.Quads.PointBarycentric[p] = refined->Corners[f].transpose() * result.Quads.PointBarycentric[p];
      result.Quads.PointFace[p] = refined->Parent[f];
    }
    for (int& f : result.Quads.QuadFace)
    {
      f = refined->Parent[f];
    }
  }
  result.Check = CheckQuadMesh(result.Quads);
  result.Gate = GateConeQuadMesh(mesh, result.Quads, result.Check, result.Map.Cones, topology.EulerCharacteristic());
  result.ExtractionMs = MillisecondsSince(start);
  if (!result.Gate.Passed)
  {
    error = "the quad mesh of the cones failed its check: " + result.Gate.Reason;
    return false;
  }
  return true;
}

} // namespace cm
