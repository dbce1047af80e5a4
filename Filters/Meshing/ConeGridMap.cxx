#include "ConeGridMap.h"

#include "ConeGridMapSteps.h"
#include "SparseCholesky.h"
#include "Timing.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>

namespace cm
{

namespace
{

using namespace conegrid;
using i64 = std::int64_t;
using Point = std::array<i64, 2>;
constexpr i64 One = IntegerGridMap::One;
constexpr double Pi = 3.14159265358979323846;

// (x, y) rotated by r quarter turns counter-clockwise, as a 2×2 integer matrix.
Eigen::Matrix2d QuarterRotation(int r)
{
  Eigen::Matrix2d m;
  switch (r & 3)
  {
    case 0:
      m << 1, 0, 0, 1;
      break;
    case 1:
      m << 0, -1, 1, 0;
      break;
    case 2:
      m << -1, 0, 0, -1;
      break;
    default:
      m << 0, 1, -1, 0;
      break;
  }
  return m;
}

Point RotateFixed(const Point& p, int r)
{
  Point q = p;
  for (int k = 0; k < (r & 3); ++k)
  {
    q = { -q[1], q[0] };
  }
  return q;
}

// The cut: the edges not crossed by the dual tree, with every path that ends at a vertex that is not a cone
// removed (their matching is 0: the holonomy around such a vertex is 0 and every other edge there is uncut).
std::vector<char> CutGraph(const MeshTopology& topology, const CrossField& field, const std::vector<char>& isCone)
{
  const int numVertices = topology.NumberOfVertices(), numEdges = topology.NumberOfEdges();
  std::vector<char> cut(numEdges, 0);
  std::vector<int> degree(numVertices, 0);
  for (int e = 0; e < numEdges; ++e)
  {
    if (!field.TreeEdge[e])
    {
      cut[e] = 1;
      ++degree[topology.EdgeVertices(e)[0]];
      ++degree[topology.EdgeVertices(e)[1]];
    }
  }
  std::vector<int> leaves;
  for (int v = 0; v < numVertices; ++v)
  {
    if (degree[v] == 1 && !isCone[v])
    {
      leaves.push_back(v);
    }
  }
  while (!leaves.empty())
  {
    const int v = leaves.back();
    leaves.pop_back();
    if (degree[v] != 1)
    {
      continue;
    }
    for (int i = 0; i < topology.VertexDegree(v); ++i)
    {
      const int e = topology.VertexEdge(v, i);
      if (!cut[e])
      {
        continue;
      }
      cut[e] = 0;
      --degree[v];
      const int w = topology.EdgeVertices(e)[0] == v ? topology.EdgeVertices(e)[1] : topology.EdgeVertices(e)[0];
      if (--degree[w] == 1 && !isCone[w])
      {
        leaves.push_back(w);
      }
      break;
    }
  }
  return cut;
}

// Corners (3f + c) joined across uncut edges into wedges; returns the wedge of every corner.
std::vector<int> Wedges(const MeshTopology& topology, const std::vector<char>& cut, int& numWedges)
{
  const int numFaces = topology.NumberOfFaces();
  const FaceList& faces = topology.GetFaces();
  UnionFind sets(3 * numFaces);
  for (int f = 0; f < numFaces; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int e = topology.FaceEdge(f, c);
      const int g = topology.LeftFace(e) == f ? topology.RightFace(e) : topology.LeftFace(e);
      if (cut[e] || g < f)
      {
        continue;
      }
      for (int k = 0; k < 2; ++k)
      {
        const int v = faces.Vertex(f, (c + k) % 3);
        for (int cg = 0; cg < 3; ++cg)
        {
          if (faces.Vertex(g, cg) == v)
          {
            sets.Union(3 * f + (c + k) % 3, 3 * g + cg);
          }
        }
      }
    }
  }
  std::vector<int> wedge(3 * numFaces, -1), index(3 * numFaces, -1);
  numWedges = 0;
  for (int k = 0; k < 3 * numFaces; ++k)
  {
    const int root = sets.Find(k);
    if (index[root] < 0)
    {
      index[root] = numWedges++;
    }
    wedge[k] = index[root];
  }
  return wedge;
}

int CornerOf(const FaceList& faces, int f, int v)
{
  for (int c = 0; c < 3; ++c)
  {
    if (faces.Vertex(f, c) == v)
    {
      return c;
    }
  }
  return -1;
}

// The least-squares problem: per face A_f (|∇U − a_f|² + |∇V − b_f|²) over the wedge values (variable 2w + k).
struct FitProblem
{
  Eigen::SparseMatrix<double> Stiffness; // 2W × 2W
  Eigen::VectorXd Load;                  // 2W
  double TargetNorm = 0.0;               // Σ A_f |target|²
  std::vector<std::array<Eigen::Vector2d, 3>> Gradients; // ∇φ_c per face (face frame)
  std::vector<std::array<Eigen::Vector2d, 2>> Targets;   // target ∇U, ∇V per face
};

FitProblem BuildFit(const MeshTopology& topology, const std::vector<FaceFrame>& frames, const CrossField& field,
  double scale, const std::vector<int>& wedge, int numWedges, const std::vector<double>& weight)
{
  const int numFaces = topology.NumberOfFaces();
  const FaceList& faces = topology.GetFaces();
  FitProblem fit;
  fit.Gradients.resize(numFaces);
  fit.Targets.resize(numFaces);
  fit.Load = Eigen::VectorXd::Zero(2 * numWedges);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(18 * numFaces);
  for (int f = 0; f < numFaces; ++f)
  {
    const FaceFrame& fr = frames[f];
    for (int c = 0; c < 3; ++c)
    {
      const Eigen::Vector2d d = fr.Q[(c + 2) % 3] - fr.Q[(c + 1) % 3];
      fit.Gradients[f][c] = Eigen::Vector2d(-d.y(), d.x()) / (2.0 * fr.Area);
    }
    double u = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      u += field.LogScale[faces.Vertex(f, c)] / 3.0;
    }
    const double s = scale * std::exp(u), t = field.Theta[f];
    fit.Targets[f][0] = s * Eigen::Vector2d(std::cos(t), std::sin(t));
    fit.Targets[f][1] = s * Eigen::Vector2d(-std::sin(t), std::cos(t));
    fit.TargetNorm += 2.0 * fr.Area * s * s;
    for (int i = 0; i < 3; ++i)
    {
      const int wi = wedge[3 * f + i];
      for (int k = 0; k < 2; ++k)
      {
        fit.Load[2 * wi + k] += weight[f] * fr.Area * fit.Gradients[f][i].dot(fit.Targets[f][k]);
        for (int j = 0; j < 3; ++j)
        {
          entries.emplace_back(2 * wi + k, 2 * wedge[3 * f + j] + k,
            weight[f] * fr.Area * fit.Gradients[f][i].dot(fit.Gradients[f][j]));
        }
      }
    }
  }
  fit.Stiffness.resize(2 * numWedges, 2 * numWedges);
  fit.Stiffness.setFromTriplets(entries.begin(), entries.end());
  return fit;
}

