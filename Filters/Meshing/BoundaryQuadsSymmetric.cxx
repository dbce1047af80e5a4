// Boundary-aligned quads of any surface with boundary from a symmetric holomorphic form of its Schottky double
// (DESIGN.md §4.13, seed 000's boundary alignment; Documentation/BoundaryQuads.md, "General topology").
//
// On the double D (closed, genus 2g + b − 1, involution σ) a symmetric form ζ = α + i *α (σ*ζ = conj ζ) has *α = 0
// on every boundary edge. An integer grid map f = U + iV of ζ on D (IntegerGridMap.h: integer periods, zeros at
// integer points) is not symmetric itself, but
//     f̃ = f + conj(f ∘ σ),   i.e. Ũ = U + U∘σ,  Ṽ = V − V∘σ,
// is, and it is again an integer grid map: every period and every difference between zeros is a sum of two
// integers (σ maps cycles to cycles and zeros to zeros), and conj(f ∘ σ) is holomorphic where f is. On a boundary
// vertex (σ b = b) Ṽ(b) = 0 and on a boundary edge the jump of Ṽ is 0: every boundary loop lies on an integer
// iso-line Ṽ = const, exactly. f̃ ≈ 2 f, so the map of D is computed at half the scale.
//
// The extraction (QuadExtraction.h) needs every vertex that is not a zero off the integer lines, so those are
// moved by one fixed-point unit (2^-24 grid units) in both coordinates; the iso-line of the boundary then runs
// within that distance beside it, on one sheet or the other, and the quads of D are a closed mesh symmetric up to
// that shift. The quads whose centre lies on the first sheet are the surface's; their boundary points are moved
// onto the nearest input boundary edge (a move of at most about 2^-24 grid units: BoundaryQuadMesh::BoundarySnap).
// A zero of ζ of order m is an interior vertex of valence 4(m + 1), or, on the boundary, a boundary vertex with
// 2(m + 1) quads; Σ = 4χ (IMR 2017) follows from 2 × interior orders + boundary orders = 2 genus(D) − 2.
// Pure C++ (Eigen), no VTK.
#include "BoundaryQuadsSteps.h"
#include "CubeMapQuads.h" // QuadSurfaceHausdorff
#include "DoubleCover.h"
#include "HolomorphicForms.h"
#include "IntegerGridMap.h"
#include "QuadExtraction.h"
#include "StarRefinement.h"

#include <cmath>
#include <limits>
#include <map>
#include <memory>

namespace cm
{
namespace boundaryquads
{
namespace
{

using i64 = std::int64_t;

// The symmetrized map f̃ = f + conj(f ∘ σ) of a grid map f of the double, with every vertex that is not a zero
// moved one fixed-point unit off the integer lines. False when σ does not map the zeros onto zeros.
bool SymmetrizeGridMap(const MeshTopology& topology, const std::vector<int>& involution, const IntegerGridMap& map,
  IntegerGridMap& result, std::string& error)
{
  const int numVertices = static_cast<int>(map.Coordinates.size());
  for (const Zero& z : map.Zeros)
  {
    if (map.ZeroIndex[involution[z.Vertex]] < 0)
    {
      error = "the zero at vertex " + std::to_string(z.Vertex) + " has no mirror zero (the form is not symmetric)";
      return false;
    }
  }
  result = map;
  for (int v = 0; v < numVertices; ++v)
  {
    const auto& x = map.Coordinates[v];
    const auto& y = map.Coordinates[involution[v]];
    const i64 shift = map.ZeroIndex[v] < 0 ? 1 : 0;
    result.Coordinates[v] = { x[0] + y[0] + shift, x[1] - y[1] + shift };
  }
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    const auto [lo, hi] = topology.EdgeVertices(e);
    const int a = involution[lo], b = involution[hi];
    const int mirror = topology.FindEdge(a, b);
    if (mirror < 0)
    {
      error = "the involution does not map edge " + std::to_string(e) + " to an edge";
      return false;
    }
    const int sign = topology.EdgeVertices(mirror)[0] == a ? 1 : -1;
    result.EdgeJump[e] = { map.EdgeJump[e][0] + sign * map.EdgeJump[mirror][0],
      map.EdgeJump[e][1] - sign * map.EdgeJump[mirror][1] };
  }
  result.InvertedFaces = 0;
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    result.InvertedFaces += PositiveChart(FaceChart(topology, result, f)) ? 0 : 1;
  }
  result.ScaleU = 2.0 * map.ScaleU;
  result.ScaleV = 2.0 * map.ScaleV;
  return true;
}

// Per input vertex on the boundary: its loop and its position there (−1, −1 inside).
struct BoundaryIndex
{
  std::vector<int> Loop, Position;
};

BoundaryIndex IndexBoundary(const MeshTopology& topology, int numVertices)
{
  BoundaryIndex index;
  index.Loop.assign(numVertices, -1);
  index.Position.assign(numVertices, -1);
  const auto& loops = topology.BoundaryLoops();
  for (int l = 0; l < static_cast<int>(loops.size()); ++l)
  {
    for (int k = 0; k < static_cast<int>(loops[l].size()); ++k)
    {
      index.Loop[loops[l][k]] = l;
      index.Position[loops[l][k]] = k;
    }
  }
  return index;
}

} // namespace

