#include "QuadMeshing.h"
#include "CubeMapQuads.h" // MinQuadScaledJacobian
#include "DomainGeometry.h"
#include "QuadSurfaceRelaxation.h"
#include "StarRefinement.h"
#include "Timing.h"

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

namespace cm
{

namespace
{
// The grid map keeps each zero's one-ring rigid, so the one-rings of two zeros must be disjoint (the zeros at
// least three edges apart). Where they are not, split an edge from a zero to a vertex it shares with another
// zero (or to that zero) at its midpoint, a regular point of the linearly refined forms, until none is left; the
// zeros keep their vertex ids. At most 16 splits per zero. False when there was nothing to split.
bool SeparateAdjacentZeros(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::VectorXd& du,
  const Eigen::VectorXd& dv, const std::vector<Zero>& zeros, RefinedMesh& refined)
{
  std::vector<RefinedFace> faces = InitialFaces(topology, du, dv);
  std::vector<Eigen::Vector3d> points = mesh.Points;
  refined.Splits = 0;
  const int maximumSplits = 16 * static_cast<int>(zeros.size());
  while (refined.Splits < maximumSplits)
  {
    // Per vertex: the zero it is (or -1), and the zero whose one-ring it is in (-2 when in two).
    std::vector<int> zeroAt(points.size(), -1), ringOf(points.size(), -1);
    for (size_t k = 0; k < zeros.size(); ++k)
    {
      zeroAt[zeros[k].Vertex] = static_cast<int>(k);
    }
    for (const RefinedFace& face : faces)
    {
      for (int c = 0; c < 3; ++c)
      {
        const int z = zeroAt[face.V[c]];
        for (int other : { face.V[(c + 1) % 3], face.V[(c + 2) % 3] })
        {
          if (z >= 0 && ringOf[other] != z)
          {
            ringOf[other] = ringOf[other] == -1 ? z : -2;
          }
        }
      }
    }
    // An edge between two zeros first (splitting an edge to a shared vertex first could go on for ever beside
    // it), else an edge from a zero to a vertex in two one-rings.
    int face = -1, corner = -1;
    for (const bool betweenZeros : { true, false })
    {
      for (size_t f = 0; f < faces.size() && face < 0; ++f)
      {
        for (int c = 0; c < 3 && face < 0; ++c)
        {
          const int a = faces[f].V[(c + 1) % 3], b = faces[f].V[(c + 2) % 3];
          if (zeroAt[a] >= 0 && (betweenZeros ? zeroAt[b] >= 0 : ringOf[b] == -2))
          {
            face = static_cast<int>(f);
            corner = c;
          }
        }
      }
    }
    if (face < 0 || !SplitEdge(points, faces, face, corner, 0.5))
    {
      break;
    }
    ++refined.Splits;
  }
  if (refined.Splits == 0)
  {
    return false;
  }
  AssembleRefinedMesh(points, faces, refined);
  return true;
}

void RefineAroundZeros(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::VectorXd& du,
  const Eigen::VectorXd& dv, const std::vector<Zero>& zeros, const std::vector<char>& refineVertex,
  double angleFactor, RefinedMesh& refined)
{
  std::vector<RefinedFace> faces = InitialFaces(topology, du, dv);
  std::vector<Eigen::Vector3d> points = mesh.Points;
  refined.Splits = 0;
  for (const Zero& zero : zeros)
  {
    if (refineVertex[zero.Vertex])
    {
      // The cone angle 2π(m + 1) multiplies the angles around a zero by m + 1.
      refined.Splits += RefineStar(points, faces, zero.Vertex, angleFactor * M_PI / (zero.Order + 1), 64);
    }
  }
  AssembleRefinedMesh(points, faces, refined);
}

// Vertices of the zeros with a folded chart triangle within `rings` rings.
std::vector<char> ZerosNearFolds(const MeshTopology& topology, const IntegerGridMap& map, int rings)
{
  const int n = topology.NumberOfVertices();
  const FaceList& faces = topology.GetFaces();
  std::vector<int> depth(n, -1);
  std::vector<int> front;
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    const auto chart = FaceChart(topology, map, f);
    const __int128 ax = chart[1][0] - chart[0][0], ay = chart[1][1] - chart[0][1];
    const __int128 bx = chart[2][0] - chart[0][0], by = chart[2][1] - chart[0][1];
    if (ax * by - ay * bx <= 0)
    {
      for (int c = 0; c < 3; ++c)
      {
        const int v = faces.Vertex(f, c);
        if (depth[v] < 0)
        {
          depth[v] = 0;
          front.push_back(v);
        }
      }
    }
  }
  std::vector<char> refine(n, 0);
  for (size_t i = 0; i < front.size(); ++i)
  {
    const int v = front[i];
    if (map.ZeroIndex[v] >= 0)
    {
      refine[v] = 1;
    }
    if (depth[v] == rings)
    {
      continue;
    }
    for (int j = 0; j < topology.VertexDegree(v); ++j)
    {
      const auto& ev = topology.EdgeVertices(topology.VertexEdge(v, j));
      const int w = ev[0] == v ? ev[1] : ev[0];
      if (depth[w] < 0)
      {
        depth[w] = depth[v] + 1;
        front.push_back(w);
      }
    }
  }
  return refine;
}

} // namespace