// The fit in the variables left free by the transition constraints: z = M y + c for the wedge values, and
// H y = g with H = Mᵀ K M, factored once.
struct ReducedFit
{
  std::vector<int> Column; // per variable: its column if free, else -1
  int NumFree = 0;
  std::vector<AffineElimination::Expression> Expansion; // per variable, in the free variables
  SparseCholesky Cholesky;
  Eigen::VectorXd Y0; // the unconstrained minimizer
};

bool ReduceFit(const FitProblem& fit, AffineElimination& elimination, int numWedgeVariables, ReducedFit& reduced,
  std::string& error)
{
  const int numVariables = elimination.NumberOfVariables();
  reduced.Column.assign(numVariables, -1);
  reduced.NumFree = 0;
  for (int v = 0; v < numVariables; ++v)
  {
    if (elimination.IsFree(v))
    {
      reduced.Column[v] = reduced.NumFree++;
    }
  }
  reduced.Expansion.resize(numVariables);
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd constant = Eigen::VectorXd::Zero(numWedgeVariables);
  for (int v = 0; v < numVariables; ++v)
  {
    reduced.Expansion[v] = elimination.Expand(v);
    if (v < numWedgeVariables)
    {
      constant[v] = reduced.Expansion[v].Constant;
      for (const auto& t : reduced.Expansion[v].Terms)
      {
        entries.emplace_back(v, reduced.Column[t.Var], t.Coef);
      }
    }
  }
  Eigen::SparseMatrix<double> M(numWedgeVariables, reduced.NumFree);
  M.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SparseMatrix<double> H = M.transpose() * fit.Stiffness * M;
  const Eigen::VectorXd g = M.transpose() * (fit.Load - fit.Stiffness * constant);
  if (!reduced.Cholesky.Compute(H))
  {
    error = "the seamless map's least-squares system is singular";
    return false;
  }
  reduced.Y0 = reduced.Cholesky.Solve(g);
  return true;
}