void FirstSheetQuads(const SurfaceMesh& mesh, const MeshTopology& topology, const DoubleCover& cover,
  const QuadMesh& quads, BoundaryQuadMesh& result)
{
  std::vector<int> newId(quads.Points.size(), -1);
  result.Points.clear();
  result.PointFace.clear();
  result.Quads.clear();
  std::vector<int> oldId;
  for (size_t q = 0; q < quads.Quads.size(); ++q)
  {
    if (quads.QuadFace[q] >= cover.FirstSheetFaces)
    {
      continue;
    }
    std::array<int, 4> quad;
    for (int c = 0; c < 4; ++c)
    {
      int& id = newId[quads.Quads[q][c]];
      if (id < 0)
      {
        id = static_cast<int>(oldId.size());
        oldId.push_back(quads.Quads[q][c]);
      }
      quad[c] = id;
    }
    result.Quads.push_back(quad);
  }
  std::map<std::pair<int, int>, int> edgeUses;
  for (const auto& q : result.Quads)
  {
    for (int c = 0; c < 4; ++c)
    {
      ++edgeUses[{ std::min(q[c], q[(c + 1) % 4]), std::max(q[c], q[(c + 1) % 4]) }];
    }
  }
  std::vector<char> onBoundary(oldId.size(), 0);
  for (const auto& [edge, uses] : edgeUses)
  {
    if (uses == 1)
    {
      onBoundary[edge.first] = onBoundary[edge.second] = 1;
    }
  }
  const BoundaryIndex index = IndexBoundary(topology, mesh.NumberOfPoints());
  const auto& loops = topology.BoundaryLoops();
  const FaceList& faces = cover.Mesh.Faces;
  result.PointLoop.assign(oldId.size(), -1);
  result.BoundarySnap = result.MaxBoundaryDistance = 0.0;
  for (size_t p = 0; p < oldId.size(); ++p)
  {
    const int face = quads.PointFace[oldId[p]];
    Eigen::Vector3d x = quads.Points[oldId[p]];
    result.PointFace.push_back(cover.InputFace[face]);
    if (!onBoundary[p])
    {
      result.Points.push_back(x);
      continue;
    }
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector3d snapped = x, edgeA = x, edgeB = x;
    for (int c = 0; c < 3; ++c)
    {
      const int v = cover.InputVertex[faces.Vertex(face, c)];
      if (v < 0 || index.Loop[v] < 0)
      {
        continue;
      }
      const std::vector<int>& loop = loops[index.Loop[v]];
      const int n = static_cast<int>(loop.size()), k = index.Position[v];
      for (const int w : { loop[(k + 1) % n], loop[(k + n - 1) % n] })
      {
        const Eigen::Vector3d a = mesh.Points[v], d = mesh.Points[w] - a;
        const double t = std::clamp((x - a).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
        const Eigen::Vector3d y = a + t * d;
        if ((y - x).norm() < best)
        {
          best = (y - x).norm();
          snapped = y;
          edgeA = a;
          edgeB = mesh.Points[w];
          result.PointLoop[p] = index.Loop[v];
        }
      }
    }
    result.BoundarySnap = std::max(result.BoundarySnap, std::isfinite(best) ? best : 0.0);
    result.MaxBoundaryDistance = std::max(result.MaxBoundaryDistance, SegmentDistance(snapped, edgeA, edgeB));
    result.Points.push_back(snapped);
  }
}

namespace
{

// The candidate forms (real and imaginary parts, edge cochains of the double): each basis form, their sum, and
// combinations of the first with a few others, which move the zeros: on a planar domain (harmonic measures) a loop
// whose value lies between the others' gets the zeros on it instead of an interior saddle.
void CandidateForms(const SymmetricForms& symmetric, std::vector<Eigen::VectorXd>& real,
  std::vector<Eigen::VectorXd>& imag)
{
  const int g = static_cast<int>(symmetric.Real.cols());
  for (int k = 0; k < g; ++k)
  {
    real.push_back(symmetric.Real.col(k));
    imag.push_back(symmetric.Imag.col(k));
  }
  if (g > 1)
  {
    real.push_back(symmetric.Real.rowwise().sum());
    imag.push_back(symmetric.Imag.rowwise().sum());
  }
  for (int k = 1; k < std::min(g, 3); ++k)
  {
    for (const auto& [a, b] : { std::pair{ 1.0, -1.0 }, std::pair{ 1.0, 0.5 }, std::pair{ 0.5, 1.0 } })
    {
      real.push_back(a * symmetric.Real.col(0) + b * symmetric.Real.col(k));
      imag.push_back(a * symmetric.Imag.col(0) + b * symmetric.Imag.col(k));
    }
  }
}

// One round on `mesh`: the double, its symmetric forms, and per candidate form (each basis form, their sum, and
// combinations of the first with up to two others) the grid-map attempts at a few scales, the first that gives a
// closed quad mesh of the double kept. On success `result` holds the first sheet's quads of the best candidate
// (fewest folds, then least Hausdorff distance). A candidate whose map folds (next to a zero, where the cone angle
// multiplies the corner angles) marks its zeros in `refine` (their order, by surface vertex id) and goes to the
// next; the caller refines there and tries again.
bool QuadsOfDouble(const SurfaceMesh& mesh, const MeshTopology& topology, int target, double areaBalance,
  GridMapWorkBudget& budget,
  BoundaryQuadMesh& result, std::vector<int>& refine, std::string& error)
{
  const DoubleCover cover = BuildDoubleCover(mesh, topology);
  const MeshTopology doubled(cover.Mesh.NumberOfPoints(), cover.Mesh.Faces);
  if (doubled.Genus() < 1)
  {
    error = "its double is a sphere, which carries no holomorphic 1-forms";
    return false;
  }
  HolomorphicForms forms;
  SymmetricForms symmetric;
  if (!ComputeHolomorphicForms(cover.Mesh, doubled, HolomorphicFormsOptions(), forms, error) ||
    !ComputeSymmetricForms(cover, doubled, forms, topology.BoundaryLoops(), symmetric, error))
  {
    return false;
  }
  result.FormsGenus = doubled.Genus();
  const int g = static_cast<int>(symmetric.Real.cols());
  std::vector<Eigen::VectorXd> real, imag;
  CandidateForms(symmetric, real, imag);
  std::string firstError;
  // Every candidate is tried; the quads kept are those with the fewest folded quads and, among them, the smallest
  // Hausdorff distance (where |ζ| is small the quads grow, and cut off the surface's features).
  BoundaryQuadMesh best;
  int bestFolded = std::numeric_limits<int>::max();
  double bestDistance = std::numeric_limits<double>::infinity();
  // The combinations are tried only when the basis forms and their sum leave folds or a Hausdorff distance above
  // 1% of the diagonal (each costs a factorization of the double's Laplacian per attempt).
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : mesh.Points)
  {
    box.extend(p);
  }
  const size_t basisAndSum = g > 1 ? g + 1 : g;
  for (size_t k = 0; k < real.size() && !budget.Exhausted(); ++k)
  {
    if (k == basisAndSum && bestFolded == 0 && bestDistance <= 0.01 * box.diagonal().norm())
    {
      break;
    }
    std::vector<Zero> zeros;
    int pairs = 0;
    std::string attemptError;
    if (!CancelSpuriousZeros(doubled, ZerosOfForm(doubled, imag[k]), 2, zeros, pairs, attemptError))
    {
      firstError = firstError.empty() ? "form " + std::to_string(k) + ": " + attemptError : firstError;
      continue;
    }
    // f̃ ≈ 2f on both sheets: the double's map at the scale s / 2 for `target` quads on the surface.
    const double formArea = FormWedgeArea(doubled, real[k], imag[k]);
    const double scale = 0.5 * std::sqrt(2.0 * target / formArea);
    bool folds = false, done = false;
    // The basis forms and their sum get five scales; the combinations, tried for a better place of the zeros,
    // two (each with and without the zeros kept apart).
    const int scales = k <= static_cast<size_t>(g) ? 5 : 2;
    int tried = 0;
    for (const double factor : { 1.0, 1.04, 0.96, 1.08, 0.92 })
    {
      if (tried++ == scales)
      {
        break;
      }
      for (const bool separate : { false, true })
      {
        if ((separate && zeros.size() < 2) || budget.Exhausted() || folds || done)
        {
          continue;
        }
        IntegerGridMapOptions mapOptions;
        mapOptions.ScaleU = mapOptions.ScaleV = scale * factor;
        mapOptions.SeparateZeros = separate;
        mapOptions.AreaBalance = areaBalance;
        mapOptions.Generators = &forms.Generators;
        mapOptions.Harmonic = &forms.Harmonic;
        // Each attempt's untangling gets a share of what is left (one that folds widely would take it all).
        GridMapWorkBudget attemptBudget;
        attemptBudget.Limit = std::min(budget.Limit - budget.Used, 40LL * cover.Mesh.NumberOfPoints() + 100000);
        mapOptions.Budget = &attemptBudget;
        IntegerGridMap map, symmetricMap;
        QuadMesh quads;
        bool made = ComputeIntegerGridMap(cover.Mesh, doubled, real[k], imag[k], zeros, mapOptions, map,
                      attemptError) &&
          SymmetrizeGridMap(doubled, cover.Involution, map, symmetricMap, attemptError);
        folds = made && symmetricMap.InvertedFaces > 0;
        made = made && ExtractQuads(cover.Mesh, doubled, symmetricMap, quads, attemptError);
        budget.Used += attemptBudget.Used;
        const QuadMeshCheck check = made ? CheckQuadMesh(quads) : QuadMeshCheck();
        if (made && check.ClosedManifold)
        {
          BoundaryQuadMesh candidate = result;
          FirstSheetQuads(mesh, topology, cover, quads, candidate);
          candidate.SymmetricForm = static_cast<int>(k);
          for (const Zero& z : zeros)
          {
            if (z.Vertex < cover.FirstSheetVertices) // the first sheet's ids are the input's (and chord midpoints)
            {
              candidate.FormZeros.push_back(z);
              const bool onBoundary = cover.Involution[z.Vertex] == z.Vertex;
              candidate.SingularPoints.push_back(cover.Mesh.Points[z.Vertex]);
              candidate.SingularValences.push_back(onBoundary ? 2 * (z.Order + 1) + 1 : 4 * (z.Order + 1));
            }
          }
          // Fewest folded quads first (the fold relaxation may not remove them), then the smallest Hausdorff
          // distance to the surface (dense, both ways; measured only when the folds tie or are fewer).
          const int folded = CountFoldedQuads(mesh, candidate);
          if (folded <= bestFolded)
          {
            double forward = 0.0, backward = 0.0;
            QuadSurfaceHausdorff(mesh, candidate.Points, candidate.Quads, forward, backward);
            const double distance = std::max(forward, backward);
            if (folded < bestFolded || distance < bestDistance)
            {
              bestFolded = folded;
              bestDistance = distance;
              best = std::move(candidate);
            }
          }
          done = true;
          break;
        }
        if (made)
        {
          attemptError = "the quads of the double are not a closed manifold (" +
            std::to_string(check.NonManifoldEdges) + " non-manifold edges, " +
            std::to_string(check.BadVertexLinks) + " bad vertex links)";
        }
        if (firstError.empty())
        {
          firstError = "form " + std::to_string(k) + ": " + attemptError;
        }
      }
    }
    for (const Zero& z : zeros)
    {
      // The surface's vertex (a zero at a chord midpoint of the double is not one, and is not refined at).
      const int v = z.Vertex < cover.FirstSheetVertices ? z.Vertex : cover.Involution[z.Vertex];
      if (folds && v < static_cast<int>(refine.size()))
      {
        refine[v] = std::max(refine[v], z.Order);
      }
    }
  }
  if (best.SymmetricForm >= 0)
  {
    result = std::move(best);
    return true;
  }
  error = firstError;
  return false;
}

} // namespace