double SurfaceArea(const SurfaceMesh& mesh)
{
  double area = 0.0;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const auto t = Triangle(mesh, f);
    area += 0.5 * (mesh.Points[t[1]] - mesh.Points[t[0]]).cross(mesh.Points[t[2]] - mesh.Points[t[0]]).norm();
  }
  return area;
}

bool FoliationForms(const HolomorphicForms& forms, const std::vector<int>& classPeriods, Eigen::VectorXd& h,
  Eigen::VectorXd& starH, std::string& error)
{
  const int g = forms.Genus;
  Eigen::VectorXd c(2 * g);
  if (classPeriods.empty())
  {
    for (int i = 0; i < g; ++i)
    {
      c[i] = 0.0;
      c[g + i] = 1.0;
    }
  }
  else if (static_cast<int>(classPeriods.size()) == 2 * g)
  {
    for (int i = 0; i < 2 * g; ++i)
    {
      c[i] = classPeriods[i];
    }
  }
  else
  {
    error = "the class needs 2g = " + std::to_string(2 * g) + " integer periods, got " +
      std::to_string(classPeriods.size());
    return false;
  }
  if (c.isZero())
  {
    error = "the class must not be zero";
    return false;
  }
  // Canonical cycle i = Σ_j CycleCoordinates(i, j) γ_j and ∮_{γ_j} Harmonic_k = δ_jk: h = Σ y_k Harmonic_k
  // with CycleCoordinates · y = c (an integer solution: the matrix is unimodular).
  const Eigen::MatrixXd coordinates = forms.CycleCoordinates.cast<double>();
  if (coordinates.rows() != 2 * g || coordinates.cols() != 2 * g)
  {
    error = "the holomorphic forms carry no canonical cycle coordinates";
    return false;
  }
  Eigen::VectorXd y = coordinates.fullPivLu().solve(c);
  for (int k = 0; k < y.size(); ++k)
  {
    y[k] = std::round(y[k]);
  }
  h = forms.Harmonic * y;
  starH = forms.Conjugate(y);
  return true;
}

std::array<double, 2> GridScales(const QuadMeshingOptions& options, double surfaceArea, double formArea)
{
  const double target = options.TargetEdgeLength > 0.0
    ? surfaceArea / (options.TargetEdgeLength * options.TargetEdgeLength)
    : options.TargetQuadCount;
  return GridScalesForQuadCount(formArea, target);
}

