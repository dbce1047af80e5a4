#include "ConeMetric.h"

#include "ConeMetricSteps.h"
#include "SparseCholesky.h"
#include "Timing.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <sstream>

namespace cm
{

std::array<double, 3> TriangleAngles(double a, double b, double c)
{
  // Half-angle formulas, tan(α/2) = √((s − b)(s − c) / (s (s − a))): accurate for needles and caps alike.
  const double s = 0.5 * (a + b + c), sa = s - a, sb = s - b, sc = s - c;
  if (!(sa > 0.0))
  {
    return { M_PI, 0.0, 0.0 };
  }
  if (!(sb > 0.0))
  {
    return { 0.0, M_PI, 0.0 };
  }
  if (!(sc > 0.0))
  {
    return { 0.0, 0.0, M_PI };
  }
  return { 2.0 * std::atan(std::sqrt(sb * sc / (s * sa))), 2.0 * std::atan(std::sqrt(sa * sc / (s * sb))),
    2.0 * std::atan(std::sqrt(sa * sb / (s * sc))) };
}

double FlatLength(const IntrinsicTriangulation& triangulation, const Eigen::VectorXd& u, int e)
{
  const auto ends = triangulation.EdgeVertices(e);
  return triangulation.Length(e) * std::exp(0.5 * (u[ends[0]] + u[ends[1]]));
}

namespace
{

constexpr double DelaunayTolerance = 1e-12;

// The flat length of every edge for u (one exponential per vertex, not per lookup).
Eigen::VectorXd FlatLengths(const IntrinsicTriangulation& triangulation, const Eigen::VectorXd& u)
{
  const Eigen::VectorXd scale = (0.5 * u.array()).exp();
  Eigen::VectorXd lengths(triangulation.NumberOfEdges());
  for (int e = 0; e < triangulation.NumberOfEdges(); ++e)
  {
    const auto ends = triangulation.EdgeVertices(e);
    lengths[e] = triangulation.Length(e) * scale[ends[0]] * scale[ends[1]];
  }
  return lengths;
}

// cos α + cos β of the angles opposite interior edge e for these flat lengths, by the law of cosines (also past
// the triangle inequality, where it is Springborn's Delaunay criterion in Penner coordinates).
double OppositeCosines(const IntrinsicTriangulation& triangulation, const Eigen::VectorXd& lengths, int e)
{
  double cosines = 0.0;
  const double a = lengths[e];
  for (int side = 0; side < 2; ++side)
  {
    const int n = triangulation.Next(2 * e + side), p = triangulation.Next(n);
    const double b = lengths[IntrinsicTriangulation::Edge(n)], c = lengths[IntrinsicTriangulation::Edge(p)];
    cosines += (b * b + c * c - a * a) / (2.0 * b * c);
  }
  return cosines;
}

// Ptolemy flips until every interior edge is Delaunay for the metric scaled by u. Returns the number of flips, or
// -1 when the bound was reached.
long long MakeDelaunay(IntrinsicTriangulation& triangulation, const Eigen::VectorXd& u)
{
  Eigen::VectorXd lengths = FlatLengths(triangulation, u);
  const int numEdges = triangulation.NumberOfEdges();
  const long long maxFlips = 50LL * numEdges + 1000;
  std::deque<int> queue;
  std::vector<char> queued(numEdges, 0);
  for (int e = 0; e < numEdges; ++e)
  {
    if (!triangulation.IsBoundaryEdge(e))
    {
      queue.push_back(e);
      queued[e] = 1;
    }
  }
  long long flips = 0;
  while (!queue.empty())
  {
    const int e = queue.front();
    queue.pop_front();
    queued[e] = 0;
    if (!(OppositeCosines(triangulation, lengths, e) < -DelaunayTolerance) || !triangulation.PtolemyFlip(e))
    {
      continue;
    }
    lengths[e] = FlatLength(triangulation, u, e);
    if (++flips > maxFlips)
    {
      return -1;
    }
    for (int side : { 2 * e, 2 * e + 1 })
    {
      const int n = triangulation.Next(side);
      for (int h : { n, triangulation.Next(n) })
      {
        const int edge = IntrinsicTriangulation::Edge(h);
        if (!queued[edge] && !triangulation.IsBoundaryEdge(edge))
        {
          queue.push_back(edge);
          queued[edge] = 1;
        }
      }
    }
  }
  return flips;
}

// Angle sum at every vertex and the cotan weights ½ (cot α + cot β) of the metric scaled by u (a triangle past
// the triangle inequality adds its extended angles and no weight: the energy is affine there).
void AngleSums(const IntrinsicTriangulation& triangulation, const Eigen::VectorXd& u, Eigen::VectorXd& sums,
  Eigen::VectorXd* weights)
{
  sums.setZero(triangulation.NumberOfVertices());
  if (weights)
  {
    weights->setZero(triangulation.NumberOfEdges());
  }
  const Eigen::VectorXd lengths = FlatLengths(triangulation, u);
  for (int f = 0; f < triangulation.NumberOfFaces(); ++f)
  {
    const int h0 = triangulation.FaceHalfedge(f), h1 = triangulation.Next(h0), h2 = triangulation.Next(h1);
    const std::array<int, 3> h{ h0, h1, h2 };
    std::array<double, 3> l;
    for (int i = 0; i < 3; ++i)
    {
      l[i] = lengths[IntrinsicTriangulation::Edge(h[i])];
    }
    const std::array<double, 3> angle = TriangleAngles(l[0], l[1], l[2]);
    const double s = 0.5 * (l[0] + l[1] + l[2]);
    const double area2 = s * (s - l[0]) * (s - l[1]) * (s - l[2]);
    for (int i = 0; i < 3; ++i)
    {
      // The corner opposite halfedge h_i is the tail of the halfedge before it.
      sums[triangulation.Tail(h[(i + 2) % 3])] += angle[i];
      if (weights && area2 > 0.0)
      {
        const double b = l[(i + 1) % 3], c = l[(i + 2) % 3];
        (*weights)[IntrinsicTriangulation::Edge(h[i])] += 0.5 * (b * b + c * c - l[i] * l[i]) / (4.0 * std::sqrt(area2));
      }
    }
  }
}

bool ValidateDivisor(const MeshTopology& topology, const std::vector<Cone>& cones, ConeMetric& result,
  std::string& error)
{
  const int n = topology.NumberOfVertices();
  std::vector<char> onBoundary(n, 0);
  for (const auto& loop : topology.BoundaryLoops())
  {
    for (int v : loop)
    {
      onBoundary[v] = 1;
    }
  }
  result.Valence.assign(n, 4);
  for (int v = 0; v < n; ++v)
  {
    result.Valence[v] = onBoundary[v] ? 2 : 4;
  }
  std::vector<char> listed(n, 0);
  for (const Cone& cone : cones)
  {
    if (cone.Vertex < 0 || cone.Vertex >= n || !topology.IsVertexUsed(cone.Vertex))
    {
      error = "cone at vertex " + std::to_string(cone.Vertex) + ": not a vertex of the surface (it has " +
        std::to_string(n) + " points)";
      return false;
    }
    if (listed[cone.Vertex]++)
    {
      error = "vertex " + std::to_string(cone.Vertex) + " is listed twice in the cone divisor";
      return false;
    }
    if (cone.Valence < 1)
    {
      error = "cone at vertex " + std::to_string(cone.Vertex) + " has valence " + std::to_string(cone.Valence) +
        ": a cone angle k·π/2 needs k ≥ 1";
      return false;
    }
    result.Valence[cone.Vertex] = cone.Valence;
  }
  result.DivisorIndex = 0;
  for (int v = 0; v < n; ++v)
  {
    if (topology.IsVertexUsed(v))
    {
      result.DivisorIndex += (onBoundary[v] ? 2 : 4) - result.Valence[v];
    }
  }
  result.FourChi = 4 * topology.EulerCharacteristic();
  if (result.DivisorIndex != result.FourChi)
  {
    std::ostringstream message;
    message << "the cone divisor violates Gauss–Bonnet: Σ(4 − k) inside + Σ(2 − k) on the boundary is "
            << result.DivisorIndex << ", but a quad mesh of this surface (χ = " << topology.EulerCharacteristic()
            << ") needs 4χ = " << result.FourChi;
    error = message.str();
    return false;
  }
  return true;
}

// Solves hessian · step = rhs to the relative residual `tolerance`: first by conjugate gradients preconditioned
// with the workspace's factor of an earlier Hessian (a few iterations when the metric moved little), else by
// factoring this Hessian, which then becomes the workspace's factor. False when the factorization fails.
bool NewtonStep(const Eigen::SparseMatrix<double>& hessian, const Eigen::VectorXd& rhs, double tolerance,
  NewtonWorkspace& workspace, Eigen::VectorXd& step)
{
  constexpr int maxIterations = 8; // 8 preconditioned solves cost about one factorization of these Laplacians
  const double target = tolerance * rhs.norm();
  if (workspace.FactorSize == hessian.rows() && workspace.Factor.ok())
  {
    step = Eigen::VectorXd::Zero(rhs.size());
    Eigen::VectorXd residual = rhs;
    Eigen::VectorXd z = workspace.Factor.Solve(residual);
    Eigen::VectorXd direction = z;
    double rz = residual.dot(z);
    for (int i = 0; i < maxIterations && rz > 0.0; ++i)
    {
      ++workspace.ConjugateGradientIterations;
      const Eigen::VectorXd image = hessian.selfadjointView<Eigen::Lower>() * direction;
      const double curvature = direction.dot(image);
      if (!(curvature > 0.0))
      {
        break;
      }
      const double alpha = rz / curvature;
      step += alpha * direction;
      residual -= alpha * image;
      if (residual.norm() <= target)
      {
        return true;
      }
      z = workspace.Factor.Solve(residual);
      const double next = residual.dot(z);
      direction = z + (next / rz) * direction;
      rz = next;
    }
  }
  ++workspace.Factorizations;
  if (!workspace.Factor.Compute(hessian))
  {
    workspace.FactorSize = 0;
    return false;
  }
  workspace.FactorSize = hessian.rows();
  step = workspace.Factor.Solve(rhs);
  return true;
}

} // namespace

// Newton's method with a line search on the directional derivative of the convex energy, g(u + tδ)·δ (it
// increases with t): the first t = 1, ½, ¼, ... where it is ≤ 0 decreases the energy by at least half of what
// the exact line search would; the full step is also accepted when it shrinks the gradient (quadratic
// convergence near the solution).
bool SolveConformalFactor(IntrinsicTriangulation& triangulation, const Eigen::VectorXd& theta,
  const ConeMetricOptions& options, ConeMetric& result, std::string& error, NewtonWorkspace* workspace)
{
  NewtonWorkspace local;
  NewtonWorkspace& shared = workspace ? *workspace : local;
  const int n = triangulation.NumberOfVertices();
  Eigen::VectorXd u = result.U.size() == n ? result.U : Eigen::VectorXd::Zero(n);
  Eigen::VectorXd sums, weights, trial;
  // u is fixed at one vertex (the energy is invariant under u + const; the area is normalised afterwards), and
  // points used by no face are not unknowns.
  std::vector<int> unknown(n, -1);
  for (int h = 0; h < 2 * triangulation.NumberOfEdges(); ++h)
  {
    unknown[triangulation.Tail(h)] = 0;
  }
  int numUnknowns = 0;
  bool pinned = false;
  for (int v = 0; v < n; ++v)
  {
    if (unknown[v] == 0)
    {
      unknown[v] = pinned ? numUnknowns++ : -1;
      pinned = true;
    }
  }
  const auto gather = [&](const Eigen::VectorXd& full) {
    Eigen::VectorXd reduced(numUnknowns);
    for (int v = 0; v < n; ++v)
    {
      if (unknown[v] >= 0)
      {
        reduced[unknown[v]] = full[v];
      }
    }
    return reduced;
  };
  // Whether the accepted line-search trial left u Delaunay with its angle sums and weights computed.
  bool evaluated = false;
  for (result.Iterations = 0;; ++result.Iterations)
  {
    if (!evaluated)
    {
      const long long flips = MakeDelaunay(triangulation, u);
      if (flips < 0)
      {
        error = "the cone metric did not become Delaunay within the flip bound (iteration " +
          std::to_string(result.Iterations) + ")";
        return false;
      }
      result.Flips += flips;
      AngleSums(triangulation, u, sums, &weights);
    }
    evaluated = false;
    const Eigen::VectorXd gradient = theta - sums;
    result.CurvatureError = gradient.cwiseAbs().maxCoeff();
    if (result.CurvatureError <= options.Tolerance)
    {
      result.Converged = true;
      break;
    }
    if (result.Iterations >= options.MaxIterations)
    {
      break;
    }
    Eigen::VectorXd reducedStep;
    if (!NewtonStep(triangulation.ReducedLaplacian(weights, unknown, numUnknowns), -gather(gradient),
          std::min(1e-2, result.CurvatureError), shared, reducedStep))
    {
      error = "the cone metric's Hessian (cotan Laplacian) could not be factored at iteration " +
        std::to_string(result.Iterations);
      return false;
    }
    Eigen::VectorXd step = Eigen::VectorXd::Zero(n);
    for (int v = 0; v < n; ++v)
    {
      step[v] = unknown[v] >= 0 ? reducedStep[unknown[v]] : 0.0;
    }
    if (!(gradient.dot(step) < 0.0) || !step.allFinite())
    {
      break; // no descent left at this precision
    }
    double t = 1.0;
    for (int halving = 0; halving < 60; ++halving, t *= 0.5)
    {
      trial = u + t * step;
      const long long trialFlips = MakeDelaunay(triangulation, trial);
      result.Flips += std::max(0LL, trialFlips);
      AngleSums(triangulation, trial, sums, &weights); // the Hessian is built: its weights are free to reuse
      const Eigen::VectorXd trialGradient = theta - sums;
      // The full step is also taken when it shrinks the gradient: at the Newton step the directional derivative
      // is only zero to second order and may be slightly positive, and halving it there would make the
      // convergence linear.
      if (trialFlips >= 0 &&
        (trialGradient.dot(step) <= 0.0 || (t == 1.0 && trialGradient.norm() < (1.0 - 1e-4) * gradient.norm())))
      {
        evaluated = true;
        break;
      }
    }
    u = trial;
  }
  result.U = u;
  if (!result.Converged)
  {
    std::ostringstream message;
    message << "Newton's method for the cone metric stopped after " << result.Iterations
            << " iterations with an angle error of " << result.CurvatureError << " rad (tolerance "
            << options.Tolerance << ")";
    error = message.str();
    return false;
  }
  return true;
}

void NormalizeConeMetric(double inputArea, const std::vector<Cone>& cones, ConeMetric& result)
{
  const IntrinsicTriangulation& triangulation = *result.Triangulation;
  Eigen::VectorXd lengths = FlatLengths(triangulation, result.U);
  double flatArea = 0.0;
  for (int f = 0; f < triangulation.NumberOfFaces(); ++f)
  {
    const int h0 = triangulation.FaceHalfedge(f), h1 = triangulation.Next(h0), h2 = triangulation.Next(h1);
    const double a = lengths[IntrinsicTriangulation::Edge(h0)], b = lengths[IntrinsicTriangulation::Edge(h1)];
    const double c = lengths[IntrinsicTriangulation::Edge(h2)], s = 0.5 * (a + b + c);
    flatArea += std::sqrt(std::max(0.0, s * (s - a) * (s - b) * (s - c)));
  }
  // Adding c to u multiplies every length by e^c.
  const double shift = 0.5 * std::log(inputArea / flatArea);
  result.U.array() += shift;
  result.FlatLengths = lengths * std::exp(shift);
  result.LogAreaFactorSpread = AreaFactorSpread(triangulation, result.U, cones);
}

double AreaFactorSpread(const IntrinsicTriangulation& triangulation, const Eigen::VectorXd& u,
  const std::vector<Cone>& cones)
{
  std::vector<char> skip(u.size(), 1);
  for (int h = 0; h < 2 * triangulation.NumberOfEdges(); ++h)
  {
    skip[triangulation.Tail(h)] = 0;
  }
  for (const Cone& cone : cones)
  {
    skip[cone.Vertex] = 1;
  }
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (Eigen::Index v = 0; v < u.size(); ++v)
  {
    if (!skip[v])
    {
      low = std::min(low, u[v]);
      high = std::max(high, u[v]);
    }
  }
  return high >= low ? 2.0 * (high - low) : 0.0;
}

bool ComputeConeMetric(const SurfaceMesh& mesh, const MeshTopology& topology, const std::vector<Cone>& cones,
  const ConeMetricOptions& options, ConeMetric& result, std::string& error)
{
  result = ConeMetric{};
  if (topology.NumberOfComponents() != 1)
  {
    error = "the surface has " + std::to_string(topology.NumberOfComponents()) +
      " connected components: compute the cone metric of each";
    result.InvalidInput = true;
    return false;
  }
  if (!ValidateDivisor(topology, cones, result, error))
  {
    result.InvalidInput = true;
    return false;
  }
  const auto start = std::chrono::steady_clock::now();
  result.Triangulation = std::make_shared<IntrinsicTriangulation>(topology, mesh.Points);
  IntrinsicTriangulation& triangulation = *result.Triangulation;
  triangulation.FlipToDelaunay();
  double inputArea = 0.0;
  for (int f = 0; f < triangulation.NumberOfFaces(); ++f)
  {
    inputArea += triangulation.FaceArea(f);
  }
  Eigen::VectorXd theta(triangulation.NumberOfVertices());
  for (int v = 0; v < theta.size(); ++v)
  {
    theta[v] = topology.IsVertexUsed(v) ? 0.5 * M_PI * result.Valence[v] : 0.0;
  }
  if (!SolveConformalFactor(triangulation, theta, options, result, error))
  {
    return false;
  }
  NormalizeConeMetric(inputArea, cones, result);
  result.SolveMs = MillisecondsSince(start);
  return ComputeConeHolonomy(mesh, topology, options, result, error);
}

} // namespace cm
