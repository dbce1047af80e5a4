#include "HexExistence.h"

#include "LinkingNumbers.h"
#include "MeshTopology.h"
#include "MeshValidation.h"
#include "SelfIntersections.h"
#include "Timing.h"
#include "Z2Homology.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <memory>
#include <numeric>
#include <stdexcept>

namespace cm
{

const char* HexCheckMethodName(HexCheckMethod method)
{
  switch (method)
  {
    case HexCheckMethod::Linking: return "linking";
    case HexCheckMethod::Homology: return "homology";
    case HexCheckMethod::Both: return "both";
  }
  return "unknown";
}

std::vector<std::string> ValidateQuadSurface(const SurfaceMesh& mesh)
{
  ValidationOptions options;
  options.Faces = RequiredFaces::Quads;
  options.RequireClosed = true;
  options.RequireSingleComponent = false;
  const ValidationReport report = ValidateSurface(mesh, options);
  if (report.HasErrors())
  {
    std::string message = "invalid quad surface: " + report.ErrorMessage();
    const MeshProblem* open = report.Find(ProblemKind::OpenSurface);
    if (open && open->IsError)
    {
      message += " (faces given separately, with their own copies of shared points, look open: merge coincident "
                 "points first, e.g. vtkCleanPolyData)";
    }
    throw HexInputError(message);
  }
  std::vector<std::string> warnings;
  for (const MeshProblem& problem : report.Problems)
  {
    if (!problem.IsError)
    {
      warnings.push_back(problem.Message);
    }
  }
  // Coincident vertices: the surface touches itself there.
  std::vector<int> used;
  {
    std::vector<char> isUsed(mesh.NumberOfPoints(), 0);
    for (int v : mesh.Faces.Indices)
    {
      isUsed[v] = 1;
    }
    for (int v = 0; v < mesh.NumberOfPoints(); ++v)
    {
      if (isUsed[v])
      {
        used.push_back(v);
      }
    }
  }
  auto less = [&](int a, int b) {
    const Eigen::Vector3d& p = mesh.Points[a];
    const Eigen::Vector3d& q = mesh.Points[b];
    return p[0] != q[0] ? p[0] < q[0] : (p[1] != q[1] ? p[1] < q[1] : (p[2] != q[2] ? p[2] < q[2] : a < b));
  };
  std::sort(used.begin(), used.end(), less);
  int duplicates = 0;
  int firstA = -1, firstB = -1;
  for (size_t i = 1; i < used.size(); ++i)
  {
    if (mesh.Points[used[i]] == mesh.Points[used[i - 1]])
    {
      if (duplicates++ == 0)
      {
        firstA = std::min(used[i - 1], used[i]);
        firstB = std::max(used[i - 1], used[i]);
      }
    }
  }
  if (duplicates > 0)
  {
    const Eigen::Vector3d& p = mesh.Points[firstA];
    throw HexInputError(std::to_string(duplicates) + (duplicates == 1 ? " vertex has" : " vertices have") +
      " the same coordinates as another vertex, first vertices " + std::to_string(firstA) + " and " +
      std::to_string(firstB) + " at (" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " +
      std::to_string(p[2]) + "): the surface touches itself there (merge the points, e.g. vtkCleanPolyData, if "
                             "they are one vertex)");
  }
  return warnings;
}

std::vector<std::vector<int>> HandleWalks(
  const MeshTopology& topology, const HomologyGenerators& generators, const Eigen::VectorXi& coefficients)
{
  std::map<int, Eigen::VectorXi> byComponent;
  for (int k = 0; k < coefficients.size(); ++k)
  {
    if (coefficients[k] != 0)
    {
      auto it = byComponent.find(generators.LoopComponent[k]);
      if (it == byComponent.end())
      {
        it = byComponent.emplace(generators.LoopComponent[k], Eigen::VectorXi::Zero(coefficients.size())).first;
      }
      it->second[k] = coefficients[k];
    }
  }
  std::vector<std::vector<int>> walks;
  for (const auto& [component, c] : byComponent)
  {
    std::vector<int> walk = CombinedClosedWalk(topology, generators, c);
    if (!walk.empty())
    {
      walks.push_back(std::move(walk));
    }
  }
  return walks;
}

namespace
{

int WalkEdges(const std::vector<std::vector<int>>& walks)
{
  int n = 0;
  for (const auto& w : walks)
  {
    n += static_cast<int>(w.size());
  }
  return n;
}

// Shortest closed walk starting at one of `starts` whose Z2 class lies in the bounding subspace (spanned mod 2 by
// the rows of `boundingBasis`, in generator coordinates) and whose length is odd: BFS in the cover of the vertex
// graph by Z2^(g+1) whose edge labels are the annihilator cochains of the bounding subspace and the parity 1.
// Only walks shorter than `maxLength` are searched; empty when none is found or the cover is too large.
std::vector<int> ShortestOddBoundingWalk(const MeshTopology& topology, const Eigen::MatrixXd& theta,
  const IntegerMatrix& boundingBasis, const std::vector<int>& starts, int maxLength)
{
  const int g = static_cast<int>(boundingBasis.rows());
  const int bits = g + 1;
  const int numVertices = topology.NumberOfVertices();
  if (bits > 20 || (static_cast<long long>(numVertices) << bits) > 4000000LL)
  {
    return {};
  }
  const IntegerMatrix annihilator = NullSpaceMod2(boundingBasis);
  const int numEdges = topology.NumberOfEdges();
  std::vector<std::uint32_t> label(numEdges, 0);
  for (int e = 0; e < numEdges; ++e)
  {
    std::uint32_t mask = 1u << g;
    for (int i = 0; i < annihilator.rows(); ++i)
    {
      long long sum = 0;
      for (int k = 0; k < annihilator.cols(); ++k)
      {
        if (annihilator(i, k) & 1)
        {
          sum += std::llround(theta(e, k));
        }
      }
      if (sum & 1)
      {
        mask |= 1u << i;
      }
    }
    label[e] = mask;
  }
  const std::uint32_t states = static_cast<std::uint32_t>(numVertices) << bits;
  std::vector<int> stamp(states, -1);
  std::vector<std::uint32_t> parent(states, 0);
  std::vector<int> distance(states, 0);
  std::vector<int> best;
  int round = 0;
  for (int s : starts)
  {
    ++round;
    const std::uint32_t source = static_cast<std::uint32_t>(s) << bits;
    const std::uint32_t target = source | (1u << g);
    std::deque<std::uint32_t> queue{ source };
    stamp[source] = round;
    distance[source] = 0;
    const int limit = best.empty() ? maxLength : static_cast<int>(best.size());
    bool found = false;
    while (!queue.empty() && !found)
    {
      const std::uint32_t state = queue.front();
      queue.pop_front();
      if (distance[state] + 1 >= limit)
      {
        break; // BFS order: every later state is at least as far
      }
      const int v = static_cast<int>(state >> bits);
      const std::uint32_t mask = state & ((1u << bits) - 1);
      for (int i = 0; i < topology.VertexDegree(v) && !found; ++i)
      {
        const int e = topology.VertexEdge(v, i);
        const auto& ev = topology.EdgeVertices(e);
        const int w = ev[0] == v ? ev[1] : ev[0];
        const std::uint32_t next = (static_cast<std::uint32_t>(w) << bits) | (mask ^ label[e]);
        if (stamp[next] == round)
        {
          continue;
        }
        stamp[next] = round;
        parent[next] = state;
        distance[next] = distance[state] + 1;
        queue.push_back(next);
        found = next == target;
      }
    }
    if (found)
    {
      std::vector<int> walk;
      for (std::uint32_t state = parent[target]; state != source; state = parent[state])
      {
        walk.push_back(static_cast<int>(state >> bits));
      }
      walk.push_back(s);
      std::reverse(walk.begin(), walk.end());
      best = std::move(walk); // closed: the last vertex is joined to s by the final edge
    }
  }
  return best;
}

// Integer coordinates of a closed walk in the generator basis: its periods of the dual cohomology basis.
Eigen::VectorXi WalkCoordinates(const MeshTopology& topology, const Eigen::MatrixXd& theta,
  const std::vector<std::vector<int>>& walks)
{
  Eigen::VectorXd periods = Eigen::VectorXd::Zero(theta.cols());
  for (const auto& walk : walks)
  {
    Chain chain;
    std::string error;
    if (!ChainOfClosedWalk(topology, walk, chain, error))
    {
      throw std::runtime_error("a handle walk is not closed: " + error);
    }
    periods += Periods(chain, theta);
  }
  return periods.array().round().cast<int>().matrix();
}

// Timings of the phases (HexCheckResult::TimingsMs) and the progress callback.
class PhaseTimer
{
public:
  PhaseTimer(HexCheckResult& result, const HexCheckOptions& options)
    : Result(result)
    , Options(options)
    , Begin(std::chrono::steady_clock::now())
    , Phase(Begin)
  {
  }