bool SymmetricFormQuads(const SurfaceMesh& mesh, const MeshTopology& topology, const BoundaryQuadOptions& options,
  BoundaryQuadMesh& result, std::string& error)
{
  const int target = options.Counts[0] > 0 && options.Counts[1] > 0 ? options.Counts[0] * options.Counts[1]
                                                                    : options.TargetQuadCount;
  // One work bound for every attempt and refinement (GridMapWorkBudget; about 1-3 µs a unit: 1-3 s, and under a
  // second per 1000 vertices of the surface).
  GridMapWorkBudget budget;
  budget.Limit = 400LL * mesh.NumberOfPoints() + 1000000;
  std::string firstError;
  std::unique_ptr<RefinedMesh> refined;
  for (const double angleFactor : { 0.0, 0.8, 0.6 })
  {
    const SurfaceMesh& work = refined ? refined->Mesh : mesh;
    const MeshTopology& workTopology = refined ? *refined->Topology : topology;
    std::vector<int> refine(work.NumberOfPoints(), 0);
    std::string attemptError;
    if (QuadsOfDouble(work, workTopology, target, options.AreaBalance, budget, result, refine, attemptError))
    {
      if (refined)
      {
        std::vector<Eigen::Vector3d> barycentric(result.PointFace.size(), Eigen::Vector3d(1.0, 0.0, 0.0));
        std::vector<int> quadFaces;
        MapToParentFaces(*refined, result.PointFace, barycentric, quadFaces);
        result.RefinedFaces = refined->Mesh.NumberOfFaces() - mesh.NumberOfFaces();
      }
      result.Lattice.assign(result.Points.size(), { -1, -1 });
      return true;
    }
    firstError = firstError.empty() ? attemptError : firstError;
    if (budget.Exhausted() || *std::max_element(refine.begin(), refine.end()) == 0 || angleFactor == 0.6)
    {
      break;
    }
    // Split the wide angles at the zeros whose maps folded (the cone angle 2π(m + 1) multiplies them by m + 1)
    // on a refined copy of the surface, then everything again. The refined faces lie in their parents' planes.
    const double nextFactor = angleFactor == 0.0 ? 0.8 : 0.6;
    std::vector<RefinedFace> faces = InitialFaces(workTopology, Eigen::VectorXd::Zero(workTopology.NumberOfEdges()),
      Eigen::VectorXd::Zero(workTopology.NumberOfEdges()));
    std::vector<Eigen::Vector3d> points = work.Points;
    int splits = 0;
    for (int v = 0; v < work.NumberOfPoints(); ++v)
    {
      const double maxAngle = nextFactor * 3.14159265358979323846 / (refine[v] + 1);
      splits += refine[v] > 0 ? RefineStar(points, faces, v, maxAngle, 64) : 0;
    }
    if (splits == 0)
    {
      break;
    }
    if (refined) // faces of the previous refinement: their parents are the input's (only the parents are used)
    {
      for (RefinedFace& face : faces)
      {
        face.Parent = refined->Parent[face.Parent];
      }
    }
    auto nextMesh = std::make_unique<RefinedMesh>();
    AssembleRefinedMesh(points, faces, *nextMesh);
    refined = std::move(nextMesh);
  }
  error = "no symmetric form of the double gave valid quads" +
    std::string(budget.Exhausted() ? " (the work bound was reached)" : "") +
    (refined ? " (also with the surface refined at the zeros)" : "") + "; the first: " + firstError;
  return false;
}

} // namespace boundaryquads
} // namespace cm
