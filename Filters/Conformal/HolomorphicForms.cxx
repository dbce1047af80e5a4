#include "HolomorphicForms.h"

#include "SparseCholesky.h"

#include "CotanOperators.h"
#include "IntrinsicTriangulation.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <future>
#include <cmath>
#include <limits>
#include <queue>
#include <memory>
#include <stdexcept>
#include <sstream>

namespace cm
{

namespace
{

double Since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The canonical a- and b-cycles (given, or the symplectic reduction of the generators), checked to be a canonical
// basis, with their chains and their coordinates in the generators.
bool FindCanonicalCycles(const MeshTopology& topology, const HolomorphicFormsOptions& options,
  const HomologyGenerators& generators, const Eigen::MatrixXd& theta, const Eigen::MatrixXi& intersection,
  std::vector<Chain>& chains, HolomorphicForms& result, std::string& error)
{
  const int genus = result.Genus, n = 2 * genus;
  std::vector<std::vector<int>> cycles = options.CanonicalCycles;
  if (cycles.empty())
  {
    const Eigen::MatrixXi basis = SymplecticBasis(intersection);
    for (int i = 0; i < n; ++i)
    {
      cycles.push_back(CombinedClosedWalk(topology, generators, basis.row(i).transpose()));
    }
  }
  if (static_cast<int>(cycles.size()) != n)
  {
    error = "expected " + std::to_string(n) + " canonical cycles (" + std::to_string(genus) + " a and " +
      std::to_string(genus) + " b) for genus " + std::to_string(genus) + ", got " + std::to_string(cycles.size());
    return false;
  }
  chains.assign(n, Chain());
  Eigen::MatrixXi inGenerators(n, n);
  for (int i = 0; i < n; ++i)
  {
    std::string why;
    if (!ChainOfClosedWalk(topology, cycles[i], chains[i], why))
    {
      error = std::string("cycle ") + (i < genus ? "a" : "b") + std::to_string(i % genus + 1) + ": " + why;
      return false;
    }
    inGenerators.row(i) = Periods(chains[i], theta).array().round().cast<int>().matrix().transpose();
  }
  Eigen::MatrixXi j = Eigen::MatrixXi::Zero(n, n);
  j.topRightCorner(genus, genus).setIdentity();
  j.bottomLeftCorner(genus, genus) = -Eigen::MatrixXi::Identity(genus, genus);
  const Eigen::MatrixXi cycleIntersection = inGenerators * intersection * inGenerators.transpose();
  if (cycleIntersection != j)
  {
    std::ostringstream text;
    text << cycleIntersection.format(Eigen::IOFormat(0, Eigen::DontAlignCols, " ", "; ", "", "", "[", "]"));
    error = "the given cycles are not a canonical homology basis: their intersection matrix is " + text.str() +
      ", expected a_i.b_j = delta_ij and a_i.a_j = b_i.b_j = 0";
    return false;
  }
  result.ACycles.assign(cycles.begin(), cycles.begin() + genus);
  result.BCycles.assign(cycles.begin() + genus, cycles.end());
  result.Intersection = intersection;
  result.CycleCoordinates = inGenerators;

  return true;
}

// The triangulation that carries L, δ and ⟨,⟩ (the input's, or its intrinsic Delaunay triangulation) and its
// edge weights.
struct FormOperators
{
  std::unique_ptr<IntrinsicTriangulation> Intrinsic;
  Eigen::VectorXd Weights;
  int NumberOfEdges() const { return static_cast<int>(this->Weights.size()); }
  std::array<int, 2> EdgeVertices(const MeshTopology& topology, int e) const
  {
    return this->Intrinsic ? this->Intrinsic->EdgeVertices(e) : topology.EdgeVertices(e);
  }
};

bool BuildFormOperators(const SurfaceMesh& mesh, const MeshTopology& topology, const HolomorphicFormsOptions& options,
  FormOperators& operators, HolomorphicForms& result, std::string& error)
{
  // The operators (L, δ, ⟨,⟩) live on the intrinsic Delaunay triangulation when asked for: same vertices, so the
  // potentials f need no transfer, and closed input cochains transfer exactly (Tθ); h = θ + d f stays on the input
  // edges, with T h = Tθ + d̃ f harmonic on the intrinsic triangulation.
  std::unique_ptr<IntrinsicTriangulation>& intrinsic = operators.Intrinsic;
  Eigen::VectorXd& weights = operators.Weights;
  if (options.IntrinsicDelaunay && options.EdgeWeights.size() == 0)
  {
    const auto intrinsicClock = std::chrono::steady_clock::now();
    try
    {
      intrinsic = std::make_unique<IntrinsicTriangulation>(topology, mesh.Points);
    }
    catch (const std::invalid_argument& why)
    {
      error = std::string("intrinsic Delaunay triangulation: ") + why.what();
      return false;
    }
    const IntrinsicDelaunayReport report = intrinsic->FlipToDelaunay();
    result.UsedIntrinsicDelaunay = true;
    result.IntrinsicFlips = report.Flips;
    result.IntrinsicDelaunayConverged = report.Converged && report.NonDelaunayEdges == 0;
    weights = intrinsic->CotanWeights();
    result.IntrinsicMs = Since(intrinsicClock);
  }
  else
  {
    weights = options.EdgeWeights.size() != 0 ? options.EdgeWeights : CotanWeights(topology, mesh.Points);
  }
  const int numOperatorEdges = static_cast<int>(weights.size());
  result.MinCotanWeight = std::numeric_limits<double>::infinity();
  for (int e = 0; e < numOperatorEdges; ++e)
  {
    if (!(intrinsic ? intrinsic->IsBoundaryEdge(e) : topology.IsBoundaryEdge(e)))
    {
      result.MinCotanWeight = std::min(result.MinCotanWeight, weights[e]);
    }
  }
  return true;
}

// Invariants of harmonic forms: closed on faces, co-closed at vertices.
void CheckHarmonicInvariants(const MeshTopology& topology, const FormOperators& operators, const Eigen::MatrixXd& h,
  const Eigen::MatrixXd& hOperator, HolomorphicForms& result)
{
  const int n = static_cast<int>(h.cols());
  const int numOperatorEdges = operators.NumberOfEdges();
  const Eigen::VectorXd& weights = operators.Weights;
  auto operatorEdge = [&](int e) { return operators.EdgeVertices(topology, e); };
  const double scale = h.cwiseAbs().maxCoeff();
  result.ClosednessError = MaxFaceCirculation(topology, h).maxCoeff() / scale;
  // Per column: |δh| at each vertex against its scale Σ |w_e h(e)| over the vertex's edges.
  Eigen::VectorXd divergenceAt(topology.NumberOfVertices()), fluxAt(topology.NumberOfVertices());
  double worstDivergence = 0.0, largestFlux = 0.0;
  for (int k = 0; k < n; ++k)
  {
    divergenceAt.setZero();
    fluxAt.setZero();
    for (int e = 0; e < numOperatorEdges; ++e)
    {
      const auto ev = operatorEdge(e);
      const double flow = weights[e] * hOperator(e, k);
      divergenceAt[ev[1]] += flow;
      divergenceAt[ev[0]] -= flow;
      fluxAt[ev[0]] += std::abs(flow);
      fluxAt[ev[1]] += std::abs(flow);
    }
    worstDivergence = std::max(worstDivergence, divergenceAt.cwiseAbs().maxCoeff());
    largestFlux = std::max(largestFlux, fluxAt.maxCoeff());
  }
  result.CoclosednessError = worstDivergence / largestFlux;
}

// The conjugates *h = Σ Λ h from the pairing, the holomorphic basis normalised on the a-cycles, the period matrix
// and its invariants.
void ConjugateAndNormalize(const HolomorphicFormsOptions& options, const std::vector<Chain>& chains,
  const Eigen::MatrixXd& h, const Eigen::MatrixXd& hOperator, const Eigen::VectorXd& weights,
  const Eigen::MatrixXd& wedge, HolomorphicForms& result, Eigen::MatrixXd& x)
{
  const int genus = result.Genus, n = 2 * genus;
  // Conjugates: G = W Λᵀ with G_ij = ⟨h_i, h_j⟩ (cotan inner product, on the operators' triangulation) and
  // W_ij = ∫ h_i ∧ h_j, the integer cup product of the θ from above: topological, the same on either triangulation.
  Eigen::MatrixXd gram(n, n); // entrywise, so no E × 2g temporary is allocated
  for (int a = 0; a < n; ++a)
  {
    for (int b = a; b < n; ++b)
    {
      gram(a, b) = gram(b, a) = (hOperator.col(a).array() * weights.array() * hOperator.col(b).array()).sum();
    }
  }
  // Galerkin estimate Λ₁ᵀ = W⁻¹G; the L² projection of the rotated face gradients gives Λ₂ᵀ = −G⁻¹W = −Λ₁⁻ᵀ.
  // The smooth star has *² = −1, so both agree in the limit; their mean is one Newton step of Λ ↦ ½(Λ − Λ⁻¹)
  // towards the nearest complex structure and cancels the first-order error that breaks *² = −1.
  result.Gram = gram;
  Eigen::MatrixXd lambdaT = wedge.fullPivLu().solve(gram);
  if (options.HodgeStar == HodgeStarEstimate::Symmetrized)
  {
    lambdaT = 0.5 * (lambdaT - gram.fullPivLu().solve(wedge));
  }
  result.LambdaT = lambdaT;

  // Normalise: ζ_i = Σ_k X_ki (h_k + i *h_k) with ∮_{a_j} ζ_i = δ_ij (a real 2g × 2g system).
  Eigen::MatrixXd periodsH(n, n); // row c: ∮_{cycle c} h_k
  for (int c = 0; c < n; ++c)
  {
    periodsH.row(c) = Periods(chains[c], h).transpose();
  }
  const Eigen::MatrixXd periodsConj = periodsH * lambdaT;
  Eigen::MatrixXd system(n, n);
  system << periodsH.topRows(genus), periodsConj.topRows(genus);
  Eigen::MatrixXd target = Eigen::MatrixXd::Zero(n, genus);
  target.topRows(genus).setIdentity();
  x = system.fullPivLu().solve(target);
  result.HolomorphicReal = h * x;
  result.HolomorphicImag = h * (lambdaT * x); // Σ_k X_ki *h_k, without forming the E × 2g conjugates
  const std::complex<double> i(0.0, 1.0);
  const Eigen::MatrixXcd aPeriods =
    (periodsH.topRows(genus) * x).cast<std::complex<double>>() + i * (periodsConj.topRows(genus) * x);
  const Eigen::MatrixXcd bPeriods =
    (periodsH.bottomRows(genus) * x).cast<std::complex<double>>() + i * (periodsConj.bottomRows(genus) * x);
  result.PeriodsA = aPeriods.transpose(); // (i, j) = ∮_{a_j} ζ_i
  result.PeriodsB = bPeriods.transpose();

  const Eigen::MatrixXcd& omega = result.PeriodsB;
  result.SymmetryError = (omega - omega.transpose()).cwiseAbs().maxCoeff() / omega.cwiseAbs().maxCoeff();
  const Eigen::MatrixXd imag = 0.5 * (omega.imag() + omega.imag().transpose());
  result.ImagMinEigenvalue = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(imag).eigenvalues().minCoeff();
  if (genus == 1)
  {
    result.Tau = ReduceToFundamentalDomain(omega(0, 0));
  }
}

} // namespace

std::complex<double> ReduceToFundamentalDomain(std::complex<double> tau)
{
  for (int iteration = 0; iteration < 1000; ++iteration)
  {
    tau -= std::round(tau.real());
    if (std::norm(tau) < 1.0 - 1e-14)
    {
      tau = -1.0 / tau;
    }
    else
    {
      break;
    }
  }
  return tau;
}

std::vector<Zero> ZerosOfForm(const MeshTopology& topology, const Eigen::VectorXd& form)
{
  const FaceList& faces = topology.GetFaces();
  auto sign = [&](int f, int corner, bool outgoing) {
    // Sign of α along the side (corner → corner+1), seen from its start (outgoing) or its end vertex.
    const int e = topology.FaceEdge(f, corner);
    const auto& ev = topology.EdgeVertices(e);
    double value = form[e];
    if (value == 0.0)
    {
      value = 1.0; // tie: increasing along low → high vertex id
    }
    const bool lowToHigh = topology.FaceEdgeSign(f, corner) > 0;
    const bool fromStart = outgoing ? lowToHigh : !lowToHigh;
    (void)ev;
    return (value > 0) == fromStart ? 1 : -1;
  };
  std::vector<int> changes(topology.NumberOfVertices(), 0);
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    const int n = faces.Degree(f);
    for (int c = 0; c < n; ++c)
    {
      // Corner c: edges c → c+1 (outgoing from vertex c) and c−1 → c (incoming, reversed to outgoing).
      const int prev = (c + n - 1) % n;
      if (sign(f, c, true) != sign(f, prev, false))
      {
        ++changes[faces.Vertex(f, c)];
      }
    }
  }
  std::vector<Zero> zeros;
  for (int v = 0; v < topology.NumberOfVertices(); ++v)
  {
    if (topology.IsVertexUsed(v) && changes[v] != 2)
    {
      zeros.push_back({ v, changes[v] / 2 - 1 });
    }
  }
  return zeros;
}