namespace
{

// Without zeros (genus 1) the integer grid may be translated: adding (δu, δv) to every vertex's coordinates moves
// every iso-line across the surface and leaves the charts, the periods and the quad count unchanged. Where the
// quads fail the gate only by corners folded against the surface (a quad corner landing where the surface turns
// sharply), a translated grid puts the corners elsewhere: tried at half and quarter steps, the first that passes
// is kept.
void TranslateGrid(const SurfaceMesh& mesh, const MeshTopology& topology, QuadMeshingResult& result)
{
  const std::array<std::array<double, 2>, 8> shifts{ { { 0.5, 0.0 }, { 0.0, 0.5 }, { 0.5, 0.5 }, { 0.25, 0.25 },
    { 0.75, 0.25 }, { 0.25, 0.75 }, { 0.75, 0.75 }, { 0.25, 0.0 } } };
  const std::int64_t one = IntegerGridMap::One;
  for (const auto& shift : shifts)
  {
    IntegerGridMap map = result.Map;
    const std::int64_t du = static_cast<std::int64_t>(shift[0] * one), dv = static_cast<std::int64_t>(shift[1] * one);
    for (auto& x : map.Coordinates)
    {
      x[0] += du;
      x[1] += dv;
    }
    QuadMesh quads;
    std::string error;
    if (!ExtractQuads(mesh, topology, map, quads, error))
    {
      continue;
    }
    const QuadMeshCheck check = CheckQuadMesh(quads);
    QuadMeshGate gate = GateQuadMesh(mesh, quads, check, {}, topology.EulerCharacteristic());
    if (gate.Passed)
    {
      result.Map = std::move(map);
      result.Quads = std::move(quads);
      result.Check = check;
      result.Gate = std::move(gate);
      result.GridShift = shift;
      return;
    }
  }
}

// QuadMeshingOptions::FoldRelaxation: quads that pass every check but the fold test get their folded corners' points
// and neighbours moved on the surface (the zeros' points stay); kept when the gate then passes.
void UnfoldOnSurface(const SurfaceMesh& mesh, const MeshTopology& topology, const std::vector<Zero>& zeros,
  const QuadMeshingOptions& options, QuadMeshingResult& result)
{
  if (options.FoldRelaxation <= 0)
  {
    return;
  }
  QuadMesh moved = result.Quads;
  const std::vector<std::array<int, 3>> triangles = TriangulateFaces(mesh);
  std::vector<char> isZero(moved.Points.size(), 0);
  for (size_t p = 0; p < isZero.size(); ++p)
  {
    isZero[p] = moved.PointZero[p] >= 0 ? 1 : 0;
  }
  QuadSurfaceRelaxation moves(mesh.Points, triangles, moved.Quads, moved.Points, moved.PointFace,
    moved.PointBarycentric);
  // The filter counts a quad of non-positive scaled Jacobian as folded too: those are moved, and must be gone.
  const int sweeps = moves.Unfold(isZero, options.FoldRelaxation, true);
  int nonConvex = 0;
  MinQuadScaledJacobian(moved.Points, moved.Quads, &nonConvex);
  QuadMeshGate gate = GateQuadMesh(mesh, moved, result.Check, zeros, topology.EulerCharacteristic());
  if (gate.Passed && nonConvex == 0)
  {
    result.FoldedQuadsBeforeRelaxation = result.Gate.FoldedQuads;
    result.RelaxationIterations = sweeps;
    result.Quads = std::move(moved);
    result.Gate = std::move(gate);
  }
}

// The grid map at the given scales, refined around zeros where it folds, and its quads.
bool QuadMeshAtScales(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::VectorXd& du,
  const Eigen::VectorXd& dv, const std::vector<Zero>& zeros, const QuadMeshingOptions& options,
  const std::array<double, 2>& scales, bool separateZeros, GridMapWorkBudget& budget, QuadMeshingResult& result,
  std::string& error)
{
  auto start = std::chrono::steady_clock::now();
  result.RefinedFaces = 0;
  IntegerGridMapOptions mapOptions;
  mapOptions.SeparateZeros = separateZeros;
  mapOptions.ScaleU = scales[0];
  mapOptions.ScaleV = scales[1];
  mapOptions.EvenLeaves = options.EvenLeaves;
  mapOptions.Sweepable = options.Sweepable;
  mapOptions.AreaBalance = options.AreaBalance;
  mapOptions.Budget = &budget;
  if (result.Forms.Genus > 0 && result.Forms.Harmonic.rows() == topology.NumberOfEdges())
  {
    mapOptions.Generators = &result.Forms.Generators; // from QuadMeshFromSurface: reuse the harmonic basis
    mapOptions.Harmonic = &result.Forms.Harmonic;
  }
  if (!ComputeIntegerGridMap(mesh, topology, du, dv, zeros, mapOptions, result.Map, error))
  {
    return false;
  }
  // Where the map still folds next to a zero (a low-valence zero with obtuse corners: the cone angle doubles
  // the corner angles there), split the faces around that zero and map again, at most twice.
  std::vector<std::unique_ptr<RefinedMesh>> refinements;
  std::vector<char> refine(mesh.NumberOfPoints(), 0);
  for (const double angleFactor : { 0.8, 0.6 })
  {
    if (result.Map.InvertedFaces == 0 || budget.Exhausted())
    {
      break;
    }
    const MeshTopology& currentTopology = refinements.empty() ? topology : *refinements.back()->Topology;
    const std::vector<char> near = ZerosNearFolds(currentTopology, result.Map, 4);
    bool any = false;
    for (const Zero& z : zeros)
    {
      any = any || (near[z.Vertex] && !refine[z.Vertex]);
      refine[z.Vertex] = refine[z.Vertex] || near[z.Vertex];
    }
    if (!any && !refinements.empty() && angleFactor == 0.8)
    {
      break;
    }
    auto next = std::make_unique<RefinedMesh>();
    RefineAroundZeros(mesh, topology, du, dv, zeros, refine, angleFactor, *next);
    if (next->Splits == 0)
    {
      continue;
    }
    result.RefinedFaces = static_cast<int>(next->Parent.size()) - mesh.NumberOfFaces();
    IntegerGridMap map;
    mapOptions.Generators = nullptr; // the harmonic basis lives on the unrefined edges
    mapOptions.Harmonic = nullptr;
    if (!ComputeIntegerGridMap(next->Mesh, *next->Topology, next->DU, next->DV, zeros, mapOptions, map, error))
    {
      return false;
    }
    result.Map = std::move(map);
    refinements.push_back(std::move(next));
  }
  result.GridMapMs = MillisecondsSince(start);
  start = std::chrono::steady_clock::now();
  const SurfaceMesh& finalMesh = refinements.empty() ? mesh : refinements.back()->Mesh;
  const MeshTopology& finalTopology = refinements.empty() ? topology : *refinements.back()->Topology;
  if (!ExtractQuads(finalMesh, finalTopology, result.Map, result.Quads, error))
  {
    return false;
  }
  if (!refinements.empty())
  {
    MapToParentFaces(*refinements.back(), result.Quads.PointFace, result.Quads.PointBarycentric, result.Quads.QuadFace);
  }
  result.Check = CheckQuadMesh(result.Quads);
  result.Gate = GateQuadMesh(mesh, result.Quads, result.Check, zeros, topology.EulerCharacteristic());
  if (!result.Gate.Passed && zeros.empty() && refinements.empty())
  {
    TranslateGrid(mesh, topology, result);
  }
  result.FoldedQuadsBeforeRelaxation = result.RelaxationIterations = 0;
  if (!result.Gate.Passed && result.Gate.FoldedQuads > 0 && result.Check.ClosedManifold)
  {
    UnfoldOnSurface(mesh, topology, zeros, options, result);
  }
  result.ExtractionMs = MillisecondsSince(start);
  return true;
}

} // namespace