  void Lap(const char* name, double done)
  {
    this->Result.TimingsMs.emplace_back(name, MillisecondsSince(this->Phase));
    this->Phase = std::chrono::steady_clock::now();
    if (this->Options.Progress)
    {
      this->Options.Progress(done);
    }
  }

  void Total() { this->Result.TimingsMs.emplace_back("total", MillisecondsSince(this->Begin)); }

private:
  HexCheckResult& Result;
  const HexCheckOptions& Options;
  const std::chrono::steady_clock::time_point Begin;
  std::chrono::steady_clock::time_point Phase;
};

// Quads and genus per boundary component, and a warning when quads share more than one edge. Returns the total
// genus.
int CountComponents(const SurfaceMesh& mesh, const MeshTopology& topology, HexCheckResult& result)
{
  const int numVertices = topology.NumberOfVertices();
  const int numEdges = topology.NumberOfEdges();
  const int numFaces = topology.NumberOfFaces();
  {
    std::map<std::pair<int, int>, int> sharedEdges;
    for (int e = 0; e < numEdges; ++e)
    {
      const int a = topology.LeftFace(e), b = topology.RightFace(e);
      ++sharedEdges[{ std::min(a, b), std::max(a, b) }];
    }
    int pairs = 0;
    std::pair<int, int> first{ -1, -1 };
    for (const auto& [faces, count] : sharedEdges)
    {
      if (count > 1 && pairs++ == 0)
      {
        first = faces;
      }
    }
    if (pairs > 0)
    {
      result.Warnings.push_back(std::to_string(pairs) + " pairs of quads share more than one edge, first quads " +
        std::to_string(first.first) + " and " + std::to_string(first.second) +
        " (a valence-2 vertex): the input is not a strict quad mesh; the parity criterion is evaluated anyway");
    }
  }
  result.Quads = numFaces;
  result.BoundaryComponents = topology.NumberOfComponents();
  const int numComponents = result.BoundaryComponents;
  std::vector<int> componentVertices(numComponents, 0), componentEdges(numComponents, 0);
  result.ComponentQuads.assign(numComponents, 0);
  std::vector<int> vertexComponent(numVertices, -1);
  for (int f = 0; f < numFaces; ++f)
  {
    const int c = topology.FaceComponent(f);
    ++result.ComponentQuads[c];
    for (int k = 0; k < mesh.Faces.Degree(f); ++k)
    {
      vertexComponent[mesh.Faces.Vertex(f, k)] = c;
    }
  }
  for (int v = 0; v < numVertices; ++v)
  {
    if (vertexComponent[v] >= 0)
    {
      ++componentVertices[vertexComponent[v]];
    }
  }
  for (int e = 0; e < numEdges; ++e)
  {
    ++componentEdges[topology.FaceComponent(topology.GetEdgeSide(e, 0).Face)];
  }
  int totalGenus = 0;
  for (int c = 0; c < numComponents; ++c)
  {
    const int chi = componentVertices[c] - componentEdges[c] + result.ComponentQuads[c];
    result.ComponentGenus.push_back((2 - chi) / 2);
    totalGenus += result.ComponentGenus.back();
  }
  return totalGenus;
}

// Valences, colorability, bipartiteness.
void ColourVertices(const MeshTopology& topology, HexCheckResult& result)
{
  const int numVertices = topology.NumberOfVertices();
  result.Valence.assign(numVertices, 0);
  result.Colorable = true;
  for (int v = 0; v < numVertices; ++v)
  {
    result.Valence[v] = topology.VertexDegree(v);
    if (topology.IsVertexUsed(v) && result.Valence[v] % 2 != 0)
    {
      result.Colorable = false;
    }
  }
  result.VertexColor.assign(numVertices, -1);
  result.Bipartite = true;
  for (int root = 0; root < numVertices; ++root)
  {
    if (!topology.IsVertexUsed(root) || result.VertexColor[root] >= 0)
    {
      continue;
    }
    result.VertexColor[root] = 0;
    std::deque<int> queue{ root };
    while (!queue.empty())
    {
      const int v = queue.front();
      queue.pop_front();
      for (int i = 0; i < topology.VertexDegree(v); ++i)
      {
        const auto& ev = topology.EdgeVertices(topology.VertexEdge(v, i));
        const int w = ev[0] == v ? ev[1] : ev[0];
        if (result.VertexColor[w] < 0)
        {
          result.VertexColor[w] = 1 - result.VertexColor[v];
          queue.push_back(w);
        }
        else if (result.VertexColor[w] == result.VertexColor[v])
        {
          result.Bipartite = false;
        }
      }
    }
  }
}

// Self-intersecting input is rejected: a domain boundary must be embedded.
void RejectIntersectingQuads(const SurfaceMesh& mesh)
{
  const std::vector<std::array<int, 2>> pairs = FindSelfIntersections(mesh);
  if (!pairs.empty())
  {
    std::string list;
    for (size_t i = 0; i < pairs.size() && i < 4; ++i)
    {
      list += (i ? ", " : "") + std::to_string(pairs[i][0]) + "-" + std::to_string(pairs[i][1]);
    }
    throw HexInputError("the surface intersects itself: " + std::to_string(pairs.size()) +
      (pairs.size() >= 1000 ? " or more" : "") + (pairs.size() == 1 ? " pair" : " pairs") +
      " of quads intersect (quads " + list + (pairs.size() > 4 ? ", ..." : "") +
      "); a domain boundary must be embedded");
  }
}

// TetGen treats points closer than 1e-8 of the bounding box as coincident and fails on them (fatally, in
// TetGen 1.5.0): reject such input with a message instead.
void RejectNearlyCoincidentVertices(const SurfaceMesh& mesh, const MeshTopology& topology)
{
  std::vector<int> order;
  Eigen::AlignedBox3d box;
  for (int v = 0; v < topology.NumberOfVertices(); ++v)
  {
    if (topology.IsVertexUsed(v))
    {
      order.push_back(v);
      box.extend(mesh.Points[v]);
    }
  }
  const double tolerance = 1e-8 * box.diagonal().norm();
  std::sort(order.begin(), order.end(), [&](int a, int b) { return mesh.Points[a][0] < mesh.Points[b][0]; });
  for (size_t i = 0; i < order.size(); ++i)
  {
    for (size_t j = i + 1; j < order.size() && mesh.Points[order[j]][0] - mesh.Points[order[i]][0] <= tolerance;
         ++j)
    {
      const double d = (mesh.Points[order[j]] - mesh.Points[order[i]]).norm();
      if (d <= tolerance)
      {
        throw HexInputError("vertices " + std::to_string(std::min(order[i], order[j])) + " and " +
          std::to_string(std::max(order[i], order[j])) + " are only " + std::to_string(d) +
          " apart (less than 1e-8 of the model size): TetGen cannot mesh such features; merge them or use "
          "Method=Linking");
      }
    }
  }
}

// TetGen's own detection, since TetGen cannot recover from input it finds self-intersecting.
void RejectTetGenIntersections(const SurfaceMesh& mesh)
{
  const std::vector<int> faces = SelfIntersectingFaces(mesh);
  if (!faces.empty())
  {
    std::string list;
    for (size_t i = 0; i < faces.size() && i < 6; ++i)
    {
      list += (i ? ", " : "") + std::to_string(faces[i]);
    }
    throw HexInputError("the surface intersects itself: TetGen finds " + std::to_string(faces.size()) +
      " quads involved in self-intersections (quads " + list + (faces.size() > 6 ? ", ..." : "") +
      "); a domain boundary must be embedded");
  }
}

// The domain: orientation and the components of Ω, their quad counts and parity.
void FindDomain(const SurfaceMesh& mesh, const MeshTopology& topology, bool detected, HexCheckResult& result)
{
  try
  {
    result.Domain = DecomposeDomain(mesh, topology);
  }
  catch (const HexInputError& error)
  {
    if (detected)
    {
      throw;
    }
    throw HexInputError(std::string(error.what()) +
      " (or the surface intersects itself: self-intersection detection was off)");
  }
  result.DomainQuads.assign(result.Domain.DomainComponents, 0);
  for (int c = 0; c < result.BoundaryComponents; ++c)
  {
    result.DomainQuads[result.Domain.ComponentDomain[c]] += result.ComponentQuads[c];
  }
  result.EvenQuadCount = std::all_of(
    result.DomainQuads.begin(), result.DomainQuads.end(), [](int quads) { return quads % 2 == 0; });
}

// Homology generators of the surface (in result.Generators), their dual cohomology basis, intersection numbers
// and lengths.
struct SurfaceHomology
{
  Eigen::MatrixXd Theta;
  Eigen::MatrixXi Intersection;
  std::vector<int> LoopLength;
};

SurfaceHomology FindGenerators(
  const SurfaceMesh& mesh, const MeshTopology& topology, int totalGenus, HexCheckResult& result)
{
  SurfaceHomology homology;
  result.Generators = TreeCotreeGenerators(topology, mesh.Points);
  const int numLoops = static_cast<int>(result.Generators.Loops.size());
  if (numLoops != 2 * totalGenus)
  {
    throw std::runtime_error("tree-cotree gave " + std::to_string(numLoops) +
      " generator loops for total genus " + std::to_string(totalGenus));
  }
  homology.Theta = DualCohomologyBasis(topology, result.Generators);
  // (IntersectionMatrix cannot take an empty basis: Eigen's maxCoeff of an empty matrix is undefined.)
  homology.Intersection = numLoops > 0 ? IntersectionMatrix(topology, homology.Theta) : Eigen::MatrixXi(0, 0);
  homology.LoopLength.resize(numLoops);
  for (int k = 0; k < numLoops; ++k)
  {
    homology.LoopLength[k] = static_cast<int>(result.Generators.Loops[k].size());
  }
  return homology;
}

// The bounding subspace by each requested method, with the analyses the witness check asks again.
struct BoundingSubspace
{
  IntegerMatrix LinkingBasis, HomologyBasis;
  std::unique_ptr<LinkingAnalysis> Linking;
  std::unique_ptr<Z2DomainHomology> Homology;
  std::unique_ptr<TetrahedralMesh> Tets;
};

void BoundingByLinking(const SurfaceMesh& mesh, const HexCheckOptions& options, int totalGenus,
  const Eigen::MatrixXi& intersection, HexCheckResult& result, BoundingSubspace& bounding)
{
  const int numLoops = static_cast<int>(result.Generators.Loops.size());
  bounding.Linking = std::make_unique<LinkingAnalysis>(mesh, result.Generators, options.PushOffFraction);
  result.LinkingMatrix = bounding.Linking->LinkingMatrix();
  // lk(γ_i, γ_j⁺) − lk(γ_j, γ_i⁺) = lk(γ_i, γ_j⁺) − lk(γ_i, γ_j⁻) counts the crossings of γ_i with the band from
  // γ_j⁻ to γ_j⁺: the algebraic intersection number. A push-off that crosses the surface breaks this identity.
  const IntegerMatrix skew = result.LinkingMatrix - result.LinkingMatrix.transpose();
  if (skew != -intersection.cast<std::int64_t>())
  {
    throw std::runtime_error("the linking numbers of the pushed-off loops are inconsistent with their "
                             "intersection numbers (L - Lt != -I): a push-off crosses the surface; try a "
                             "smaller PushOffFraction or Method=Homology");
  }
  bounding.LinkingBasis = bounding.Linking->BoundingCombinations();
  const IntegerMatrix& linkingBasis = bounding.LinkingBasis;
  if (linkingBasis.rows() != totalGenus)
  {
    throw std::runtime_error("the linking matrix has rank " +
      std::to_string(numLoops - linkingBasis.rows()) + ", expected " + std::to_string(totalGenus) +
      " (the pushed-off loops cross the surface?); try Method=Homology");
  }
  // The bounding subspace is isotropic: bounding cycles have zero algebraic intersection.
  const IntegerMatrix products = linkingBasis * intersection.cast<std::int64_t>() * linkingBasis.transpose();
  if (!products.isZero())
  {
    throw std::runtime_error("the linking-number kernel is not isotropic for the "
                             "intersection form");
  }
}

void BoundingByHomology(const SurfaceMesh& mesh, const HexCheckOptions& options, int totalGenus,
  const Eigen::MatrixXi& intersection, PhaseTimer& timer, HexCheckResult& result, BoundingSubspace& bounding)
{
  const int numLoops = static_cast<int>(result.Generators.Loops.size());
  bounding.Tets = std::make_unique<TetrahedralMesh>(TetrahedralizeDomain(mesh, options.TetGenSwitches));
  const TetrahedralMesh& tets = *bounding.Tets;
  result.Tetrahedra = static_cast<int>(tets.Tetrahedra.size());
  timer.Lap("tetrahedralize", 0.8);
  bounding.Homology = std::make_unique<Z2DomainHomology>(tets);
  if (bounding.Homology->FirstBettiNumber() != totalGenus)
  {
    throw std::runtime_error("H1 of the tetrahedralization has rank " +
      std::to_string(bounding.Homology->FirstBettiNumber()) + ", expected the total genus " +
      std::to_string(totalGenus));
  }
  std::vector<std::vector<std::vector<int>>> cycles(numLoops);
  for (int k = 0; k < numLoops; ++k)
  {
    std::vector<int> walk;
    for (int v : result.Generators.Loops[k])
    {
      walk.push_back(tets.SurfaceVertex[v]);
    }
    cycles[k] = { walk };
  }
  bounding.HomologyBasis = bounding.Homology->BoundingCombinations(cycles);
  const IntegerMatrix& homologyBasis = bounding.HomologyBasis;
  if (homologyBasis.rows() != totalGenus)
  {
    throw std::runtime_error("" + std::to_string(homologyBasis.rows()) +
      " independent generator combinations bound in the tetrahedralization, expected " +
      std::to_string(totalGenus));
  }
  const IntegerMatrix products = homologyBasis * intersection.cast<std::int64_t>() * homologyBasis.transpose();
  for (int i = 0; i < products.rows(); ++i)
  {
    for (int j = 0; j < products.cols(); ++j)
    {
      if (products(i, j) % 2 != 0)
      {
        throw std::runtime_error("the Z2-homology kernel is not isotropic");
      }
    }
  }
}

// Handle cycles: a basis with at most one odd element (the other odd ones get the first added). Fills
// result.HandleCycles and result.Witness; returns the basis rows used.
IntegerMatrix FindHandleCycles(const MeshTopology& topology, IntegerMatrix basis, bool integerBasis,
  const std::vector<int>& loopLength, HexCheckResult& result)
{
  const int numLoops = static_cast<int>(loopLength.size());
  auto parity = [&](int row) {
    long long sum = 0;
    for (int k = 0; k < numLoops; ++k)
    {
      sum += basis(row, k) * loopLength[k];
    }
    return static_cast<int>(((sum % 2) + 2) % 2);
  };
  std::vector<std::vector<std::vector<int>>> walks(basis.rows());
  int witness = -1;
  for (int i = 0; i < basis.rows(); ++i)
  {
    walks[i] = HandleWalks(topology, result.Generators, basis.row(i).cast<int>().transpose());
    if (parity(i) == 1 && (witness < 0 || WalkEdges(walks[i]) < WalkEdges(walks[witness])))
    {
      witness = i;
    }
  }
  if (witness >= 0)
  {
    for (int i = 0; i < basis.rows(); ++i)
    {
      if (i != witness && parity(i) == 1)
      {
        basis.row(i) -= basis.row(witness);
        if (!integerBasis)
        {
          basis.row(i) = basis.row(i).unaryExpr([](std::int64_t x) { return ((x % 2) + 2) % 2; });
        }
        walks[i] = HandleWalks(topology, result.Generators, basis.row(i).cast<int>().transpose());
      }
    }
  }
  for (int i = 0; i < basis.rows(); ++i)
  {
    HandleCycle cycle;
    cycle.Coefficients = basis.row(i).cast<int>().transpose();
    cycle.Walks = walks[i];
    cycle.Edges = WalkEdges(walks[i]);
    cycle.Odd = cycle.Edges % 2 != 0;
    if (static_cast<int>(cycle.Odd) != parity(i))
    {
      throw std::runtime_error("the parity of a handle walk does not match its coefficients");
    }
    result.HandleCycles.push_back(std::move(cycle));
  }
  result.Witness = witness;
  return basis;
}

// A shorter witness: the shortest odd bounding walk through a few of the witness's vertices, checked to bound by
// the method that found the basis.
void ShortenWitness(const MeshTopology& topology, const Eigen::MatrixXd& theta, const IntegerMatrix& basis,
  const BoundingSubspace& bounding, HexCheckResult& result)
{
  HandleCycle& w = result.HandleCycles[result.Witness];
  std::vector<int> vertices;
  for (const auto& walk : w.Walks)
  {
    vertices.insert(vertices.end(), walk.begin(), walk.end());
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  std::vector<int> starts;
  const size_t maxStarts = 16;
  for (size_t i = 0; i < std::min(vertices.size(), maxStarts); ++i)
  {
    starts.push_back(vertices[i * vertices.size() / std::min(vertices.size(), maxStarts)]);
  }
  IntegerMatrix mod2 = basis.unaryExpr([](std::int64_t x) { return ((x % 2) + 2) % 2; });
  const std::vector<int> shorter = ShortestOddBoundingWalk(topology, theta, mod2, starts, w.Edges);
  if (shorter.empty() || static_cast<int>(shorter.size()) >= w.Edges)
  {
    return;
  }
  const std::vector<std::vector<int>> shorterWalks{ shorter };
  bool bounds = false;
  if (bounding.Linking)
  {
    bounds = bounding.Linking->Bounds(shorterWalks, /*mod2=*/true);
  }
  else
  {
    std::vector<int> mapped;
    for (int v : shorter)
    {
      mapped.push_back(bounding.Tets->SurfaceVertex[v]);
    }
    bounds = bounding.Homology->Bounds({ mapped });
  }
  if (!bounds)
  {
    throw std::runtime_error("the shortened witness does not bound in the domain");
  }
  w.Walks = shorterWalks;
  w.Edges = static_cast<int>(shorter.size());
  w.Coefficients = WalkCoordinates(topology, theta, shorterWalks);
  w.Odd = true;
}

} // namespace

HexCheckResult CheckHexExistence(const SurfaceMesh& mesh, const HexCheckOptions& options)
{
  HexCheckResult result;
  PhaseTimer timer(result, options);
  result.Method = HexCheckMethodName(options.Method);
  const bool useLinking = options.Method != HexCheckMethod::Homology;
  const bool useHomology = options.Method != HexCheckMethod::Linking;

  // Validation and counts.
  result.Warnings = ValidateQuadSurface(mesh);
  const MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
  const int totalGenus = CountComponents(mesh, topology, result);
  ColourVertices(topology, result);
  timer.Lap("validate", 0.1);

  const bool detected = options.DetectSelfIntersections || useHomology;
  if (detected)
  {
    RejectIntersectingQuads(mesh);
  }
  if (useHomology)
  {
    RejectNearlyCoincidentVertices(mesh, topology);
  }
  if (useHomology && options.TetGenSelfIntersectionCheck)
  {
    RejectTetGenIntersections(mesh);
  }
  if (detected)
  {
    timer.Lap("self_intersections", 0.25);
  }

  FindDomain(mesh, topology, detected, result);
  timer.Lap("domain", 0.35);

  const SurfaceHomology surface = FindGenerators(mesh, topology, totalGenus, result);
  timer.Lap("generators", 0.45);

  BoundingSubspace bounding;
  if (useLinking)
  {
    BoundingByLinking(mesh, options, totalGenus, surface.Intersection, result, bounding);
    timer.Lap("linking", 0.7);
  }
  if (useHomology)
  {
    BoundingByHomology(mesh, options, totalGenus, surface.Intersection, timer, result, bounding);
    timer.Lap("homology", 0.9);
  }
  if (useLinking && useHomology)
  {
    const int numLoops = static_cast<int>(surface.LoopLength.size());
    IntegerMatrix stacked(bounding.LinkingBasis.rows() + bounding.HomologyBasis.rows(), numLoops);
    stacked << bounding.LinkingBasis, bounding.HomologyBasis;
    if (RankMod2(bounding.LinkingBasis) != totalGenus || RankMod2(stacked) != totalGenus)
    {
      throw std::runtime_error("the linking-number and Z2-homology methods disagree on which "
                               "loops bound in the domain");
    }
  }

  const IntegerMatrix basis = FindHandleCycles(topology,
    useLinking ? bounding.LinkingBasis : bounding.HomologyBasis, useLinking, surface.LoopLength, result);
  if (result.Witness >= 0 && options.ShortenWitness)
  {
    ShortenWitness(topology, surface.Theta, basis, bounding, result);
  }
  timer.Lap("handles", 1.0);

  if (!result.EvenQuadCount)
  {
    result.AdmitsHexMesh = false;
    result.Reason = "odd number of quads";
  }
  else if (result.Witness >= 0)
  {
    result.AdmitsHexMesh = false;
    result.Reason = "odd cycle bounding in the domain";
  }
  else
  {
    result.AdmitsHexMesh = true;
    result.Reason = "admits";
  }
  timer.Total();
  return result;
}

} // namespace cm