std::vector<Zero> ZerosOfForm(const IntrinsicTriangulation& triangulation, const Eigen::VectorXd& form)
{
  // Sign of α along halfedge g (from its tail); a zero value counts as increasing along halfedge 2e.
  auto sign = [&](int g) {
    const double value = form[IntrinsicTriangulation::Edge(g)];
    const bool positive = value > 0.0 || (value == 0.0 && (g & 1) == 0);
    return positive == ((g & 1) == 0) ? 1 : -1;
  };
  // At the corner of face f at the tail of h: the outgoing edges h and reversed(prev) are consecutive around it.
  std::vector<int> changes(triangulation.NumberOfVertices(), 0), corners(triangulation.NumberOfVertices(), 0);
  for (int f = 0; f < triangulation.NumberOfFaces(); ++f)
  {
    int h = triangulation.FaceHalfedge(f);
    for (int c = 0; c < 3; ++c, h = triangulation.Next(h))
    {
      const int previous = triangulation.Next(triangulation.Next(h));
      const int v = triangulation.Tail(h);
      ++corners[v];
      changes[v] += sign(h) != sign(IntrinsicTriangulation::Twin(previous)) ? 1 : 0;
    }
  }
  std::vector<Zero> zeros;
  for (int v = 0; v < triangulation.NumberOfVertices(); ++v)
  {
    if (corners[v] > 0 && changes[v] != 2)
    {
      zeros.push_back({ v, changes[v] / 2 - 1 });
    }
  }
  return zeros;
}