namespace
{

// The work bound of all grid-scale attempts together (GridMapWorkBudget: a grid map charges 4 per vertex, an
// untangling solve its unknowns). Measured on this machine (Documentation/QuadFromFoliation.md, 10): one unit
// costs about 1–3 µs, so 60 per vertex keeps a surface on which every attempt fails within the 10 s per 100k
// triangles of issue 12 (50k vertices); the surfaces that pass use a small part of it.
constexpr long long GridMapWorkPerVertex = 60;
constexpr long long GridMapWorkFloor = 100000;

// QuadMeshFromForms on a mesh whose zeros' one-rings are disjoint.
bool QuadMeshOnSeparatedZeros(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::VectorXd& du,
  const Eigen::VectorXd& dv, const std::vector<Zero>& zeros, const QuadMeshingOptions& options,
  QuadMeshingResult& result, std::string& error)
{
  result.Zeros = zeros;
  result.SurfaceArea = SurfaceArea(mesh);
  result.FormArea = FormWedgeArea(topology, du, dv);
  if (!(result.FormArea > 0.0))
  {
    error = "the foliation forms have no positive area (∫ du ∧ dv = " + std::to_string(result.FormArea) + ")";
    return false;
  }
  const auto scales = GridScales(options, result.SurfaceArea, result.FormArea);
  // The rounding of the periods and of the zeros' positions depends on the scale; where it leaves a fold the
  // untangling cannot remove, or a quad mesh that is not a closed manifold, a slightly different ScaleU (within
  // the ±10% of the target quad count; ScaleV stays an integer) rounds differently.
  std::string firstError;
  double totalGridMapMs = 0.0, totalExtractionMs = 0.0;
  // One work budget for all attempts, so that a surface on which every attempt folds fails in bounded time.
  GridMapWorkBudget budget;
  budget.Limit = GridMapWorkPerVertex * mesh.NumberOfPoints() + GridMapWorkFloor;
  int tried = 0;
  // (ScaleU factor, ScaleV step): a step of ScaleV keeps the quad count through ScaleU.
  // Each scale is tried as it is, then with the zeros kept apart (IntegerGridMapOptions::SeparateZeros).
  const std::array<std::pair<double, int>, 7> attempts{ { { 1.0, 0 }, { 1.04, 0 }, { 0.96, 0 }, { 1.0, 1 },
    { 1.0, -1 }, { 1.08, 0 }, { 0.92, 0 } } };
  const int numAttempts = 2 * static_cast<int>(attempts.size());
  for (int attempt = 0; attempt < numAttempts; ++attempt)
  {
    if (options.Progress && !options.Progress(static_cast<double>(attempt) / numAttempts))
    {
      error = "aborted";
      return false;
    }
    const auto [factor, step] = attempts[attempt / 2];
    const bool separate = attempt % 2 == 1;
    if (scales[1] + step < 1.0 || (separate && zeros.size() < 2))
    {
      continue;
    }
    if (budget.Exhausted())
    {
      break;
    }
    ++tried;
    const double scaleV = scales[1] + step;
    std::string attemptError;
    const bool made = QuadMeshAtScales(mesh, topology, du, dv, zeros, options,
      { scales[0] * factor * scales[1] / scaleV, scaleV }, separate, budget, result, attemptError);
    totalGridMapMs += result.GridMapMs;
    totalExtractionMs += result.ExtractionMs;
    if (made && result.Gate.Passed)
    {
      result.WorkUsed = budget.Used;
      result.ScaleFactor = factor * scales[1] / scaleV;
      result.SeparatedZeros = separate;
      result.GridMapMs = totalGridMapMs;
      result.ExtractionMs = totalExtractionMs;
      return true;
    }
    if (firstError.empty())
    {
      firstError = made ? result.Gate.Reason : attemptError;
    }
  }
  // No attempt passed the gate: no quads leave, only the first attempt's reason.
  result.Quads = QuadMesh();
  result.ScaleFactor = 1.0;
  error = "no quad mesh passed the validation gate at any grid scale tried (" + std::to_string(tried) + " of " +
    std::to_string(numAttempts) + (budget.Exhausted() ? ", then the work bound was reached" : "") +
    "); the first: " + firstError;
  result.WorkUsed = budget.Used;
  if (zeros.size() >= 2)
  {
    error += " (at this resolution some zeros of ω may be closer than two quad edges; more quads help)";
  }
  return false;
}

} // namespace

