// The integer grid map (IntegerGridMap.h) as a short sequence of named steps: round the periods and the zero
// offsets to the lattice (GridMapRounding.cxx), realise them by the harmonic correction (GridMapCorrection.cxx),
// untangle the charts that still fold (GridMapUntangling.cxx), balance the quad areas (AreaBalance.cxx), and store
// the result exactly (fixed-point vertex values and integer edge jumps, below).
#include "IntegerGridMap.h"

#include "HomologyBasis.h"
#include "IntegerGridMapSteps.h"
#include "Timing.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace cm
{

namespace gridmap
{

// Whether the chart triangle of face f under the edge cochain `map` (E × 2) is positively oriented, with a margin
// so that the fixed-point rounding of the vertex values (less than 2 units of 2^-FractionBits per coordinate)
// cannot flip it.
bool ChartPositive(const MeshTopology& topology, const Eigen::MatrixXd& map, int f)
{
  const int e01 = topology.FaceEdge(f, 0), e20 = topology.FaceEdge(f, 2);
  const double s01 = topology.FaceEdgeSign(f, 0), s20 = topology.FaceEdgeSign(f, 2);
  const double u1 = s01 * map(e01, 0), v1 = s01 * map(e01, 1);
  const double u2 = -s20 * map(e20, 0), v2 = -s20 * map(e20, 1);
  const double cross = u1 * v2 - v1 * u2;
  const double perimeter = std::hypot(u1, v1) + std::hypot(u2, v2) + std::hypot(u2 - u1, v2 - v1);
  return cross > 16.0 * perimeter / static_cast<double>(IntegerGridMap::One);
}

} // namespace gridmap

namespace
{

// Value of an edge cochain on the oriented edge a → b.
double Oriented(const MeshTopology& topology, const Eigen::VectorXd& form, int e, int a)
{
  return topology.EdgeVertices(e)[0] == a ? form[e] : -form[e];
}

// Breadth-first spanning tree of the used vertices from `root`: parent edge of every vertex (-1 at the root),
// in visiting order.
void SpanningTree(const MeshTopology& topology, int root, std::vector<int>& parentEdge, std::vector<int>& order)
{
  const int n = topology.NumberOfVertices();
  parentEdge.assign(n, -1);
  order.clear();
  std::vector<char> seen(n, 0);
  seen[root] = 1;
  order.push_back(root);
  for (size_t i = 0; i < order.size(); ++i)
  {
    const int v = order[i];
    for (int k = 0; k < topology.VertexDegree(v); ++k)
    {
      const int e = topology.VertexEdge(v, k);
      const auto& ev = topology.EdgeVertices(e);
      const int w = ev[0] == v ? ev[1] : ev[0];
      if (!seen[w])
      {
        seen[w] = 1;
        parentEdge[w] = e;
        order.push_back(w);
      }
    }
  }
}

// Integrates a closed cochain along the tree: value[root] = 0.
Eigen::VectorXd TreeIntegral(const MeshTopology& topology, const Eigen::VectorXd& form,
  const std::vector<int>& parentEdge, const std::vector<int>& order)
{
  Eigen::VectorXd value = Eigen::VectorXd::Zero(topology.NumberOfVertices());
  for (size_t i = 1; i < order.size(); ++i)
  {
    const int v = order[i];
    const int e = parentEdge[v];
    const auto& ev = topology.EdgeVertices(e);
    const int p = ev[0] == v ? ev[1] : ev[0];
    value[v] = value[p] + Oriented(topology, form, e, p);
  }
  return value;
}

// The sizes of the forms and the grid scales, a closed connected surface and valid, distinct zeros; sets the
// scales and the zeros of `result`.
bool CheckGridMapInput(const MeshTopology& topology, const Eigen::VectorXd& du, const Eigen::VectorXd& dv,
  const std::vector<Zero>& zeros, const IntegerGridMapOptions& options, IntegerGridMap& result, std::string& error)
{
  const int n = topology.NumberOfVertices();
  const int numEdges = topology.NumberOfEdges();
  if (du.size() != numEdges || dv.size() != numEdges)
  {
    error = "the forms du, dv must have one value per edge (" + std::to_string(numEdges) + ")";
    return false;
  }
  if (!(options.ScaleU > 0.0) || !(options.ScaleV > 0.0) || !std::isfinite(options.ScaleU) ||
    !std::isfinite(options.ScaleV))
  {
    error = "the grid scales must be positive and finite";
    return false;
  }
  if (topology.NumberOfComponents() != 1 || !topology.BoundaryLoops().empty())
  {
    error = "the integer grid map needs a closed connected surface";
    return false;
  }
  for (const Zero& z : zeros)
  {
    if (z.Vertex < 0 || z.Vertex >= n || z.Order < 1)
    {
      error = "invalid zero (vertex " + std::to_string(z.Vertex) + ", order " + std::to_string(z.Order) + ")";
      return false;
    }
  }
  result.ScaleU = options.ScaleU;
  result.ScaleV = options.ScaleV;
  result.Zeros = zeros;
  result.ZeroIndex.assign(n, -1);
  for (size_t k = 0; k < zeros.size(); ++k)
  {
    if (result.ZeroIndex[zeros[k].Vertex] >= 0)
    {
      error = "vertex " + std::to_string(zeros[k].Vertex) + " is listed twice as a zero";
      return false;
    }
    result.ZeroIndex[zeros[k].Vertex] = static_cast<int>(k);
  }
  return true;
}

// ‖final − alpha‖ / ‖alpha‖ in the cotan norm (|w_e| per edge): the relative size of the correction.
double RelativeCorrectionNorm(const Eigen::VectorXd& weights, const Eigen::MatrixXd& alpha,
  const Eigen::MatrixXd& final)
{
  const Eigen::MatrixXd correction = final - alpha;
  double alphaNorm = 0.0, correctionNorm = 0.0;
  for (int e = 0; e < static_cast<int>(alpha.rows()); ++e)
  {
    alphaNorm += std::abs(weights[e]) * alpha.row(e).squaredNorm();
    correctionNorm += std::abs(weights[e]) * correction.row(e).squaredNorm();
  }
  return alphaNorm > 0.0 ? std::sqrt(correctionNorm / alphaNorm) : 0.0;
}

// Exact representation: fixed-point vertex values along the tree (zeros exactly at integer points, every other
// vertex odd), integer jumps per edge. Fails when a zero is not at an integer point or the map is not closed.
bool StoreExactly(const MeshTopology& topology, const Eigen::MatrixXd& final, const std::vector<int>& parentEdge,
  const std::vector<int>& order, IntegerGridMap& result, std::string& error)
{
  const int n = topology.NumberOfVertices();
  const int numEdges = topology.NumberOfEdges();
  Eigen::MatrixXd value(n, 2);
  for (int c = 0; c < 2; ++c)
  {
    value.col(c) = TreeIntegral(topology, final.col(c), parentEdge, order);
  }
  result.Coordinates.assign(n, { 0, 0 });
  for (int v = 0; v < n; ++v)
  {
    for (int c = 0; c < 2; ++c)
    {
      const double x = value(v, c);
      if (result.ZeroIndex[v] >= 0)
      {
        const double r = std::round(x);
        if (std::abs(x - r) > 1e-6)
        {
          error = "the zero at vertex " + std::to_string(v) + " is not at an integer point after the correction (" +
            std::to_string(x) + ")";
          return false;
        }
        result.Coordinates[v][c] = static_cast<std::int64_t>(r) * IntegerGridMap::One;
      }
      else
      {
        std::int64_t q = std::llround(x * static_cast<double>(IntegerGridMap::One));
        if ((q & 1) == 0)
        {
          q += 1; // odd: never on an integer or half-integer line
        }
        result.Coordinates[v][c] = q;
      }
    }
  }
  result.EdgeJump.assign(numEdges, { 0, 0 });
  for (int e = 0; e < numEdges; ++e)
  {
    const auto& ev = topology.EdgeVertices(e);
    for (int c = 0; c < 2; ++c)
    {
      const double jump = final(e, c) - (value(ev[1], c) - value(ev[0], c));
      const double r = std::round(jump);
      if (std::abs(jump - r) > 1e-6)
      {
        error = "the grid map is not closed at edge " + std::to_string(ev[0]) + "-" + std::to_string(ev[1]);
        return false;
      }
      result.EdgeJump[e][c] = static_cast<int>(r);
    }
  }
  return true;
}

// Exact closedness of the jumps, orientation of every chart and the total chart area (result.GridArea); counts
// the folded charts of the result and of the uncorrected forms `alpha`, and how far from a zero (`distance`) they
// lie.
bool CheckExactCharts(const MeshTopology& topology, const Eigen::MatrixXd& alpha, const std::vector<double>& distance,
  IntegerGridMap& result, std::string& error)
{
  __int128 twiceArea = 0;
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    int sum[2] = { 0, 0 };
    for (int c = 0; c < 3; ++c)
    {
      const int e = topology.FaceEdge(f, c);
      for (int k = 0; k < 2; ++k)
      {
        sum[k] += topology.FaceEdgeSign(f, c) * result.EdgeJump[e][k];
      }
    }
    if (sum[0] != 0 || sum[1] != 0)
    {
      error = "the integer jumps of the grid map do not close around face " + std::to_string(f);
      return false;
    }
    const auto chart = FaceChart(topology, result, f);
    const __int128 ax = chart[1][0] - chart[0][0], ay = chart[1][1] - chart[0][1];
    const __int128 bx = chart[2][0] - chart[0][0], by = chart[2][1] - chart[0][1];
    const __int128 cross = ax * by - ay * bx;
    twiceArea += cross;
    double raw = 0.0;
    {
      // Wedge of the uncorrected forms on the face: α_U(e01) α_V(e02) − α_V(e01) α_U(e02).
      const int e01 = topology.FaceEdge(f, 0), e20 = topology.FaceEdge(f, 2);
      const double s01 = topology.FaceEdgeSign(f, 0), s20 = topology.FaceEdgeSign(f, 2);
      const double u1 = s01 * alpha(e01, 0), v1 = s01 * alpha(e01, 1);
      const double u2 = -s20 * alpha(e20, 0), v2 = -s20 * alpha(e20, 1);
      raw = u1 * v2 - v1 * u2;
    }
    if (raw <= 0.0)
    {
      ++result.RawInvertedFaces;
    }
    if (cross <= 0 || raw <= 0.0)
    {
      if (cross <= 0)
      {
        ++result.InvertedFaces;
      }
      const int v = topology.GetFaces().Vertex(f, 0);
      result.InvertedZeroDistance = std::max(result.InvertedZeroDistance, distance[v]);
    }
  }
  const __int128 unit = static_cast<__int128>(IntegerGridMap::One) * IntegerGridMap::One;
  // The exact area is an integer up to the odd-value shifts of the vertices (≤ 2^-24 each): round.
  const long double area = static_cast<long double>(twiceArea) / static_cast<long double>(2 * unit);
  result.GridArea = std::llround(area);
  return true;
}

} // namespace