bool CancelSpuriousZeros(const MeshTopology& topology, const std::vector<Zero>& zeros, int maxRings,
  std::vector<Zero>& kept, int& pairs, std::string& error)
{
  pairs = 0;
  kept.clear();
  std::vector<int> order(topology.NumberOfVertices(), 0), ring(topology.NumberOfVertices(), -1);
  for (const Zero& z : zeros)
  {
    order[z.Vertex] += z.Order;
  }
  std::vector<int> queue;
  for (const Zero& z : zeros)
  {
    // Breadth first from the negative vertex, taking order from the positive zeros met, nearest first.
    queue.assign(1, z.Vertex);
    ring[z.Vertex] = 0;
    for (size_t i = 0; i < queue.size() && order[z.Vertex] < 0; ++i)
    {
      const int v = queue[i];
      if (order[v] > 0)
      {
        const int taken = std::min(order[v], -order[z.Vertex]);
        order[v] -= taken;
        order[z.Vertex] += taken;
        pairs += taken;
      }
      for (int k = 0; k < topology.VertexDegree(v) && ring[v] < maxRings; ++k)
      {
        const std::array<int, 2>& ends = topology.EdgeVertices(topology.VertexEdge(v, k));
        const int w = ends[0] == v ? ends[1] : ends[0];
        if (ring[w] < 0)
        {
          ring[w] = ring[v] + 1;
          queue.push_back(w);
        }
      }
    }
    for (int v : queue)
    {
      ring[v] = -1;
    }
    if (order[z.Vertex] < 0)
    {
      error = "the form has a point of order " + std::to_string(order[z.Vertex]) + " at vertex " +
        std::to_string(z.Vertex) + " (an extremum of its primitive, e.g. from obtuse triangles) and no zero within " +
        std::to_string(maxRings) + " edge rings to cancel it";
      return false;
    }
  }
  for (int v = 0; v < topology.NumberOfVertices(); ++v)
  {
    if (order[v] > 0)
    {
      kept.push_back({ v, order[v] });
    }
  }
  return true;
}

