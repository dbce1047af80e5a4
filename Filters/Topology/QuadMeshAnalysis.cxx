#include "QuadMeshAnalysis.h"

#include "MeshValidation.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <sstream>

namespace cm
{
namespace
{

constexpr double HalfPi = 1.57079632679489661923;

double AngleAt(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d u = a - p, v = b - p;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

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

// A flat chart of the quad-mesh metric around a vertex: the faces incident to the vertices within ChartRings − 1
// edges, developed in the plane with every quad a unit square (counterclockwise faces → counterclockwise squares).
struct Chart
{
  std::map<int, std::complex<double>> Z; // vertex → coordinate, centre at 0
  std::vector<int> Edges;
};

bool BuildChart(const MeshTopology& topology, const std::vector<int>& incidentQuads,
  const std::vector<char>& onBoundary, const std::vector<std::vector<int>>& vertexFaces, int centre, int rings,
  Chart& chart)
{
  // Inner vertices: within rings − 1 edges; each must be a regular interior vertex (the chart is then flat).
  std::map<int, int> depth{ { centre, 0 } };
  std::vector<int> frontier{ centre };
  for (int r = 1; r < rings; ++r)
  {
    std::vector<int> next;
    for (int u : frontier)
    {
      for (int i = 0; i < topology.VertexDegree(u); ++i)
      {
        const auto& ends = topology.EdgeVertices(topology.VertexEdge(u, i));
        const int w = ends[0] == u ? ends[1] : ends[0];
        if (depth.emplace(w, r).second)
        {
          next.push_back(w);
        }
      }
    }
    frontier = next;
  }
  std::vector<int> faces;
  for (const auto& [v, d] : depth)
  {
    if (onBoundary[v] || topology.VertexDegree(v) != 4 || incidentQuads[v] != 4)
    {
      return false;
    }
    faces.insert(faces.end(), vertexFaces[v].begin(), vertexFaces[v].end());
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  const FaceList& list = topology.GetFaces();
  std::map<int, bool> placed;
  for (int f : faces)
  {
    placed[f] = false;
  }
  // Seed: a face of the centre, its corner at the centre placed at 0 with the next edge along +x.
  const int seed = vertexFaces[centre].front();
  int c0 = 0;
  while (list.Vertex(seed, c0) != centre)
  {
    ++c0;
  }
  const std::complex<double> square[4] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  for (int i = 0; i < 4; ++i)
  {
    chart.Z[list.Vertex(seed, (c0 + i) % 4)] = square[i];
  }
  placed[seed] = true;
  std::queue<int> queue;
  queue.push(seed);
  const std::complex<double> I(0.0, 1.0);
  while (!queue.empty())
  {
    const int f = queue.front();
    queue.pop();
    for (int c = 0; c < 4; ++c)
    {
      const int e = topology.FaceEdge(f, c);
      for (int s = 0; s < topology.NumberOfEdgeSides(e); ++s)
      {
        const EdgeSide& side = topology.GetEdgeSide(e, s);
        auto it = placed.find(side.Face);
        if (side.Face == f || it == placed.end() || it->second)
        {
          continue;
        }
        // Face g traverses the edge from p to q (its corners k, k+1); the square continues to the left of p→q.
        const int g = side.Face, k = side.Corner;
        const int p = list.Vertex(g, k), q = list.Vertex(g, (k + 1) % 4);
        const std::complex<double> zp = chart.Z.at(p), zq = chart.Z.at(q);
        const std::complex<double> step = I * (zq - zp);
        const int r = list.Vertex(g, (k + 2) % 4), t = list.Vertex(g, (k + 3) % 4);
        const std::complex<double> zr = zq + step, zt = zp + step;
        for (auto [v, z] : { std::make_pair(r, zr), std::make_pair(t, zt) })
        {
          auto known = chart.Z.find(v);
          if (known == chart.Z.end())
          {
            chart.Z[v] = z;
          }
          else if (std::abs(known->second - z) > 1e-9)
          {
            return false; // not a flat simply connected patch
          }
        }
        it->second = true;
        queue.push(g);
      }
    }
  }
  for (int f : faces)
  {
    if (!placed[f])
    {
      return false;
    }
    for (int c = 0; c < 4; ++c)
    {
      chart.Edges.push_back(topology.FaceEdge(f, c));
    }
  }
  std::sort(chart.Edges.begin(), chart.Edges.end());
  chart.Edges.erase(std::unique(chart.Edges.begin(), chart.Edges.end()), chart.Edges.end());
  return true;
}

// Least-squares fit of polynomials f(z) = Σ_j c_j z^j (degree `degree`) to edge integrals ∫_e f dz of the
// columns of `cochains` (E × n complex) over the chart's edges; returns (degree+1) × n coefficients.
Eigen::MatrixXcd FitPolynomials(
  const MeshTopology& topology, const Chart& chart, const Eigen::MatrixXcd& cochains, int degree)
{
  const int rows = static_cast<int>(chart.Edges.size());
  Eigen::MatrixXcd M(rows, degree + 1);
  Eigen::MatrixXcd rhs(rows, cochains.cols());
  for (int r = 0; r < rows; ++r)
  {
    const int e = chart.Edges[r];
    const auto& ends = topology.EdgeVertices(e);
    const std::complex<double> za = chart.Z.at(ends[0]), zb = chart.Z.at(ends[1]);
    std::complex<double> pa = za, pb = zb;
    for (int j = 0; j <= degree; ++j)
    {
      M(r, j) = (pb - pa) / static_cast<double>(j + 1);
      pa *= za;
      pb *= zb;
    }
    rhs.row(r) = cochains.row(e);
  }
  return M.colPivHouseholderQr().solve(rhs);
}

std::vector<std::complex<double>> PolynomialRoots(const Eigen::VectorXcd& c)
{
  int degree = static_cast<int>(c.size()) - 1;
  const double scale = c.cwiseAbs().maxCoeff();
  while (degree > 0 && std::abs(c(degree)) <= 1e-12 * scale)
  {
    --degree;
  }
  std::vector<std::complex<double>> roots;
  if (degree < 1)
  {
    return roots;
  }
  Eigen::MatrixXcd companion = Eigen::MatrixXcd::Zero(degree, degree);
  for (int i = 1; i < degree; ++i)
  {
    companion(i, i - 1) = 1.0;
  }
  for (int i = 0; i < degree; ++i)
  {
    companion(i, degree - 1) = -c(i) / c(degree);
  }
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(companion, false);
  for (int i = 0; i < degree; ++i)
  {
    roots.push_back(solver.eigenvalues()(i));
  }
  return roots;
}

std::string FormLabel(int i)
{
  return "zeta" + std::to_string(i + 1);
}

} // namespace

double LatticeDistance(const Eigen::MatrixXcd& omega, const Eigen::VectorXcd& mu, Eigen::VectorXcd* reduced)
{
  const int g = static_cast<int>(omega.rows());
  const Eigen::MatrixXd X = omega.real();
  const Eigen::MatrixXd Y = 0.5 * (omega.imag() + omega.imag().transpose());
  const Eigen::MatrixXd Yinv = Y.inverse();
  auto norm = [&](const Eigen::VectorXcd& z)
  {
    const Eigen::VectorXd re = z.real(), im = z.imag();
    return std::sqrt(std::max(0.0, re.dot(Yinv * re) + im.dot(Yinv * im)));
  };
  // μ = m + Ω n with real m, n; then search the integer points around (round m, round n).
  const Eigen::VectorXd n = Y.ldlt().solve(mu.imag());
  const int reach = g <= 3 ? 1 : 0;
  int count = 1;
  for (int i = 0; i < g; ++i)
  {
    count *= 2 * reach + 1;
  }
  double best = std::numeric_limits<double>::infinity();
  Eigen::VectorXcd bestReduced = mu;
  for (int bi = 0; bi < count; ++bi)
  {
    Eigen::VectorXd b(g);
    int code = bi;
    for (int i = 0; i < g; ++i)
    {
      b(i) = std::round(n(i)) + (code % (2 * reach + 1)) - reach;
      code /= 2 * reach + 1;
    }
    const Eigen::VectorXcd rest = mu - omega * b.cast<std::complex<double>>();
    const Eigen::VectorXd m = rest.real();
    for (int ai = 0; ai < std::max(count, 1); ++ai)
    {
      Eigen::VectorXd a(g);
      int acode = ai;
      for (int i = 0; i < g; ++i)
      {
        a(i) = std::round(m(i)) + (acode % (2 * reach + 1)) - reach;
        acode /= 2 * reach + 1;
      }
      const Eigen::VectorXcd r = rest - a.cast<std::complex<double>>();
      const double d = norm(r);
      if (d < best)
      {
        best = d;
        bestReduced = r;
      }
    }
  }
  (void)X;
  if (reduced)
  {
    *reduced = bestReduced;
  }
  return best;
}

double ShortestLatticeVector(const Eigen::MatrixXcd& omega)
{
  const int g = static_cast<int>(omega.rows());
  const Eigen::MatrixXd Y = 0.5 * (omega.imag() + omega.imag().transpose());
  const Eigen::MatrixXd Yinv = Y.inverse();
  double best = std::numeric_limits<double>::infinity();
  auto consider = [&](const Eigen::VectorXd& coefficients)
  {
    const Eigen::VectorXcd z = coefficients.head(g).cast<std::complex<double>>() +
      omega * coefficients.tail(g).cast<std::complex<double>>();
    const Eigen::VectorXd re = z.real(), im = z.imag();
    best = std::min(best, std::sqrt(std::max(0.0, re.dot(Yinv * re) + im.dot(Yinv * im))));
  };
  if (g <= 3)
  {
    // Every coefficient vector in a box (|c| ≤ 3 for g ≤ 2, ≤ 2 for g = 3).
    const int bound = g <= 2 ? 3 : 2;
    const int base = 2 * bound + 1;
    long long count = 1;
    for (int i = 0; i < 2 * g; ++i)
    {
      count *= base;
    }
    for (long long code = 0; code < count; ++code)
    {
      long long c = code;
      Eigen::VectorXd coefficients(2 * g);
      for (int i = 0; i < 2 * g; ++i)
      {
        coefficients(i) = static_cast<double>(c % base - bound);
        c /= base;
      }
      if (coefficients.cwiseAbs().maxCoeff() > 0.0)
      {
        consider(coefficients);
      }
    }
    return best;
  }
  // Higher genus: vectors with at most two non-zero coefficients in −2..2 (an upper bound on the minimum).
  for (int i = 0; i < 2 * g; ++i)
  {
    for (int j = i; j < 2 * g; ++j)
    {
      for (int ci = -2; ci <= 2; ++ci)
      {
        for (int cj = -2; cj <= 2; ++cj)
        {
          Eigen::VectorXd coefficients = Eigen::VectorXd::Zero(2 * g);
          coefficients(i) += ci;
          coefficients(j) += cj;
          if (coefficients.cwiseAbs().maxCoeff() > 0.0)
          {
            consider(coefficients);
          }
        }
      }
    }
  }
  return best;
}

SurfaceMesh RefineQuads(const SurfaceMesh& quads)
{
  const MeshTopology topology(quads.NumberOfPoints(), quads.Faces);
  SurfaceMesh fine;
  fine.Points = quads.Points;
  const int n = quads.NumberOfPoints();
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    const auto& ends = topology.EdgeVertices(e);
    fine.Points.push_back(0.5 * (quads.Points[ends[0]] + quads.Points[ends[1]]));
  }
  for (int f = 0; f < quads.NumberOfFaces(); ++f)
  {
    const int degree = quads.Faces.Degree(f);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int c = 0; c < degree; ++c)
    {
      centre += quads.Points[quads.Faces.Vertex(f, c)];
    }
    const int centreId = static_cast<int>(fine.Points.size());
    fine.Points.push_back(centre / degree);
    for (int c = 0; c < degree; ++c)
    {
      const int v = quads.Faces.Vertex(f, c);
      const int next = n + topology.FaceEdge(f, c);
      const int prev = n + topology.FaceEdge(f, (c + degree - 1) % degree);
      fine.Faces.Add({ v, next, centreId, prev });
    }
  }
  return fine;
}

bool AnalyzeQuadMesh(const SurfaceMesh& mesh, const QuadAnalysisOptions& options, QuadMeshAnalysisResult& result,
  std::string& error)
{
  result = QuadMeshAnalysisResult();
  ValidationOptions validation;
  validation.Faces = RequiredFaces::Quads;
  validation.RequireClosed = false;
  validation.RequireSingleComponent = false;
  const ValidationReport report = ValidateSurface(mesh, validation);
  if (report.HasErrors() || !report.Topology)
  {
    error = report.ErrorMessage();
    if (error.empty())
    {
      error = "invalid quad mesh";
    }
    return false;
  }
  const MeshTopology& topology = *report.Topology;
  const FaceList& faces = mesh.Faces;
  const int nv = mesh.NumberOfPoints();
  result.Vertices = topology.NumberOfUsedVertices();
  result.Edges = topology.NumberOfEdges();
  result.Faces = topology.NumberOfFaces();
  result.EulerCharacteristic = topology.EulerCharacteristic();
  result.BoundaryLoops = static_cast<int>(topology.BoundaryLoops().size());
  result.Components = topology.NumberOfComponents();
  result.Genus = report.Summary.Genus();
  result.Closed = result.BoundaryLoops == 0;

  result.Valence.assign(nv, 0);
  result.IncidentQuads.assign(nv, 0);
  result.OnBoundary.assign(nv, 0);
  result.Curvature.assign(nv, 0.0);
  result.Index.assign(nv, 0);
  result.CornerType.assign(nv, -1);
  result.CornerAngle.assign(nv, 0.0);
  std::vector<std::vector<int>> vertexFaces(nv);
  std::vector<int> vertexComponent(nv, -1);
  for (int f = 0; f < faces.Size(); ++f)
  {
    for (int c = 0; c < 4; ++c)
    {
      const int v = faces.Vertex(f, c);
      ++result.IncidentQuads[v];
      vertexFaces[v].push_back(f);
      vertexComponent[v] = topology.FaceComponent(f);
    }
  }
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    if (topology.IsBoundaryEdge(e))
    {
      result.OnBoundary[topology.EdgeVertices(e)[0]] = 1;
      result.OnBoundary[topology.EdgeVertices(e)[1]] = 1;
    }
  }
  for (int f = 0; f < faces.Size(); ++f)
  {
    for (int c = 0; c < 4; ++c)
    {
      const int v = faces.Vertex(f, c);
      if (result.OnBoundary[v])
      {
        result.CornerAngle[v] += AngleAt(mesh.Points[v], mesh.Points[faces.Vertex(f, (c + 1) % 4)],
          mesh.Points[faces.Vertex(f, (c + 3) % 4)]);
      }
    }
  }