bool QuadMeshFromForms(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::VectorXd& du,
  const Eigen::VectorXd& dv, const std::vector<Zero>& givenZeros, const QuadMeshingOptions& options,
  QuadMeshingResult& result, std::string& error)
{
  if (!(options.TargetEdgeLength > 0.0) && !(options.TargetQuadCount >= 1.0))
  {
    error = "give a positive target edge length or a target quad count of at least 1";
    return false;
  }
  // Points of order −1 (extrema of the discrete primitive) are cancelled against the spurious zeros beside them;
  // the map treats both as regular vertices and its untangling removes the small fold they leave.
  std::vector<Zero> zeros;
  if (!CancelSpuriousZeros(topology, givenZeros, SpuriousZeroRings, zeros, result.CancelledZeroPairs, error))
  {
    return false;
  }
  // Zeros whose one-rings touch: separate them on a refined copy of the mesh, map the quads back to the input.
  if (auto separated = std::make_unique<RefinedMesh>();
      SeparateAdjacentZeros(mesh, topology, du, dv, zeros, *separated))
  {
    const bool made = QuadMeshOnSeparatedZeros(
      separated->Mesh, *separated->Topology, separated->DU, separated->DV, zeros, options, result, error);
    MapToParentFaces(*separated, result.Quads.PointFace, result.Quads.PointBarycentric, result.Quads.QuadFace);
    result.SeparatingSplits = separated->Splits;
    result.RefinedFaces += separated->Mesh.NumberOfFaces() - mesh.NumberOfFaces();
    return made;
  }
  return QuadMeshOnSeparatedZeros(mesh, topology, du, dv, zeros, options, result, error);
}

bool QuadMeshFromSurface(const SurfaceMesh& mesh, const MeshTopology& topology, const QuadMeshingOptions& options,
  QuadMeshingResult& result, std::string& error)
{
  const auto start = std::chrono::steady_clock::now();
  HolomorphicFormsOptions formOptions;
  formOptions.HodgeStar = options.HodgeStar;
  if (!ComputeHolomorphicForms(mesh, topology, formOptions, result.Forms, error))
  {
    return false;
  }
  if (!FoliationForms(result.Forms, options.ClassPeriods, result.H, result.StarH, error))
  {
    return false;
  }
  result.ClassPeriods = options.ClassPeriods;
  result.FormsMs = MillisecondsSince(start);
  const std::vector<Zero> zeros = ZerosOfForm(topology, result.H);
  // The forms are about a third of the time: the attempts report the rest.
  QuadMeshingOptions rest = options;
  if (options.Progress)
  {
    if (!options.Progress(0.3))
    {
      error = "aborted";
      return false;
    }
    rest.Progress = [&options](double fraction) { return options.Progress(0.3 + 0.7 * fraction); };
  }
  return QuadMeshFromForms(mesh, topology, -result.StarH, result.H, zeros, rest, result, error);
}

} // namespace cm