std::array<double, 2> GridScalesForQuadCount(double formArea, double targetQuads)
{
  const double n = std::sqrt(std::max(targetQuads, 1.0) / formArea);
  const double scaleV = std::max(1.0, std::round(n));
  return { std::max(targetQuads, 1.0) / (formArea * scaleV), scaleV };
}

double FormWedgeArea(const MeshTopology& topology, const Eigen::VectorXd& du, const Eigen::VectorXd& dv)
{
  Eigen::MatrixXd forms(du.size(), 2);
  forms.col(0) = du;
  forms.col(1) = dv;
  return WedgeMatrix(topology, forms)(0, 1);
}

std::array<std::array<std::int64_t, 2>, 3> FaceChart(const MeshTopology& topology, const IntegerGridMap& map, int f)
{
  std::array<std::array<std::int64_t, 2>, 3> chart;
  const FaceList& faces = topology.GetFaces();
  const int v0 = faces.Vertex(f, 0);
  chart[0] = map.Coordinates[v0];
  std::int64_t shift[2] = { 0, 0 };
  for (int c = 0; c < 2; ++c)
  {
    // Jump of the oriented edge corner c → c+1: dU(a→b) = U(b) − U(a) + J(a→b).
    const int e = topology.FaceEdge(f, c);
    const int sign = topology.FaceEdgeSign(f, c);
    for (int k = 0; k < 2; ++k)
    {
      shift[k] += sign * static_cast<std::int64_t>(map.EdgeJump[e][k]);
    }
    const int v = faces.Vertex(f, c + 1);
    for (int k = 0; k < 2; ++k)
    {
      chart[c + 1][k] = map.Coordinates[v][k] + shift[k] * IntegerGridMap::One;
    }
  }
  return chart;
}

