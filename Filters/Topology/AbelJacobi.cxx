#include "AbelJacobi.h"

#include "HomologyBasis.h"
#include "LatticeReduction.h"
#include "QuadFormZeros.h"
#include "QuadMetricSolver.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <string>

namespace cm
{
namespace
{

std::vector<int> GraphDistances(const MeshTopology& topology, const std::vector<int>& sources)
{
  std::vector<int> distance(topology.NumberOfVertices(), -1);
  std::queue<int> queue;
  for (int s : sources)
  {
    if (distance[s] < 0)
    {
      distance[s] = 0;
      queue.push(s);
    }
  }
  while (!queue.empty())
  {
    const int u = queue.front();
    queue.pop();
    for (int i = 0; i < topology.VertexDegree(u); ++i)
    {
      const auto& ends = topology.EdgeVertices(topology.VertexEdge(u, i));
      const int w = ends[0] == u ? ends[1] : ends[0];
      if (distance[w] < 0)
      {
        distance[w] = distance[u] + 1;
        queue.push(w);
      }
    }
  }
  return distance;
}

std::string FormLabel(int i)
{
  return "zeta" + std::to_string(i + 1);
}

// The canonical basis a_1..a_g, b_1..b_g as closed vertex walks: options.CanonicalCycles, else tree-cotree on
// the quad mesh reduced to a symplectic basis.
std::vector<std::vector<int>> CanonicalBasisWalks(
  const SurfaceMesh& mesh, const MeshTopology& topology, const QuadAnalysisOptions& options)
{
  std::vector<std::vector<int>> cycles = options.CanonicalCycles;
  if (cycles.empty())
  {
    const HomologyGenerators generators = TreeCotreeGenerators(topology, mesh.Points);
    const Eigen::MatrixXd theta = DualCohomologyBasis(topology, generators);
    const Eigen::MatrixXi basis = SymplecticBasis(IntersectionMatrixFromWedge(WedgeMatrix(topology, theta)));
    for (int i = 0; i < basis.rows(); ++i)
    {
      cycles.push_back(CombinedClosedWalk(topology, generators, basis.row(i).transpose()));
    }
  }
  return cycles;
}

// The options the forms are solved with: Subdivision lowered while quads × Subdivision² exceeds
// MaximumSolverQuads, the automatic GradingRadius (0 → max(4, 0.075 √quads)).
QuadAnalysisOptions SolverOptions(const QuadAnalysisOptions& options, int quads)
{
  QuadAnalysisOptions solverOptions = options;
  while (solverOptions.Subdivision > 1 &&
    static_cast<double>(quads) * solverOptions.Subdivision * solverOptions.Subdivision >
      static_cast<double>(options.MaximumSolverQuads))
  {
    --solverOptions.Subdivision;
  }
  if (!(solverOptions.GradingRadius > 0.0))
  {
    solverOptions.GradingRadius = std::max(4.0, 0.075 * std::sqrt(static_cast<double>(quads)));
  }
  return solverOptions;
}

// μ(D) of the divisor D = D_Q = Σ (k − 4) v, or options.Divisor (checked: vertices of the mesh, degree
// 4(2g − 2)), and the mesh's singular vertices (the zeros of φ are kept away from them). Returns false with
// `reason` set.
bool DivisorImage(const MeshTopology& topology, const std::vector<int>& valence, const QuadAnalysisOptions& options,
  const Eigen::MatrixXcd& mu, int g, Eigen::VectorXcd& quadDivisor, std::vector<int>& singular, std::string& reason)
{
  const int nv = static_cast<int>(valence.size());
  quadDivisor = Eigen::VectorXcd::Zero(g);
  if (options.Divisor.empty())
  {
    for (int v = 0; v < nv; ++v)
    {
      if (topology.IsVertexUsed(v) && valence[v] != 4)
      {
        singular.push_back(v);
        quadDivisor += static_cast<double>(valence[v] - 4) * mu.row(v).transpose();
      }
    }
    return true;
  }
  int degree = 0;
  for (const auto& [v, multiplicity] : options.Divisor)
  {
    if (v < 0 || v >= nv || !topology.IsVertexUsed(v))
    {
      reason = "divisor point " + std::to_string(v) + " is not a vertex of the mesh";
      return false;
    }
    degree += multiplicity;
    quadDivisor += static_cast<double>(multiplicity) * mu.row(v).transpose();
  }
  if (degree != 4 * (2 * g - 2))
  {
    reason = "the divisor has degree " + std::to_string(degree) + ", expected 4(2g - 2) = " +
      std::to_string(4 * (2 * g - 2));
    return false;
  }
  for (int v = 0; v < nv; ++v)
  {
    if (topology.IsVertexUsed(v) && valence[v] != 4)
    {
      singular.push_back(v); // zeros of φ are still kept away from the mesh's own singularities
    }
  }
  return true;
}

// Candidate forms ζ_i, then ζ_i ± ζ_j, ζ_i ± iζ_j (i < j), as coefficients in the basis ζ, with their names.
std::vector<Eigen::VectorXcd> CandidateForms(int g, std::vector<std::string>& names)
{
  const std::complex<double> I(0.0, 1.0);
  std::vector<Eigen::VectorXcd> candidates;
  for (int i = 0; i < g; ++i)
  {
    candidates.push_back(Eigen::VectorXcd::Unit(g, i));
    names.push_back(FormLabel(i));
  }
  for (int i = 0; i < g; ++i)
  {
    for (int j = i + 1; j < g; ++j)
    {
      const std::complex<double> factors[4] = { 1.0, -1.0, I, -I };
      const char* suffixes[4] = { "+", "-", "+i*", "-i*" };
      for (int s = 0; s < 4; ++s)
      {
        Eigen::VectorXcd c = Eigen::VectorXcd::Unit(g, i);
        c(j) = factors[s];
        candidates.push_back(c);
        names.push_back(FormLabel(i) + suffixes[s] + FormLabel(j));
      }
    }
  }
  return candidates;
}

// Zeros within ChartRings edges of each other form a cluster: per zero, the first zero of its cluster (union-find
// root), and per zero its graph distances to every vertex.
std::vector<int> ClusterZeros(const MeshTopology& topology, const std::vector<Zero>& zeros, int chartRings,
  std::vector<std::vector<int>>& zeroDistance)
{
  const int nz = static_cast<int>(zeros.size());
  std::vector<int> cluster(nz);
  for (int a = 0; a < nz; ++a)
  {
    cluster[a] = a;
  }
  std::function<int(int)> root = [&](int a) { return cluster[a] == a ? a : cluster[a] = root(cluster[a]); };
  zeroDistance.assign(nz, {});
  for (int a = 0; a < nz; ++a)
  {
    zeroDistance[a] = GraphDistances(topology, { zeros[a].Vertex });
    for (int b = 0; b < a; ++b)
    {
      if (zeroDistance[a][zeros[b].Vertex] <= chartRings)
      {
        cluster[root(a)] = root(b);
      }
    }
  }
  std::vector<int> roots(nz);
  for (int a = 0; a < nz; ++a)
  {
    roots[a] = root(a);
  }
  return roots;
}

// A candidate form φ evaluated: its zeros (located or at vertices), μ(D − 4(φ)) with located and with vertex
// zeros, and the preference score.
struct Evaluation
{
  std::vector<ZeroLocation> Zeros;
  Eigen::VectorXcd Mu, VertexMu;
  double Score = -1.0;
  bool Valid = false;
};

// The zeros of one cluster and their Σ order · μ.
struct ClusterLocation
{
  bool Refined = false;
  std::vector<ZeroLocation> Located;
  Eigen::VectorXcd Contribution;
  double Conditioning = std::numeric_limits<double>::infinity();
};

// Evaluates candidate forms φ = ζ · coefficients on the quad mesh, its forms ζ and Abel–Jacobi map μ fixed.
class FormEvaluator
{
public:
  FormEvaluator(const MeshTopology& topology, const FaceList& faces, const std::vector<std::vector<int>>& vertexFaces,
    const QuadMeshAnalysisResult& analysis, const QuadAnalysisOptions& options, double gradingRadius,
    const Eigen::MatrixXcd& zeta, const Eigen::MatrixXcd& mu, const Eigen::VectorXcd& quadDivisor,
    const std::vector<int>& distanceToSingular)
    : Topology(topology)
    , Faces(faces)
    , VertexFaces(vertexFaces)
    , Analysis(analysis)
    , Options(options)
    , GradingRadius(gradingRadius)
    , Zeta(zeta)
    , Mu(mu)
    , QuadDivisor(quadDivisor)
    , DistanceToSingular(distanceToSingular)
    , G(static_cast<int>(zeta.cols()))
  {
  }

