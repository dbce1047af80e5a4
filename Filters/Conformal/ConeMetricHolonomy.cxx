// The two quad-mesh conditions on a cone metric of a closed surface of genus ≥ 1 (ConeMetric.h): the rotational
// holonomy on the canonical basis, measured on the flat Delaunay triangulation, and the Abel–Jacobi residual of
// the divisor, from the holomorphic forms of the input.
#include "ConeMetricSteps.h"

#include "LatticeReduction.h"
#include "Timing.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace cm
{
namespace
{

using Triangulation = IntrinsicTriangulation;

// Direction of every halfedge in the frame of its face (the face's first halfedge along +x), from flat lengths.
std::vector<double> HalfedgeDirections(const Triangulation& triangulation, const Eigen::VectorXd& lengths)
{
  std::vector<double> direction(2 * triangulation.NumberOfEdges(), 0.0);
  for (int f = 0; f < triangulation.NumberOfFaces(); ++f)
  {
    const int h0 = triangulation.FaceHalfedge(f), h1 = triangulation.Next(h0), h2 = triangulation.Next(h1);
    const auto angle = TriangleAngles(lengths[Triangulation::Edge(h0)], lengths[Triangulation::Edge(h1)],
      lengths[Triangulation::Edge(h2)]);
    // Walking counterclockwise, the boundary turns left by π minus the interior angle at each corner; the corner
    // between h0 and h1 is opposite h2 (angle[2]), the one between h1 and h2 opposite h0 (angle[0]).
    direction[h0] = 0.0;
    direction[h1] = M_PI - angle[2];
    direction[h2] = direction[h1] + M_PI - angle[0];
  }
  return direction;
}

// Rotation of the face frame when crossing halfedge h from its face into the twin's face (the twin points the
// other way in the developed plane).
double Transport(const std::vector<double>& direction, int h)
{
  return direction[h] + M_PI - direction[h ^ 1];
}

// Dual generator loops of the flat triangulation by tree-cotree: each closes a non-tree, non-cotree edge e with
// the cotree paths from its two faces to the root face. Per loop: the holonomy (mod 2π) and its crossing cochain
// η (η on edge e along halfedge 2e: +1 per crossing of 2e, −1 per crossing of 2e + 1).
struct DualLoops
{
  std::vector<double> Holonomy;
  std::vector<std::vector<std::pair<int, int>>> Crossings; // (edge, ±1), summed
};

DualLoops DualGeneratorLoops(const Triangulation& triangulation, const std::vector<double>& direction)
{
  const int numEdges = triangulation.NumberOfEdges(), numFaces = triangulation.NumberOfFaces();
  std::vector<std::vector<int>> outgoing(triangulation.NumberOfVertices());
  for (int h = 0; h < 2 * numEdges; ++h)
  {
    outgoing[triangulation.Tail(h)].push_back(h);
  }
  std::vector<char> tree(numEdges, 0), cotree(numEdges, 0), reached(triangulation.NumberOfVertices(), 0);
  std::queue<int> queue;
  const int root = triangulation.Tail(triangulation.FaceHalfedge(0));
  queue.push(root);
  reached[root] = 1;
  while (!queue.empty())
  {
    const int v = queue.front();
    queue.pop();
    for (int h : outgoing[v])
    {
      const int w = triangulation.Head(h);
      if (!reached[w])
      {
        reached[w] = 1;
        tree[Triangulation::Edge(h)] = 1;
        queue.push(w);
      }
    }
  }
  // Cotree from face 0; up[g]: the halfedge of g whose crossing leads to g's parent; toRoot[g]: holonomy of the
  // cotree path from g to face 0.
  std::vector<int> up(numFaces, -1);
  std::vector<double> toRoot(numFaces, 0.0);
  std::vector<char> visited(numFaces, 0);
  visited[0] = 1;
  queue.push(0);
  while (!queue.empty())
  {
    const int f = queue.front();
    queue.pop();
    const int h0 = triangulation.FaceHalfedge(f);
    for (int h : { h0, triangulation.Next(h0), triangulation.Next(triangulation.Next(h0)) })
    {
      const int g = triangulation.Face(h ^ 1);
      if (tree[Triangulation::Edge(h)] || g < 0 || visited[g])
      {
        continue;
      }
      visited[g] = 1;
      cotree[Triangulation::Edge(h)] = 1;
      up[g] = h ^ 1;
      toRoot[g] = Transport(direction, h ^ 1) + toRoot[f];
      queue.push(g);
    }
  }
  DualLoops loops;
  for (int e = 0; e < numEdges; ++e)
  {
    if (tree[e] || cotree[e] || triangulation.IsBoundaryEdge(e))
    {
      continue;
    }
    // Cross 2e from f into f', go from f' to the root and back from the root to f.
    const int f = triangulation.Face(2 * e), fPrime = triangulation.Face(2 * e + 1);
    loops.Holonomy.push_back(Transport(direction, 2 * e) + toRoot[fPrime] - toRoot[f]);
    std::vector<int> eta(numEdges, 0);
    const auto cross = [&](int h, int sign) { eta[Triangulation::Edge(h)] += (h & 1) ? -sign : sign; };
    cross(2 * e, 1);
    for (int g = fPrime; up[g] >= 0; g = triangulation.Face(up[g] ^ 1))
    {
      cross(up[g], 1);
    }
    for (int g = f; up[g] >= 0; g = triangulation.Face(up[g] ^ 1))
    {
      cross(up[g], -1);
    }
    std::vector<std::pair<int, int>> crossings;
    for (int edge = 0; edge < numEdges; ++edge)
    {
      if (eta[edge] != 0)
      {
        crossings.emplace_back(edge, eta[edge]);
      }
    }
    loops.Crossings.push_back(std::move(crossings));
  }
  return loops;
}

// ∮_δ α for the dual loop δ with crossing cochain η and closed intrinsic cochains α (columns): −∫ η ∧ α, the
// Whitney cup product ½ (η(h0) α(h1) − η(h1) α(h0)) summed over the faces next to the loop.
Eigen::VectorXd DualLoopPeriods(const Triangulation& triangulation,
  const std::vector<std::pair<int, int>>& crossings, const Eigen::MatrixXd& forms)
{
  std::vector<double> eta(triangulation.NumberOfEdges(), 0.0);
  std::vector<int> faces;
  for (const auto& [edge, value] : crossings)
  {
    eta[edge] = value;
    for (int h : { 2 * edge, 2 * edge + 1 })
    {
      if (triangulation.Face(h) >= 0)
      {
        faces.push_back(triangulation.Face(h));
      }
    }
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  const auto along = [](int h, double edgeValue) { return (h & 1) ? -edgeValue : edgeValue; };
  Eigen::VectorXd periods = Eigen::VectorXd::Zero(forms.cols());
  for (int f : faces)
  {
    const int h0 = triangulation.FaceHalfedge(f), h1 = triangulation.Next(h0);
    const double eta0 = along(h0, eta[Triangulation::Edge(h0)]), eta1 = along(h1, eta[Triangulation::Edge(h1)]);
    for (int k = 0; k < forms.cols(); ++k)
    {
      const double a0 = along(h0, forms(Triangulation::Edge(h0), k));
      const double a1 = along(h1, forms(Triangulation::Edge(h1), k));
      periods[k] -= 0.5 * (eta0 * a1 - eta1 * a0);
    }
  }
  return periods;
}

double ReduceQuarterTurns(double angle)
{
  return angle - 0.5 * M_PI * std::round(angle / (0.5 * M_PI));
}

bool CanonicalHolonomy(const HolomorphicForms& forms, ConeMetric& result, std::string& error)
{
  const Triangulation& triangulation = *result.Triangulation;
  const DualLoops loops = DualGeneratorLoops(triangulation, HalfedgeDirections(triangulation, result.FlatLengths));
  const int n = 2 * forms.Genus;
  if (static_cast<int>(loops.Holonomy.size()) != n)
  {
    error = "the flat triangulation has " + std::to_string(loops.Holonomy.size()) + " dual generator loops, not 2g = " +
      std::to_string(n);
    return false;
  }
  // Class of each dual loop in the input's generator loops γ_k: its periods of the harmonic forms dual to them.
  const Eigen::MatrixXd transferred = triangulation.Transfer(forms.Harmonic);
  Eigen::MatrixXd classes(n, n);
  for (int j = 0; j < n; ++j)
  {
    const Eigen::VectorXd periods = DualLoopPeriods(triangulation, loops.Crossings[j], transferred);
    classes.row(j) = periods.array().round().matrix().transpose();
    if ((periods.transpose() - classes.row(j)).cwiseAbs().maxCoeff() > 1e-6)
    {
      error = "the homology class of a dual loop of the flat triangulation is not integral (a period of " +
        std::to_string(periods.cwiseAbs().maxCoeff()) + ")";
      return false;
    }
  }
  // hol(δ_j) = Σ_k classes_jk hol(γ_k), classes unimodular; then a_i, b_i = Σ_k CycleCoordinates_ik γ_k.
  const Eigen::MatrixXd inverse = classes.inverse().array().round().matrix();
  if (!(classes * inverse).isIdentity(1e-9))
  {
    error = "the dual generator loops of the flat triangulation are not a homology basis";
    return false;
  }
  Eigen::VectorXd dualHolonomy(n);
  for (int j = 0; j < n; ++j)
  {
    dualHolonomy[j] = loops.Holonomy[j];
  }
  const Eigen::VectorXd canonical = forms.CycleCoordinates.cast<double>() * (inverse * dualHolonomy);
  result.MaxHolonomyDeviation = 0.0;
  for (int i = 0; i < n; ++i)
  {
    LoopHolonomy loop;
    loop.Name = (i < forms.Genus ? "a" : "b") + std::to_string(i % forms.Genus + 1);
    loop.Rotation = ReduceQuarterTurns(canonical[i]);
    loop.Walk = i < forms.Genus ? forms.ACycles[i] : forms.BCycles[i - forms.Genus];
    result.MaxHolonomyDeviation = std::max(result.MaxHolonomyDeviation, std::abs(loop.Rotation));
    result.Holonomy.push_back(loop);
  }
  return true;
}

// μ(D − 4(φ)) for D = Σ (k_v − 4) v and φ = ζ_1, from the Abel–Jacobi map at the vertices (any paths do: the
// result is taken modulo the lattice).
void DivisorAbelJacobi(const MeshTopology& topology, const HolomorphicForms& forms, ConeMetric& result)
{
  const Eigen::MatrixXcd mu = AbelJacobiMap(topology, forms.Holomorphic());
  Eigen::VectorXcd value = Eigen::VectorXcd::Zero(forms.Genus);
  for (int v = 0; v < topology.NumberOfVertices(); ++v)
  {
    if (topology.IsVertexUsed(v) && result.Valence[v] != 4)
    {
      value += static_cast<double>(result.Valence[v] - 4) * mu.row(v).transpose();
    }
  }
  for (const Zero& zero : forms.Zeros[0])
  {
    value -= 4.0 * zero.Order * mu.row(zero.Vertex).transpose();
  }
  result.AbelJacobiResidual =
    LatticeDistance(forms.PeriodsB, value, &result.AbelJacobiValue) / ShortestLatticeVector(forms.PeriodsB);
  result.AbelJacobiComputed = true;
}

} // namespace

bool ComputeConeHolonomy(const SurfaceMesh& mesh, const MeshTopology& topology, const ConeMetricOptions& options,
  ConeMetric& result, std::string& error)
{
  if (!options.ComputeHolonomy && !options.ComputeAbelJacobi)
  {
    result.AbelJacobiReason = "not requested";
    return true;
  }
  if (!topology.BoundaryLoops().empty())
  {
    result.AbelJacobiReason = "the surface has a boundary";
    return true;
  }
  if (topology.Genus() < 1)
  {
    result.AbelJacobiReason = "genus 0: every loop bounds, and every divisor that satisfies Gauss–Bonnet is "
                              "Abel–Jacobi";
    return true;
  }
  const auto start = std::chrono::steady_clock::now();
  HolomorphicFormsOptions formOptions;
  formOptions.IntrinsicDelaunay = true;
  HolomorphicForms forms;
  if (!ComputeHolomorphicForms(mesh, topology, formOptions, forms, error))
  {
    error = "the holomorphic forms for the holonomy and Abel–Jacobi checks failed: " + error;
    return false;
  }
  result.FormsMs = MillisecondsSince(start);
  return ConeHolonomyFromForms(topology, forms, options, result, error);
}

bool ConeHolonomyFromForms(const MeshTopology& topology, const HolomorphicForms& forms,
  const ConeMetricOptions& options, ConeMetric& result, std::string& error)
{
  result.Holonomy.clear();
  result.MaxHolonomyDeviation = 0.0;
  if (options.ComputeHolonomy && !CanonicalHolonomy(forms, result, error))
  {
    return false;
  }
  if (options.ComputeAbelJacobi)
  {
    DivisorAbelJacobi(topology, forms, result);
    if (!result.Holonomy.empty())
    {
      result.HolonomyResidual = LatticeDistance(forms.PeriodsB, AbelJacobiFromHolonomy(forms, result), nullptr) /
        ShortestLatticeVector(forms.PeriodsB);
    }
  }
  else
  {
    result.AbelJacobiReason = "not requested";
  }
  return true;
}

Eigen::VectorXcd AbelJacobiFromHolonomy(const HolomorphicForms& forms, const ConeMetric& metric)
{
  // hol(a_i) ≡ −(π/2) Y_i and hol(b_i) ≡ (π/2) X_i (mod π/2) for r = X + Ω Y: the quarter-turn holonomy of a
  // loop is its intersection with the real cycle Σ X_j a_j + Y_j b_j of r (measured on the torus tests).
  const int g = forms.Genus;
  Eigen::VectorXd X(g), Y(g);
  for (int i = 0; i < g; ++i)
  {
    Y[i] = -metric.Holonomy[i].Rotation / (0.5 * M_PI);
    X[i] = metric.Holonomy[g + i].Rotation / (0.5 * M_PI);
  }
  return X.cast<std::complex<double>>() + forms.PeriodsB * Y.cast<std::complex<double>>();
}

} // namespace cm