bool ComputeIntegerGridMap(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::VectorXd& du,
  const Eigen::VectorXd& dv, const std::vector<Zero>& zeros, const IntegerGridMapOptions& options,
  IntegerGridMap& result, std::string& error)
{
  result = IntegerGridMap();
  if (!CheckGridMapInput(topology, du, dv, zeros, options, result, error))
  {
    return false;
  }
  const int n = topology.NumberOfVertices();
  const int numEdges = topology.NumberOfEdges();

  if (options.Budget)
  {
    options.Budget->Used += GridMapWorkBudget::GridMapWorkPerVertex * n;
  }
  const auto start = std::chrono::steady_clock::now();
  Eigen::MatrixXd alpha(numEdges, 2);
  alpha.col(0) = options.ScaleU * du;
  alpha.col(1) = options.ScaleV * dv;

  // 1. Integer periods on the generator loops, and the closed cochain that corrects the periods to them.
  gridmap::PeriodRounding periods;
  if (!gridmap::RoundPeriods(mesh, topology, alpha, options, result, periods, error))
  {
    return false;
  }
  const Eigen::MatrixXd& periodFix = periods.PeriodFix;

  // 2. Tree from the first zero (or vertex 0): zero offsets relative to zero 0, rounded.
  int root = zeros.empty() ? 0 : zeros[0].Vertex;
  while (!topology.IsVertexUsed(root))
  {
    ++root;
  }
  std::vector<int> parentEdge, order;
  SpanningTree(topology, root, parentEdge, order);
  const Eigen::MatrixXd corrected = alpha + periodFix;
  Eigen::MatrixXd tree(n, 2);
  for (int c = 0; c < 2; ++c)
  {
    tree.col(c) = TreeIntegral(topology, corrected.col(c), parentEdge, order);
  }
  gridmap::RoundZeroOffsets(tree, zeros, options.SeparateZeros, result);

  // 3. The harmonic correction, pinned on rigid disks around the zeros (or at the root without zeros). With the
  // caller's harmonic forms and no zeros the period correction is already harmonic and nothing is solved.
  gridmap::ZeroDisks disks;
  if (!gridmap::FindZeroDisks(topology, alpha, zeros, options.ZeroDiskRadius, result, disks, error))
  {
    return false;
  }
  gridmap::HarmonicCorrection harmonic;
  if (!gridmap::PinRigidDisks(topology, zeros, disks, periodFix, root, result, harmonic, error))
  {
    return false;
  }
  const bool balance = options.AreaBalance > 0.0; // needs the factorization even when no correction is solved
  const bool solve = !(periods.HarmonicBasis && zeros.empty());
  if (!gridmap::SolveHarmonicCorrection(mesh, topology, periodFix, balance || solve, solve, start, result, harmonic,
        error))
  {
    return false;
  }
  const auto solveStart = std::chrono::steady_clock::now();

  Eigen::MatrixXd correction = periodFix;
  for (int e = 0; e < numEdges; ++e)
  {
    const auto& ev = topology.EdgeVertices(e);
    correction.row(e) += harmonic.Phi.row(ev[1]) - harmonic.Phi.row(ev[0]);
  }
  Eigen::MatrixXd final = alpha + correction;
  // 4. The discrete conjugate is least accurate right at the zeros, where |ω| → 0, and the cotan weights of obtuse
  // triangles are negative (no maximum principle for the correction): a few charts may fold there. Re-embed
  // those neighbourhoods with positive weights, in the uniformizing coordinate of the zero when there is one.
  result.UntangledFaces = 0;
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    result.UntangledFaces += gridmap::ChartPositive(topology, final, f) ? 0 : 1;
  }
  // Without a shared budget the untangling gets its own: 40 solve unknowns per vertex and a floor for small meshes
  // (measured, the shared meshes and the tests use a few per vertex; a 41k-vertex genus-5 vase with 666 folded
  // faces ran 796 s without a bound).
  GridMapWorkBudget ownBudget;
  ownBudget.Limit = 40LL * n + 200000;
  GridMapWorkBudget& budget = options.Budget ? *options.Budget : ownBudget;
  const long long workBefore = budget.Used;
  const int folded =
    gridmap::UntangleFolds(topology, mesh.Points, result.ZeroIndex, zeros, budget, final, result.UntangledRegions);
  result.UntangleWork = budget.Used - workBefore;
  result.UntangleStopped = folded > 0 && budget.Exhausted();
  // 5. Area balancing, of a fold-free map only.
  if (balance && folded == 0 && harmonic.NumUnknowns > 0)
  {
    gridmap::BalanceAreas(mesh, topology, harmonic, options, final, result);
  }
  result.DU = final.col(0);
  result.DV = final.col(1);
  result.RelativeCorrection = RelativeCorrectionNorm(harmonic.Weights, alpha, final);

  // 6. Exact representation and its checks.
  if (!StoreExactly(topology, final, parentEdge, order, result, error) ||
    !CheckExactCharts(topology, alpha, disks.Distance, result, error))
  {
    return false;
  }
  result.SolveMs = MillisecondsSince(solveStart);
  return true;
}

} // namespace cm