double Evaluate(const ReducedFit& reduced, const AffineElimination::Expression& x, const Eigen::VectorXd& y)
{
  double value = x.Constant;
  for (const auto& t : x.Terms)
  {
    value += t.Coef * y[reduced.Column[t.Var]];
  }
  return value;
}

Eigen::VectorXd VariableValues(const ReducedFit& reduced, const Eigen::VectorXd& y)
{
  Eigen::VectorXd values(reduced.Expansion.size());
  for (size_t v = 0; v < reduced.Expansion.size(); ++v)
  {
    values[v] = Evaluate(reduced, reduced.Expansion[v], y);
  }
  return values;
}

double FitResidual(const MeshTopology& topology, const std::vector<FaceFrame>& frames, const FitProblem& fit,
  const std::vector<int>& wedge, const Eigen::VectorXd& values)
{
  double sum = 0.0;
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    for (int k = 0; k < 2; ++k)
    {
      Eigen::Vector2d grad = Eigen::Vector2d::Zero();
      for (int c = 0; c < 3; ++c)
      {
        grad += values[2 * wedge[3 * f + c] + k] * fit.Gradients[f][c];
      }
      sum += frames[f].Area * (grad - fit.Targets[f][k]).squaredNorm();
    }
  }
  return std::sqrt(sum / fit.TargetNorm);
}

// The integer unknowns of one group of integer quantities (the cones' coordinates, or the translations): the free
// integer variables their expansions are integer combinations of; a quantity that also depends on a real variable
// (or with a fractional coefficient) is itself an unknown, as its expression.
std::vector<AffineElimination::Expression> IntegerUnknowns(const std::vector<int>& quantities,
  const AffineElimination& elimination, const ReducedFit& reduced, std::vector<char>& taken, std::string& error)
{
  std::vector<AffineElimination::Expression> unknowns;
  std::map<std::vector<std::pair<int, long long>>, int> seen;
  for (int q : quantities)
  {
    const auto& x = reduced.Expansion[q];
    bool integral = std::abs(x.Constant - std::round(x.Constant)) < 1e-9;
    for (const auto& t : x.Terms)
    {
      integral = integral && elimination.PriorityOf(t.Var) > 0 && std::abs(t.Coef - std::round(t.Coef)) < 1e-9;
    }
    if (x.Terms.empty() && !integral)
    {
      error = "an integer quantity of the grid map is fixed at " + std::to_string(x.Constant);
      unknowns.clear();
      return unknowns;
    }
    if (integral)
    {
      for (const auto& t : x.Terms)
      {
        if (!taken[t.Var])
        {
          taken[t.Var] = 1;
          unknowns.push_back({ { { t.Var, 1.0 } }, 0.0 });
        }
      }
      continue;
    }
    std::vector<std::pair<int, long long>> key;
    for (const auto& t : x.Terms)
    {
      key.push_back({ t.Var, std::llround(t.Coef * 1e9) });
    }
    key.push_back({ -1, std::llround(x.Constant * 1e9) });
    if (seen.emplace(key, q).second)
    {
      unknowns.push_back(x);
    }
  }
  return unknowns;
}

