// The seamless map's least-squares fit, its greedy rounding and the local stiffening's measure
// (ConeGridMap.h step 2).
#include "ConeGridMapSteps.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>

namespace cm
{
namespace conegrid
{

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

namespace
{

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

} // namespace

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
    std::string unknownsError;
    std::vector<AffineElimination::Expression> open =
      IntegerUnknowns(group, elimination, reduced, taken, unknownsError);
    if (!unknownsError.empty())
    {
      error = unknownsError;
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

int MarkConeDisks(const MeshTopology& topology, const std::vector<int>& wedge, const Eigen::VectorXd& values,
  const std::vector<Cone>& cones, double radius, double factor, std::vector<double>& weight)
{
  const int numVertices = topology.NumberOfVertices(), numFaces = topology.NumberOfFaces();
  const FaceList& faces = topology.GetFaces();
  std::vector<double> length(topology.NumberOfEdges(), 0.0);
  for (int f = 0; f < numFaces; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = wedge[3 * f + c], b = wedge[3 * f + (c + 1) % 3];
      length[topology.FaceEdge(f, c)] =
        std::hypot(values[2 * b] - values[2 * a], values[2 * b + 1] - values[2 * a + 1]);
    }
  }
  std::vector<double> distance(numVertices, std::numeric_limits<double>::infinity());
  std::vector<std::pair<double, int>> heap;
  for (const Cone& cone : cones)
  {
    distance[cone.Vertex] = 0.0;
    heap.push_back({ 0.0, cone.Vertex });
  }
  std::make_heap(heap.begin(), heap.end(), std::greater<>());
  while (!heap.empty())
  {
    std::pop_heap(heap.begin(), heap.end(), std::greater<>());
    const auto [d, v] = heap.back();
    heap.pop_back();
    if (d > distance[v] || d > radius)
    {
      continue;
    }
    for (int i = 0; i < topology.VertexDegree(v); ++i)
    {
      const int e = topology.VertexEdge(v, i);
      const int w = topology.EdgeVertices(e)[0] == v ? topology.EdgeVertices(e)[1] : topology.EdgeVertices(e)[0];
      if (d + length[e] < distance[w])
      {
        distance[w] = d + length[e];
        heap.push_back({ distance[w], w });
        std::push_heap(heap.begin(), heap.end(), std::greater<>());
      }
    }
  }
  int marked = 0;
  for (int f = 0; f < numFaces; ++f)
  {
    bool inside = true;
    for (int c = 0; c < 3; ++c)
    {
      inside = inside && distance[faces.Vertex(f, c)] <= radius;
    }
    if (inside)
    {
      weight[f] *= factor;
      ++marked;
    }
  }
  return marked;
}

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

} // namespace conegrid
} // namespace cm