bool ComputeHolomorphicForms(const SurfaceMesh& mesh, const HolomorphicFormsOptions& options,
  HolomorphicForms& result, std::string& error)
{
  const MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
  return ComputeHolomorphicForms(mesh, topology, options, result, error);
}

bool ComputeHolomorphicForms(const SurfaceMesh& mesh, const MeshTopology& topology,
  const HolomorphicFormsOptions& options, HolomorphicForms& result, std::string& error)
{
  result = HolomorphicForms();
  auto clock = std::chrono::steady_clock::now();
  const int genus = topology.Genus();
  result.Genus = genus;
  if (genus < 1)
  {
    error = "surface has genus 0: a sphere carries no holomorphic 1-forms";
    return false;
  }
  const int n = 2 * genus;
  // The Laplacian and its factorization need the geometry only, the homology basis and the canonical cycles the
  // connectivity only: they run on two threads (measured: ~200 ms less on a 100k-vertex genus-2 surface).
  FormOperators operators;
  std::vector<int> unknown(topology.NumberOfVertices(), -1);
  int numUnknowns = 0;
  std::unique_ptr<SparseCholesky> solver;
  std::string operatorError;
  std::future<bool> factored = std::async(std::launch::async, [&]() {
    const auto start = std::chrono::steady_clock::now();
    if (!BuildFormOperators(mesh, topology, options, operators, result, operatorError))
    {
      return false;
    }
    // Harmonic projection on the used vertices, pinning the first one (the closed-surface Laplacian is singular).
    int pinned = -1;
    for (int v = 0; v < topology.NumberOfVertices(); ++v)
    {
      if (topology.IsVertexUsed(v))
      {
        if (pinned < 0)
        {
          pinned = v;
        }
        else
        {
          unknown[v] = numUnknowns++;
        }
      }
    }
    const Eigen::SparseMatrix<double> laplacian = operators.Intrinsic
      ? operators.Intrinsic->ReducedLaplacian(operators.Weights, unknown, numUnknowns)
      : ReducedCotanLaplacian(topology, operators.Weights, unknown, numUnknowns);
    // Factored once for all 2g right-hand sides.
    solver = std::make_unique<SparseCholesky>(laplacian);
    result.FactorizationMs = Since(start);
    if (!solver->ok())
    {
      operatorError = "the cotan Laplacian could not be factored (degenerate geometry?)";
      return false;
    }
    return true;
  });
  result.Generators = TreeCotreeGenerators(topology, mesh.Points);
  const HomologyGenerators& generators = result.Generators;
  if (static_cast<int>(generators.GeneratorEdges.size()) != n)
  {
    error = "tree-cotree found " + std::to_string(generators.GeneratorEdges.size()) + " generators, expected " +
      std::to_string(n);
    return false;
  }
  Eigen::MatrixXd theta = DualCohomologyBasis(topology, generators);
  // The cup product is exact on integral cochains: use it as the wedge matrix of the harmonic forms too (they
  // differ from θ by exact forms, which do not change ∫ α ∧ β).
  const Eigen::MatrixXd thetaWedge = WedgeMatrix(topology, theta);
  const Eigen::MatrixXi intersection = IntersectionMatrixFromWedge(thetaWedge);
  const Eigen::MatrixXd wedge = thetaWedge.array().round().matrix();
  std::vector<Chain> chains;
  if (!FindCanonicalCycles(topology, options, generators, theta, intersection, chains, result, error))
  {
    return false;
  }

  result.TopologyMs = Since(clock);
  if (!factored.get())
  {
    error = operatorError;
    return false;
  }
  const std::unique_ptr<IntrinsicTriangulation>& intrinsic = operators.Intrinsic;
  const Eigen::VectorXd& weights = operators.Weights;
  const int numOperatorEdges = operators.NumberOfEdges();

  clock = std::chrono::steady_clock::now();
  // On the intrinsic triangulation: Tθ, later overwritten by T h = Tθ + d̃ f.
  Eigen::MatrixXd transferred = intrinsic ? intrinsic->Transfer(theta) : Eigen::MatrixXd();
  const Eigen::MatrixXd divergence = intrinsic ? intrinsic->Codifferential(weights, transferred)
                                               : CotanCodifferential(topology, weights, theta);
  Eigen::MatrixXd rhs(numUnknowns, n);
  for (int v = 0; v < topology.NumberOfVertices(); ++v)
  {
    if (unknown[v] >= 0)
    {
      rhs.row(unknown[v]) = -divergence.row(v);
    }
  }
  const Eigen::MatrixXd potentials = solver->Solve(rhs);
  if (!potentials.allFinite())
  {
    error = "solving for the harmonic forms failed";
    return false;
  }
  // h = θ + d f, with f = 0 at the pinned vertex.
  Eigen::MatrixXd& h = result.Harmonic;
  h = std::move(theta); // θ is not needed any more: reuse its memory
  for (int k = 0; k < n; ++k)
  {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(topology.NumberOfVertices());
    for (int v = 0; v < topology.NumberOfVertices(); ++v)
    {
      if (unknown[v] >= 0)
      {
        f[v] = potentials(unknown[v], k);
      }
    }
    for (int e = 0; e < topology.NumberOfEdges(); ++e)
    {
      h(e, k) += f[topology.EdgeVertices(e)[1]] - f[topology.EdgeVertices(e)[0]];
    }
    for (int e = 0; intrinsic && e < numOperatorEdges; ++e)
    {
      const auto ev = intrinsic->EdgeVertices(e);
      transferred(e, k) += f[ev[1]] - f[ev[0]];
    }
  }
  // The harmonic forms as cochains of the triangulation that carries the operators.
  const Eigen::MatrixXd& hOperator = intrinsic ? transferred : h;

  CheckHarmonicInvariants(topology, operators, h, hOperator, result);
  Eigen::MatrixXd x;
  ConjugateAndNormalize(options, chains, h, hOperator, weights, wedge, result, x);
  for (int k = 0; k < genus; ++k)
  {
    result.Zeros.push_back(intrinsic ? ZerosOfForm(*intrinsic, transferred * x.col(k))
                                     : ZerosOfForm(topology, result.HolomorphicReal.col(k)));
  }
  result.SolveMs = Since(clock);
  return true;
}

Eigen::MatrixXcd AbelJacobiMap(const MeshTopology& topology, const Eigen::MatrixXcd& zeta)
{
  const int n = topology.NumberOfVertices();
  Eigen::MatrixXcd mu = Eigen::MatrixXcd::Zero(n, zeta.cols());
  int root = 0;
  while (root < n && !topology.IsVertexUsed(root))
  {
    ++root;
  }
  if (root == n)
  {
    return mu;
  }
  std::vector<char> seen(n, 0);
  seen[root] = 1;
  std::queue<int> queue;
  queue.push(root);
  while (!queue.empty())
  {
    const int u = queue.front();
    queue.pop();
    for (int i = 0; i < topology.VertexDegree(u); ++i)
    {
      const int e = topology.VertexEdge(u, i);
      const auto& ends = topology.EdgeVertices(e);
      const int w = ends[0] == u ? ends[1] : ends[0];
      if (!seen[w])
      {
        seen[w] = 1;
        mu.row(w) = mu.row(u) + (ends[0] == u ? 1.0 : -1.0) * zeta.row(e);
        queue.push(w);
      }
    }
  }
  return mu;
}

} // namespace cm