// Greedy rounding (Bommes et al. 2009) of the integer unknowns, one at a time, the closest to an integer first:
// each becomes a constraint a·y = n of the fit, whose minimizer is y = y0 − W μ with W = H⁻¹ Cᵀ (one solve per
// constraint with the single factorization) and (C W) μ = C y0 − n. An unknown that the constraints before it
// already determine is not constrained again: it must be an integer, or no grid map with these cones exists.
// `groups` of integer quantities are rounded in order (the cones, then the translations); `rounded` gets each
// constrained unknown with its integer.
bool RoundGreedily(const std::vector<std::vector<int>>& groups, const AffineElimination& elimination,
  ReducedFit& reduced, Eigen::VectorXd& y, std::vector<std::pair<AffineElimination::Expression, double>>& rounded,
  ConeGridMap& result, std::string& error)
{
  using SparseRow = std::vector<std::pair<int, double>>; // (column, coefficient)
  auto dot = [](const SparseRow& row, const Eigen::VectorXd& x) {
    double sum = 0.0;
    for (const auto& [c, a] : row)
    {
      sum += a * x[c];
    }
    return sum;
  };
  std::vector<SparseRow> rows;           // C
  std::vector<Eigen::VectorXd> columns;  // W = H⁻¹ Cᵀ
  Eigen::MatrixXd S(0, 0);               // C W, grown by one row and column per constraint
  std::vector<double> residual;          // C y0 − n
  std::vector<char> taken(reduced.Expansion.size(), 0);
  y = reduced.Y0;
  for (const std::vector<int>& group : groups)
  {
    std::vector<AffineElimination::Expression> open = IntegerUnknowns(group, elimination, reduced, taken, error);
    if (!error.empty())
    {
      return false;
    }
    while (!open.empty())
    {
      size_t best = 0;
      double bestDistance = 2.0;
      for (size_t i = 0; i < open.size(); ++i)
      {
        const double value = Evaluate(reduced, open[i], y);
        const double distance = std::abs(value - std::round(value));
        if (distance < bestDistance)
        {
          bestDistance = distance;
          best = i;
        }
      }
      const AffineElimination::Expression x = open[best];
      open.erase(open.begin() + static_cast<long>(best));
      const double value = Evaluate(reduced, x, y);
      SparseRow row;
      Eigen::VectorXd dense = Eigen::VectorXd::Zero(reduced.NumFree);
      for (const auto& t : x.Terms)
      {
        row.push_back({ reduced.Column[t.Var], t.Coef });
        dense[reduced.Column[t.Var]] += t.Coef;
      }
      const Eigen::VectorXd w = reduced.Cholesky.Solve(dense);
      ++result.Solves;
      // The part of the unknown's variance the constraints so far do not explain.
      const int k = static_cast<int>(rows.size());
      Eigen::VectorXd Cw(k);
      for (int i = 0; i < k; ++i)
      {
        Cw[i] = dot(rows[i], w);
      }
      const double total = dot(row, w);
      const double unexplained = k > 0 ? total - Cw.dot(S.ldlt().solve(Cw)) : total;
      if (unexplained <= 1e-9 * total)
      {
        if (bestDistance > 1e-6)
        {
          error = "the cones and the topology fix a translation of the grid map at the non-integer " +
            std::to_string(value) + ": no quad mesh has these cones";
          return false;
        }
        continue;
      }
      result.MaxRoundingShift = std::max(result.MaxRoundingShift, bestDistance);
      rounded.push_back({ x, std::round(value) });
      S.conservativeResize(k + 1, k + 1);
      S.block(0, k, k, 1) = Cw;
      S.block(k, 0, 1, k) = Cw.transpose();
      S(k, k) = total;
      residual.push_back(dot(row, reduced.Y0) - (std::round(value) - x.Constant));
      rows.push_back(std::move(row));
      columns.push_back(w);
      const Eigen::VectorXd mu =
        S.ldlt().solve(Eigen::Map<const Eigen::VectorXd>(residual.data(), static_cast<Eigen::Index>(residual.size())));
      y = reduced.Y0;
      for (int j = 0; j <= k; ++j)
      {
        y -= mu[j] * columns[j];
      }
    }
  }
  return true;
}