  // Per component: χ and boundary loops, for the IMR 2017 formula.
  const int nc = topology.NumberOfComponents();
  std::vector<int> compV(nc, 0), compE(nc, 0), compF(nc, 0), compLoops(nc, 0);
  std::vector<BoundaryRegionResult> regions(nc);
  for (int f = 0; f < faces.Size(); ++f)
  {
    ++compF[topology.FaceComponent(f)];
  }
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    ++compE[topology.FaceComponent(topology.GetEdgeSide(e, 0).Face)];
  }
  for (const auto& loop : topology.BoundaryLoops())
  {
    if (!loop.empty())
    {
      ++compLoops[vertexComponent[loop.front()]];
    }
  }

  int gaussBonnet = 0;
  result.Colorable = true;
  for (int v = 0; v < nv; ++v)
  {
    if (!topology.IsVertexUsed(v))
    {
      continue;
    }
    const int k = topology.VertexDegree(v);
    const int q = result.IncidentQuads[v];
    const int comp = vertexComponent[v];
    result.Valence[v] = k;
    ++result.ValenceHistogram[k];
    ++compV[comp];
    if (result.OnBoundary[v])
    {
      const int type = static_cast<int>(std::lround(result.CornerAngle[v] / HalfPi));
      result.CornerType[v] = type;
      result.Curvature[v] = HalfPi * (2 - q);
      result.Index[v] = q - type;
      gaussBonnet += 2 - q;
      regions[comp].Predicted += 2 - type;
      regions[comp].BoundaryIndexSum += q - type;
      regions[comp].Corners += type != 2 ? 1 : 0;
      regions[comp].MismatchedCorners += q != type ? 1 : 0;
    }
    else
    {
      result.Curvature[v] = HalfPi * (4 - k);
      result.Index[v] = k - 4;
      gaussBonnet += 4 - k;
      regions[comp].Found += k - 4;
      result.Colorable = result.Colorable && k % 2 == 0;
    }
  }
  result.GaussBonnetResidual = gaussBonnet - 4 * result.EulerCharacteristic;
  for (int c = 0; c < nc; ++c)
  {
    if (compLoops[c] == 0)
    {
      continue;
    }
    BoundaryRegionResult region = regions[c];
    region.Component = c;
    region.EulerCharacteristic = compV[c] - compE[c] + compF[c];
    region.BoundaryLoops = compLoops[c];
    region.Predicted += -4 * region.EulerCharacteristic;
    result.BoundaryRegions.push_back(region);
  }

  // Bipartite: BFS 2-colouring of the vertex graph.
  result.Bipartite = true;
  result.VertexColor.assign(nv, -1);
  for (int s = 0; s < nv; ++s)
  {
    if (!topology.IsVertexUsed(s) || result.VertexColor[s] >= 0)
    {
      continue;
    }
    result.VertexColor[s] = 0;
    std::queue<int> queue;
    queue.push(s);
    while (!queue.empty())
    {
      const int u = queue.front();
      queue.pop();
      for (int i = 0; i < topology.VertexDegree(u); ++i)
      {
        const auto& ends = topology.EdgeVertices(topology.VertexEdge(u, i));
        const int w = ends[0] == u ? ends[1] : ends[0];
        if (result.VertexColor[w] < 0)
        {
          result.VertexColor[w] = 1 - result.VertexColor[u];
          queue.push(w);
        }
        else if (result.VertexColor[w] == result.VertexColor[u])
        {
          result.Bipartite = false;
        }
      }
    }
  }

  // Abel–Jacobi residual on the quad-mesh metric.
  AbelJacobiResult& aj = result.AbelJacobi;
  aj.Genus = result.Genus;
  if (!options.ComputeAbelJacobi)
  {
    aj.Reason = "not requested";
    return true;
  }
  if (!result.Closed || result.Components != 1 || result.Genus < 1)
  {
    aj.Reason = !result.Closed ? "the mesh has boundary"
                               : (result.Components != 1 ? "the mesh has several components" : "genus 0");
    return true;
  }
  HolomorphicFormsOptions formOptions;
  formOptions.HodgeStar = options.HodgeStar;
  formOptions.EdgeWeights = Eigen::VectorXd::Ones(topology.NumberOfEdges());
  HolomorphicForms forms;
  std::string formError;
  if (!ComputeHolomorphicForms(mesh, topology, formOptions, forms, formError))
  {
    aj.Reason = "holomorphic forms failed: " + formError;
    return true;
  }
  const int g = forms.Genus;
  aj.Omega = forms.PeriodsB;
  aj.SymmetryError = forms.SymmetryError;
  const std::complex<double> I(0.0, 1.0);
  const Eigen::MatrixXcd zeta =
    forms.HolomorphicReal.cast<std::complex<double>>() + I * forms.HolomorphicImag.cast<std::complex<double>>();

  // μ(v) = ∫_{root}^{v} ζ along a BFS tree.
  std::vector<int> parentEdge(nv, -1);
  Eigen::MatrixXcd mu = Eigen::MatrixXcd::Zero(nv, g);
  {
    int root = 0;
    while (!topology.IsVertexUsed(root))
    {
      ++root;
    }
    std::vector<char> seen(nv, 0);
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
  }
  std::vector<int> singular;
  Eigen::VectorXcd quadDivisor = Eigen::VectorXcd::Zero(g);
  for (int v = 0; v < nv; ++v)
  {
    if (topology.IsVertexUsed(v) && result.Valence[v] != 4)
    {
      singular.push_back(v);
      quadDivisor += static_cast<double>(result.Valence[v] - 4) * mu.row(v).transpose();
    }
  }
  const std::vector<int> distanceToSingular =
    singular.empty() ? std::vector<int>(nv, std::numeric_limits<int>::max()) : GraphDistances(topology, singular);
  aj.ShortestLatticeVector = ShortestLatticeVector(aj.Omega);

  // Candidate forms.
  std::vector<Eigen::VectorXcd> candidates;
  for (int i = 0; i < g; ++i)
  {
    candidates.push_back(Eigen::VectorXcd::Unit(g, i));
    aj.CandidateNames.push_back(FormLabel(i));
  }
  for (int i = 0; i < g; ++i)
  {
    for (int j = i + 1; j < g; ++j)
    {
      const std::complex<double> factors[4] = { 1.0, -1.0, I, -I };
      const char* names[4] = { "+", "-", "+i*", "-i*" };
      for (int s = 0; s < 4; ++s)
      {
        Eigen::VectorXcd c = Eigen::VectorXcd::Unit(g, i);
        c(j) = factors[s];
        candidates.push_back(c);
        aj.CandidateNames.push_back(FormLabel(i) + names[s] + FormLabel(j));
      }
    }
  }
  if (options.Form >= static_cast<int>(candidates.size()))
  {
    aj.Reason = "form " + std::to_string(options.Form) + " out of range (0.." +
      std::to_string(candidates.size() - 1) + ")";
    return true;
  }

  struct Evaluation
  {
    std::vector<ZeroLocation> Zeros;
    Eigen::VectorXcd Mu, VertexMu;
    double Score = -1.0;
    bool Valid = false;
  };
  auto evaluate = [&](const Eigen::VectorXcd& coefficients)
  {
    Evaluation ev;
    const Eigen::VectorXcd phi = zeta * coefficients;
    std::vector<Zero> zeros = ZerosOfForm(topology, phi.real());
    // Zeros inside a quad: the edge values of Re φ, in the face's order, change sign 4 times (index 1 − 4/2).
    // They are located from a chart around the face's first vertex (the root nearest to it).
    const Eigen::VectorXd re = phi.real();
    for (int f = 0; f < faces.Size(); ++f)
    {
      int changes = 0;
      for (int c = 0; c < 4; ++c)
      {
        const double a = topology.FaceEdgeSign(f, c) * re(topology.FaceEdge(f, c));
        const double b = topology.FaceEdgeSign(f, (c + 1) % 4) * re(topology.FaceEdge(f, (c + 1) % 4));
        changes += (a > 0) != (b > 0) ? 1 : 0;
      }
      if (changes == 4)
      {
        zeros.push_back({ faces.Vertex(f, 0), 1 });
      }
    }
    int total = 0;
    for (const Zero& z : zeros)
    {
      total += z.Order;
    }
    if (total != 2 * g - 2)
    {
      return ev;
    }
    Eigen::MatrixXcd fitColumns(topology.NumberOfEdges(), g + 1);
    fitColumns.col(0) = phi;
    fitColumns.rightCols(g) = zeta;
    Eigen::VectorXcd zeroSum = Eigen::VectorXcd::Zero(g), vertexSum = Eigen::VectorXcd::Zero(g);
    bool allRefined = true, allSimple = true;
    int minDistance = std::numeric_limits<int>::max();
    std::vector<int> zeroVertices;
    for (const Zero& z : zeros)
    {
      ZeroLocation location;
      location.Vertex = z.Vertex;
      location.Order = z.Order;
      location.GraphDistanceToSingular = distanceToSingular[z.Vertex];
      const Eigen::VectorXcd atVertex = mu.row(z.Vertex).transpose();
      vertexSum += static_cast<double>(z.Order) * atVertex;
      Eigen::VectorXcd contribution = static_cast<double>(z.Order) * atVertex;
      // Locate the zero in a flat chart; when the root lies nearer another chart vertex, re-centre the chart
      // there (up to 3 times) so the fit is used near its centre.
      int centre = z.Vertex;
      for (int attempt = 0; options.RefineZeros && attempt < 4; ++attempt)
      {
        Chart chart;
        if (!BuildChart(
              topology, result.IncidentQuads, result.OnBoundary, vertexFaces, centre, options.ChartRings, chart))
        {
          break;
        }
        const int degree = std::max(options.FitDegree, z.Order);
        const Eigen::MatrixXcd fits = FitPolynomials(topology, chart, fitColumns, degree);
        std::vector<std::complex<double>> roots = PolynomialRoots(fits.col(0));
        std::sort(roots.begin(), roots.end(),
          [](std::complex<double> a, std::complex<double> b) { return std::abs(a) < std::abs(b); });
        const double reach = options.ChartRings - 0.5;
        if (static_cast<int>(roots.size()) < z.Order || std::abs(roots[z.Order - 1]) > reach)
        {
          break;
        }
        std::complex<double> mean = 0.0;
        for (int r = 0; r < z.Order; ++r)
        {
          mean += roots[r] / static_cast<double>(z.Order);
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
        const Eigen::VectorXcd atCentre = mu.row(centre).transpose();
        contribution = static_cast<double>(z.Order) * atCentre;
        for (int r = 0; r < z.Order; ++r)
        {
          const std::complex<double> z0 = roots[r];
          std::complex<double> power = z0;
          for (int j = 0; j <= degree; ++j)
          {
            contribution += fits.row(j).rightCols(g).transpose() * (power / static_cast<double>(j + 1));
            power *= z0;
          }
        }
        location.Vertex = centre;
        location.Refined = true;
        location.Offset = mean;
        location.GraphDistanceToSingular = distanceToSingular[centre];
        break;
      }
      allRefined = allRefined && location.Refined;
      allSimple = allSimple && z.Order == 1;
      minDistance = std::min(minDistance, location.GraphDistanceToSingular);
      zeroVertices.push_back(z.Vertex);
      zeroSum += contribution;
      ev.Zeros.push_back(location);
    }
    // Distance between zeros (graph), halved: zeros close to each other are hard to separate.
    if (zeroVertices.size() > 1)
    {
      for (size_t a = 0; a < zeroVertices.size(); ++a)
      {
        const std::vector<int> d = GraphDistances(topology, { zeroVertices[a] });
        for (size_t b = a + 1; b < zeroVertices.size(); ++b)
        {
          minDistance = std::min(minDistance, d[zeroVertices[b]] / 2);
        }
      }
    }
    ev.Mu = quadDivisor - 4.0 * zeroSum;
    ev.VertexMu = quadDivisor - 4.0 * vertexSum;
    ev.Valid = true;
    ev.Score = (allRefined && allSimple ? 1e6 : 0.0) + std::min(minDistance, 1000000 - 1);
    return ev;
  };

  int chosen = options.Form;
  std::vector<Evaluation> evaluations;
  for (const Eigen::VectorXcd& c : candidates)
  {
    evaluations.push_back(evaluate(c));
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
    return true;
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
  return true;
}

} // namespace cm