  Evaluation Evaluate(const Eigen::VectorXcd& coefficients) const;

private:
  ClusterLocation LocateCluster(const std::vector<Zero>& zeros, const std::vector<int>& members, int first,
    int order, int radius, const Eigen::MatrixXcd& fitColumns, double phiScale) const;
  bool LocateInChart(int centre, int rings, int order, const Eigen::MatrixXcd& fitColumns, double phiScale,
    ClusterLocation& location) const;

  const MeshTopology& Topology;
  const FaceList& Faces;
  const std::vector<std::vector<int>>& VertexFaces;
  const QuadMeshAnalysisResult& Analysis;
  const QuadAnalysisOptions& Options;
  const double GradingRadius;
  const Eigen::MatrixXcd& Zeta;
  const Eigen::MatrixXcd& Mu;
  const Eigen::VectorXcd& QuadDivisor;
  const std::vector<int>& DistanceToSingular;
  const int G;
};

Evaluation FormEvaluator::Evaluate(const Eigen::VectorXcd& coefficients) const
{
  const int g = this->G;
  Evaluation ev;
  const Eigen::VectorXcd phi = this->Zeta * coefficients;
  std::vector<Zero> zeros;
  if (!ZerosByArgumentPrinciple(this->Topology, this->Faces, this->VertexFaces, this->Analysis.Valence, phi, zeros))
  {
    return ev;
  }
  const double phiScale = phi.cwiseAbs().maxCoeff();
  Eigen::MatrixXcd fitColumns(this->Topology.NumberOfEdges(), g + 1);
  fitColumns.col(0) = phi;
  fitColumns.rightCols(g) = this->Zeta;
  Eigen::VectorXcd zeroSum = Eigen::VectorXcd::Zero(g), vertexSum = Eigen::VectorXcd::Zero(g);
  for (const Zero& z : zeros)
  {
    vertexSum += static_cast<double>(z.Order) * this->Mu.row(z.Vertex).transpose();
  }
  // Zeros within ChartRings edges of each other are located together, in one chart: the m roots of the fitted
  // f nearest to the cluster, whose μ sum is well conditioned even when they nearly coincide.
  const int nz = static_cast<int>(zeros.size());
  std::vector<std::vector<int>> zeroDistance;
  const std::vector<int> root = ClusterZeros(this->Topology, zeros, this->Options.ChartRings, zeroDistance);
  bool allRefined = true;
  double worstConditioning = 0.0;
  int minDistance = std::numeric_limits<int>::max();
  for (int a = 0; a < nz; ++a)
  {
    if (root[a] != a)
    {
      continue;
    }
    std::vector<int> members;
    int order = 0, radius = 0;
    for (int b = 0; b < nz; ++b)
    {
      if (root[b] == a)
      {
        members.push_back(b);
        order += zeros[b].Order;
        radius = std::max(radius, zeroDistance[a][zeros[b].Vertex]);
      }
    }
    ClusterLocation cluster = this->LocateCluster(zeros, members, a, order, radius, fitColumns, phiScale);
    for (ZeroLocation& location : cluster.Located)
    {
      location.Cluster = a;
      location.Conditioning = cluster.Conditioning;
      minDistance = std::min(minDistance, location.GraphDistanceToSingular);
      ev.Zeros.push_back(location);
    }
    allRefined = allRefined && cluster.Refined;
    worstConditioning = std::max(worstConditioning, cluster.Conditioning);
    zeroSum += cluster.Contribution;
  }
  ev.Mu = this->QuadDivisor - 4.0 * zeroSum;
  ev.VertexMu = this->QuadDivisor - 4.0 * vertexSum;
  ev.Valid = true;
  // Preference: every zero located; then zeros far from the cones (where the forms are least accurate) and
  // well conditioned. Distance counts up to 2 · GradingRadius + 2 quads.
  const double reach = std::min<double>(minDistance, 2.0 * this->GradingRadius + 2.0);
  ev.Score = (allRefined ? 1e6 : 0.0) + reach / std::max(1.0, worstConditioning);
  return ev;
}

// The cluster located in a flat chart (RefineZeros), else its zeros at their vertices.
ClusterLocation FormEvaluator::LocateCluster(const std::vector<Zero>& zeros, const std::vector<int>& members,
  int first, int order, int radius, const Eigen::MatrixXcd& fitColumns, double phiScale) const
{
  ClusterLocation cluster;
  cluster.Contribution = Eigen::VectorXcd::Zero(this->G);
  if (this->Options.RefineZeros)
  {
    const int rings = this->Options.ChartRings + radius;
    cluster.Refined = this->LocateInChart(zeros[first].Vertex, rings, order, fitColumns, phiScale, cluster);
  }
  if (!cluster.Refined)
  {
    cluster.Contribution.setZero();
    cluster.Located.clear();
    for (int b : members)
    {
      cluster.Contribution += static_cast<double>(zeros[b].Order) * this->Mu.row(zeros[b].Vertex).transpose();
      ZeroLocation location;
      location.Vertex = zeros[b].Vertex;
      location.Order = zeros[b].Order;
      location.GraphDistanceToSingular = this->DistanceToSingular[zeros[b].Vertex];
      cluster.Located.push_back(location);
    }
  }
  return cluster;
}

// The `order` roots of the polynomial fit of φ nearest to the chart centre, the chart recentred (up to three
// times) on the vertex nearest to their mean; the contribution integrates the fits of ζ from the centre to each
// root. False when no flat chart exists or the roots leave it.
bool FormEvaluator::LocateInChart(int centre, int rings, int order, const Eigen::MatrixXcd& fitColumns,
  double phiScale, ClusterLocation& cluster) const
{
  const int g = this->G;
  for (int attempt = 0; attempt < 4; ++attempt)
  {
    Chart chart;
    if (!BuildChart(this->Topology, this->Analysis.IncidentQuads, this->Analysis.OnBoundary, this->VertexFaces,
          centre, rings, chart))
    {
      return false;
    }
    const int degree = std::max(this->Options.FitDegree, order + 2);
    const Eigen::MatrixXcd fits = FitPolynomials(this->Topology, chart, fitColumns, degree);
    std::vector<std::complex<double>> roots = PolynomialRoots(fits.col(0));
    std::sort(roots.begin(), roots.end(),
      [](std::complex<double> x, std::complex<double> y) { return std::abs(x) < std::abs(y); });
    const double reach = rings - 0.5;
    if (static_cast<int>(roots.size()) < order || std::abs(roots[order - 1]) > reach)
    {
      return false;
    }
    roots.resize(order);
    std::complex<double> mean = 0.0;
    for (const auto& r : roots)
    {
      mean += r / static_cast<double>(order);
    }
    int nearest = centre;
    double nearestDistance = std::abs(mean);
    for (const auto& [v, zv] : chart.Z)
    {
      if (std::abs(mean - zv) < nearestDistance - 1e-9)
      {
        nearest = v;
        nearestDistance = std::abs(mean - zv);
      }
    }
    if (nearest != centre && attempt < 3)
    {
      centre = nearest;
      continue;
    }
    cluster.Contribution = static_cast<double>(order) * this->Mu.row(centre).transpose();
    for (const auto& z0 : roots)
    {
      std::complex<double> power = z0;
      for (int j = 0; j <= degree; ++j)
      {
        cluster.Contribution += fits.row(j).rightCols(g).transpose() * (power / static_cast<double>(j + 1));
        power *= z0;
      }
      ZeroLocation location;
      location.Vertex = centre;
      location.Order = 1;
      location.Refined = true;
      location.Offset = z0;
      location.GraphDistanceToSingular = this->DistanceToSingular[centre];
      cluster.Located.push_back(location);
    }
    // Conditioning: max |f| over the mesh against max |f| on the unit circle around the cluster (|f'(z0)|
    // for a simple zero): a zero where φ is small compared with its size elsewhere moves a lot under small
    // errors of φ.
    double ring = 0.0;
    for (int k = 0; k < 16; ++k)
    {
      const std::complex<double> z = mean + std::polar(1.0, k * 6.28318530717958647692 / 16);
      std::complex<double> value = 0.0, power = 1.0;
      for (int j = 0; j <= degree; ++j)
      {
        value += fits(j, 0) * power;
        power *= z;
      }
      ring = std::max(ring, std::abs(value));
    }
    cluster.Conditioning = ring > 0.0 ? phiScale / ring : std::numeric_limits<double>::infinity();
    return true;
  }
  return false;
}

} // namespace

void ComputeAbelJacobiResidual(const SurfaceMesh& mesh, const MeshTopology& topology,
  const std::vector<std::vector<int>>& vertexFaces, const QuadAnalysisOptions& options,
  QuadMeshAnalysisResult& result)
{
  AbelJacobiResult& aj = result.AbelJacobi;
  aj.Genus = result.Genus;
  if (!options.ComputeAbelJacobi)
  {
    aj.Reason = "not requested";
    return;
  }
  if (!result.Closed || result.Components != 1 || result.Genus < 1)
  {
    aj.Reason = !result.Closed ? "the mesh has boundary"
                               : (result.Components != 1 ? "the mesh has several components" : "genus 0");
    return;
  }
  aj.TranslationSurface = TranslationForm(topology).size() != 0;
  const std::vector<std::vector<int>> cycles = CanonicalBasisWalks(mesh, topology, options);
  const QuadAnalysisOptions solverOptions = SolverOptions(options, result.Faces);
  aj.Subdivision = std::max(1, solverOptions.Subdivision);
  aj.GradingRadius = solverOptions.GradingRadius;
  QuadMetricForms solved;
  if (!SolveQuadMetricForms(mesh, topology, vertexFaces, cycles, solverOptions, solved, aj.Reason))
  {
    return;
  }
  aj.SolverVertices = solved.SolverVertices;
  aj.SolverTriangles = solved.SolverTriangles;
  const Eigen::MatrixXcd& zeta = solved.Zeta; // E × g on the quad edges
  const int g = solved.Forms.Genus;
  aj.Cycles = cycles;
  aj.Omega = solved.Forms.PeriodsB;
  aj.SymmetryError = solved.Forms.SymmetryError;

  const int nv = mesh.NumberOfPoints();
  const Eigen::MatrixXcd mu = AbelJacobiMap(topology, zeta);
  std::vector<int> singular;
  Eigen::VectorXcd quadDivisor;
  if (!DivisorImage(topology, result.Valence, options, mu, g, quadDivisor, singular, aj.Reason))
  {
    return;
  }
  const std::vector<int> distanceToSingular =
    singular.empty() ? std::vector<int>(nv, std::numeric_limits<int>::max()) : GraphDistances(topology, singular);
  aj.ShortestLatticeVector = ShortestLatticeVector(aj.Omega);

  const std::vector<Eigen::VectorXcd> candidates = CandidateForms(g, aj.CandidateNames);
  if (options.Form >= static_cast<int>(candidates.size()))
  {
    aj.Reason = "form " + std::to_string(options.Form) + " out of range (0.." +
      std::to_string(candidates.size() - 1) + ")";
    return;
  }
  const FormEvaluator evaluator(topology, mesh.Faces, vertexFaces, result, options, solverOptions.GradingRadius,
    zeta, mu, quadDivisor, distanceToSingular);
  int chosen = options.Form;
  std::vector<Evaluation> evaluations;
  for (const Eigen::VectorXcd& c : candidates)
  {
    evaluations.push_back(evaluator.Evaluate(c));
    const Evaluation& ev = evaluations.back();
    aj.CandidateResiduals.push_back(
      ev.Valid ? LatticeDistance(aj.Omega, ev.Mu, nullptr) / aj.ShortestLatticeVector
               : std::numeric_limits<double>::quiet_NaN());
  }
  if (chosen < 0)
  {
    double best = -2.0;
    for (size_t i = 0; i < evaluations.size(); ++i)
    {
      if (evaluations[i].Valid && evaluations[i].Score > best)
      {
        best = evaluations[i].Score;
        chosen = static_cast<int>(i);
      }
    }
  }
  if (chosen < 0 || !evaluations[chosen].Valid)
  {
    aj.Reason = "the zeros of the holomorphic forms do not add up to 2g - 2";
    return;
  }
  const Evaluation& ev = evaluations[chosen];
  aj.FormIndex = chosen;
  aj.FormName = aj.CandidateNames[chosen];
  aj.FormCoefficients = candidates[chosen];
  aj.Zeros = ev.Zeros;
  aj.Mu = ev.Mu;
  aj.Distance = LatticeDistance(aj.Omega, ev.Mu, &aj.Reduced);
  aj.Residual = aj.Distance / aj.ShortestLatticeVector;
  aj.VertexResidual = LatticeDistance(aj.Omega, ev.VertexMu, nullptr) / aj.ShortestLatticeVector;
  aj.Computed = true;
}

} // namespace cm