// Fixed-point charts: per vertex, its corners counter-clockwise; the first gets its wedge's value
// (exact at a cone, odd fixed point elsewhere), the others follow by the exact transitions. Checks that the walk
// closes.
bool BuildCharts(const MeshTopology& topology, const std::vector<int>& wedge, const Eigen::VectorXd& values,
  const std::vector<char>& isCone, ConeGridMap& result, std::string& error)
{
  const int numFaces = topology.NumberOfFaces(), numVertices = topology.NumberOfVertices();
  const FaceList& faces = topology.GetFaces();
  GridAtlas& atlas = result.Atlas;
  atlas.Charts.assign(numFaces, {});
  std::vector<int> vertexCorner(numVertices, -1);
  for (int k = 0; k < 3 * numFaces; ++k)
  {
    const int v = faces.Vertex(k / 3, k % 3);
    if (vertexCorner[v] < 0)
    {
      vertexCorner[v] = k;
    }
  }
  auto fixedPoint = [&](double x, bool exact) {
    if (exact)
    {
      return static_cast<i64>(std::llround(x)) * One;
    }
    i64 q = static_cast<i64>(std::llround(x * static_cast<double>(One)));
    if ((q & 1) == 0)
    {
      q += (x * static_cast<double>(One) >= static_cast<double>(q)) ? 1 : -1;
    }
    return q;
  };
  for (int v = 0; v < numVertices; ++v)
  {
    if (vertexCorner[v] < 0)
    {
      continue;
    }
    const int f0 = vertexCorner[v] / 3;
    const int w0 = wedge[vertexCorner[v]];
    Point p{ fixedPoint(values[2 * w0], isCone[v]), fixedPoint(values[2 * w0 + 1], isCone[v]) };
    int f = f0;
    for (int guard = 0; guard <= topology.VertexDegree(v); ++guard)
    {
      const int c = CornerOf(faces, f, v);
      atlas.Charts[f][c] = p;
      // Next face counter-clockwise around v: across the edge of corner c + 2 → c.
      const int e = topology.FaceEdge(f, (c + 2) % 3);
      const int g = topology.LeftFace(e) == f ? topology.RightFace(e) : topology.LeftFace(e);
      const GridTransition& T = atlas.Across[f][(c + 2) % 3];
      const Point r = RotateFixed(p, T.Rotation);
      p = { r[0] + T.Translation[0], r[1] + T.Translation[1] };
      f = g;
      if (f == f0)
      {
        break;
      }
    }
    if (f != f0 || p != atlas.Charts[f0][CornerOf(faces, f0, v)])
    {
      error = "the transitions around vertex " + std::to_string(v) + " do not close";
      return false;
    }
  }
  result.InvertedFaces = 0;
  result.GridArea = 0.0;
  for (int f = 0; f < numFaces; ++f)
  {
    const auto& c = atlas.Charts[f];
    const __int128 cross = static_cast<__int128>(c[1][0] - c[0][0]) * (c[2][1] - c[0][1]) -
      static_cast<__int128>(c[1][1] - c[0][1]) * (c[2][0] - c[0][0]);
    if (cross <= 0)
    {
      ++result.InvertedFaces;
    }
    result.GridArea += 0.5 * static_cast<double>(cross) / (static_cast<double>(One) * static_cast<double>(One));
  }
  return true;
}

// The faces the map folds (its chart not positively oriented) and per face the distortion |J − target| / |target|,
// J the map's Jacobian in the face frame (at least 4 on a folded face).
int FoldsAndDistortion(const MeshTopology& topology, const FitProblem& fit, const std::vector<int>& wedge,
  const Eigen::VectorXd& values, std::vector<double>& distortion)
{
  int folded = 0;
  distortion.assign(topology.NumberOfFaces(), 0.0);
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    Eigen::Matrix2d J = Eigen::Matrix2d::Zero(), T;
    for (int k = 0; k < 2; ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        J.row(k) += values[2 * wedge[3 * f + c] + k] * fit.Gradients[f][c].transpose();
      }
      T.row(k) = fit.Targets[f][k].transpose();
    }
    distortion[f] = (J - T).norm() / T.norm();
    if (J.determinant() <= 0.0)
    {
      ++folded;
      distortion[f] = std::max(distortion[f], 4.0); // the largest weight step
    }
  }
  return folded;
}

} // namespace

bool ComputeConeGridMap(const SurfaceMesh& mesh, const MeshTopology& topology, const std::vector<Cone>& cones,
  const ConeGridMapOptions& options, ConeGridMap& result, std::string& error)
{
  const auto start = std::chrono::steady_clock::now();
  result = ConeGridMap();
  const int numVertices = topology.NumberOfVertices(), numEdges = topology.NumberOfEdges();
  const int numFaces = topology.NumberOfFaces();
  const FaceList& faces = topology.GetFaces();
  if (numFaces == 0 || topology.NumberOfComponents() != 1 || !topology.BoundaryLoops().empty())
  {
    error = "the cone grid map needs a closed, connected surface";
    return false;
  }
  if (!(options.TargetQuadCount >= 1.0))
  {
    error = "TargetQuadCount must be at least 1";
    return false;
  }
  Eigen::VectorXd kappa = Eigen::VectorXd::Zero(numVertices);
  std::vector<char> isCone(numVertices, 0);
  result.Atlas.SingularIndex.assign(numVertices, -1);
  int index = 0;
  for (const Cone& cone : cones)
  {
    if (cone.Vertex < 0 || cone.Vertex >= numVertices || !topology.IsVertexUsed(cone.Vertex) || cone.Valence < 1)
    {
      error = "invalid cone (vertex " + std::to_string(cone.Vertex) + ", valence " +
        std::to_string(cone.Valence) + ")";
      return false;
    }
    if (isCone[cone.Vertex])
    {
      error = "vertex " + std::to_string(cone.Vertex) + " has two cones";
      return false;
    }
    if (cone.Valence == 4)
    {
      continue;
    }
    isCone[cone.Vertex] = 1;
    kappa[cone.Vertex] = (4 - cone.Valence) * Pi / 2.0;
    result.Atlas.SingularIndex[cone.Vertex] = index++;
    result.Cones.push_back(cone);
  }
  result.Atlas.NumberOfSingular = index;
  int divisor = 0;
  for (const Cone& cone : result.Cones)
  {
    divisor += 4 - cone.Valence;
  }
  if (divisor != 4 * topology.EulerCharacteristic())
  {
    error = "the cones violate Gauss-Bonnet: sum of (4 - valence) is " + std::to_string(divisor) + ", 4 chi is " +
      std::to_string(4 * topology.EulerCharacteristic());
    return false;
  }

  // 1. Cross field and conformal factor.
  const std::vector<FaceFrame> frames = FaceFrames(mesh, topology);
  CrossField field;
  if (!ComputeCrossField(mesh, topology, frames, kappa, field, error))
  {
    return false;
  }
  double area = 0.0, flatArea = 0.0;
  for (int f = 0; f < numFaces; ++f)
  {
    double u = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      u += field.LogScale[faces.Vertex(f, c)] / 3.0;
    }
    area += frames[f].Area;
    flatArea += frames[f].Area * std::exp(2.0 * u);
  }
  // Normalize u so that the flat area is the surface's.
  field.LogScale.array() -= 0.5 * std::log(flatArea / area);
  result.LogScale = field.LogScale;
  result.FrameAngle = field.Theta;
  result.Matching = field.Matching;
  result.VertexHolonomyError = field.VertexHolonomyError;
  result.MaxFrameMismatch = field.MaxFrameMismatch;
  result.Scale = std::sqrt(options.TargetQuadCount / area);

  // 2. Cut graph, wedges, transitions.
  const std::vector<char> cut = CutGraph(topology, field, isCone);
  for (int e = 0; e < numEdges; ++e)
  {
    if (!cut[e] && (field.Matching[e] & 3) != 0)
    {
      error = "the cross field has a quarter-turn matching off the cut graph at edge (" +
        std::to_string(topology.EdgeVertices(e)[0]) + ", " + std::to_string(topology.EdgeVertices(e)[1]) +
        "): its holonomy does not match the cones";
      return false;
    }
    result.CutEdges += cut[e];
  }
  const std::vector<int> wedge = Wedges(topology, cut, result.Wedges);
  const int numWedgeVariables = 2 * result.Wedges;
  std::vector<int> cutIndex(numEdges, -1);
  int numCut = 0;
  for (int e = 0; e < numEdges; ++e)
  {
    if (cut[e])
    {
      cutIndex[e] = numCut++;
    }
  }
  // Priorities: wedges of ordinary vertices are eliminated first, then translations, then cone wedges.
  std::vector<int> priority(numWedgeVariables + 2 * numCut, 1);
  for (int k = 0; k < 3 * numFaces; ++k)
  {
    const int w = wedge[k];
    priority[2 * w] = priority[2 * w + 1] = isCone[faces.Vertex(k / 3, k % 3)] ? 2 : 0;
  }
  AffineElimination elimination(priority);
  for (int e = 0; e < numEdges; ++e)
  {
    if (!cut[e])
    {
      continue;
    }
    const int left = topology.LeftFace(e), right = topology.RightFace(e);
    const Eigen::Matrix2d R = QuarterRotation(field.Matching[e]);
    const int t = numWedgeVariables + 2 * cutIndex[e];
    for (int k = 0; k < 2; ++k)
    {
      const int v = topology.EdgeVertices(e)[k];
      const int wl = wedge[3 * left + CornerOf(faces, left, v)];
      const int wr = wedge[3 * right + CornerOf(faces, right, v)];
      for (int row = 0; row < 2; ++row)
      {
        // P_right = R P_left + t.
        std::vector<AffineElimination::Term> terms{ { 2 * wr + row, 1.0 }, { t + row, -1.0 } };
        for (int col = 0; col < 2; ++col)
        {
          if (R(row, col) != 0.0)
          {
            terms.push_back({ 2 * wl + col, -R(row, col) });
          }
        }
        if (!elimination.Add(terms, 0.0))
        {
          error = "inconsistent transition constraints";
          return false;
        }
      }
    }
  }
  // Pin the first cone's wedge (or vertex 0's) at the origin.
  {
    const int v = result.Cones.empty() ? faces.Vertex(0, 0) : result.Cones[0].Vertex;
    int k = 0;
    while (faces.Vertex(k / 3, k % 3) != v)
    {
      ++k;
    }
    elimination.Add({ { 2 * wedge[k], 1.0 } }, 0.0);
    elimination.Add({ { 2 * wedge[k] + 1, 1.0 } }, 0.0);
  }

  // 3. Fit, then round the cones and the translations.
  std::vector<double> weight(numFaces, 1.0);
  FitProblem fit = BuildFit(topology, frames, field, result.Scale, wedge, result.Wedges, weight);
  ReducedFit reduced;
  if (!ReduceFit(fit, elimination, numWedgeVariables, reduced, error))
  {
    return false;
  }
  result.Solves = 1;
  result.FitResidual = FitResidual(topology, frames, fit, wedge, VariableValues(reduced, reduced.Y0));
  std::vector<int> coneVariables, translationVariables;
  for (int k = 0; k < 3 * numFaces; ++k)
  {
    if (isCone[faces.Vertex(k / 3, k % 3)])
    {
      coneVariables.push_back(2 * wedge[k]);
      coneVariables.push_back(2 * wedge[k] + 1);
    }
  }
  std::sort(coneVariables.begin(), coneVariables.end());
  coneVariables.erase(std::unique(coneVariables.begin(), coneVariables.end()), coneVariables.end());
  for (int i = 0; i < 2 * numCut; ++i)
  {
    translationVariables.push_back(numWedgeVariables + i);
  }
  Eigen::VectorXd y;
  std::vector<std::pair<AffineElimination::Expression, double>> rounded;
  if (!RoundGreedily({ coneVariables, translationVariables }, elimination, reduced, y, rounded, result, error))
  {
    return false;
  }
  Eigen::VectorXd values = VariableValues(reduced, y);
  result.RoundedFitResidual = FitResidual(topology, frames, fit, wedge, values);
  // Local stiffening (Bommes et al. 2009): with the integers fixed, every face's weight is multiplied by
  // 1 + its distortion (at most 5, the factor of a folded face) and the fit is solved again, while it folds.
  std::vector<double> distortion;
  result.FoldedBeforeStiffening = FoldsAndDistortion(topology, fit, wedge, values, distortion);
  if (result.FoldedBeforeStiffening > 0)
  {
    for (const auto& [x, n] : rounded)
    {
      std::vector<AffineElimination::Term> terms = x.Terms;
      elimination.Add(terms, n - x.Constant);
    }
    for (int iteration = 0; iteration < options.StiffeningIterations; ++iteration)
    {
      for (int f = 0; f < numFaces; ++f)
      {
        weight[f] *= 1.0 + std::min(distortion[f], 4.0);
      }
      fit = BuildFit(topology, frames, field, result.Scale, wedge, result.Wedges, weight);
      ReducedFit stiff;
      if (!ReduceFit(fit, elimination, numWedgeVariables, stiff, error))
      {
        return false;
      }
      ++result.Solves;
      ++result.StiffeningIterations;
      values = VariableValues(stiff, stiff.Y0);
      if (FoldsAndDistortion(topology, fit, wedge, values, distortion) == 0)
      {
        break;
      }
    }
  }
  for (int v : translationVariables)
  {
    if (std::abs(values[v] - std::round(values[v])) > 1e-6)
    {
      error = "a translation of the seamless map is not an integer after the rounding (" +
        std::to_string(values[v]) + ")";
      return false;
    }
  }

  // 4. The atlas: transitions per face side, then the fixed-point charts.
  result.Atlas.Across.assign(numFaces, {});
  for (int f = 0; f < numFaces; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int e = topology.FaceEdge(f, c);
      if (!cut[e])
      {
        continue;
      }
      const int r = field.Matching[e] & 3;
      const int tv = numWedgeVariables + 2 * cutIndex[e];
      const Point t{ static_cast<i64>(std::llround(values[tv])) * One,
        static_cast<i64>(std::llround(values[tv + 1])) * One };
      GridTransition& T = result.Atlas.Across[f][c];
      if (topology.LeftFace(e) == f)
      {
        T.Rotation = r;
        T.Translation = t;
      }
      else
      {
        // Inverse of p ↦ R^r p + t: p ↦ R^{−r} p − R^{−r} t.
        T.Rotation = (4 - r) & 3;
        const Point back = RotateFixed(t, T.Rotation);
        T.Translation = { -back[0], -back[1] };
      }
    }
  }
  if (!BuildCharts(topology, wedge, values, isCone, result, error))
  {
    return false;
  }
  result.Ms = MillisecondsSince(start);
  return true;
}

} // namespace cm
