#include "ConePlacement.h"

#include "ConeMetricSteps.h"
#include "Timing.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <map>

namespace cm
{
namespace
{

// The state of the greedy placement: the flat (or partly flat) metric of the cones placed so far.
struct Placer
{
  const SurfaceMesh& Mesh;
  const ConePlacementOptions& Options;
  ConePlacement& Result;
  std::vector<double> VertexArea;
  std::vector<char> Used;
  double Area = 0.0;
  double Separation = 0.0;
  /// The input's normalised holomorphic forms as one complex edge cochain (genus ≥ 1, for the Abel–Jacobi moves).
  Eigen::MatrixXcd Zeta;
  int Index = 0; // Σ (4 − k) over the cones
  const MeshTopology* Topology = nullptr;
  /// Per cone vertex: the flat-metric distance of every vertex from it up to Separation (beyond: infinity), for
  /// the current u; cleared by every solve.
  mutable std::map<int, std::vector<double>> Balls;
  /// The factor that every solve's Newton steps start from (ConeMetricSteps.h).
  NewtonWorkspace Newton;
  /// Per vertex its widest input angle (OpenStar).
  std::vector<double> Widest;

  // Whether a cone of this valence may sit at v: ConePlacementOptions::OpenConeStars (a cone of valence k ≥ 5
  // multiplies the angles at its vertex by k/4 in the quads' charts; see MoveConesToOpenStars).
  bool OpenStar(int v, int valence) const
  {
    return valence < 5 || !Options.OpenConeStars || Widest.empty() || Widest[v] <= 1.5 * 4.0 * M_PI / valence;
  }

  void MeasureWidestAngles(const MeshTopology& topology)
  {
    const FaceList& faces = topology.GetFaces();
    Widest.assign(topology.NumberOfVertices(), 0.0);
    for (int f = 0; f < topology.NumberOfFaces(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        const int v = faces.Vertex(f, c);
        const Eigen::Vector3d a = Mesh.Points[faces.Vertex(f, (c + 1) % 3)] - Mesh.Points[v];
        const Eigen::Vector3d b = Mesh.Points[faces.Vertex(f, (c + 2) % 3)] - Mesh.Points[v];
        Widest[v] = std::max(Widest[v], std::atan2(a.cross(b).norm(), a.dot(b)));
      }
    }
  }

  Placer(const SurfaceMesh& mesh, const ConePlacementOptions& options, ConePlacement& result)
    : Mesh(mesh)
    , Options(options)
    , Result(result)
  {
  }

  void MeasureAreas(const IntrinsicTriangulation& triangulation)
  {
    VertexArea.assign(triangulation.NumberOfVertices(), 0.0);
    Used.assign(triangulation.NumberOfVertices(), 0);
    for (int f = 0; f < triangulation.NumberOfFaces(); ++f)
    {
      const double third = triangulation.FaceArea(f) / 3.0;
      int h = triangulation.FaceHalfedge(f);
      for (int corner = 0; corner < 3; ++corner, h = triangulation.Next(h))
      {
        VertexArea[triangulation.Tail(h)] += third;
        Used[triangulation.Tail(h)] = 1;
      }
      Area += 3.0 * third;
    }
    Separation = Options.MinSeparation * std::sqrt(Area);
  }

  // Cones get k π/2; the curvature 2πχ − Σ (π/2)(4 − k) that no cone carries is spread over the rest by area.
  bool Solve(int eulerCharacteristic, std::string& error)
  {
    const int n = static_cast<int>(VertexArea.size());
    std::vector<char> isCone(n, 0);
    double coneArea = 0.0;
    for (const Cone& cone : Result.Cones)
    {
      isCone[cone.Vertex] = 1;
      coneArea += VertexArea[cone.Vertex];
    }
    const double remaining = 2.0 * M_PI * eulerCharacteristic - 0.5 * M_PI * Index;
    Eigen::VectorXd theta = Eigen::VectorXd::Zero(n);
    for (int v = 0; v < n; ++v)
    {
      theta[v] = Used[v] ? 2.0 * M_PI - remaining * VertexArea[v] / (Area - coneArea) : 0.0;
    }
    for (const Cone& cone : Result.Cones)
    {
      theta[cone.Vertex] = 0.5 * M_PI * cone.Valence;
    }
    ++Result.Solves;
    Balls.clear();
    return SolveConformalFactor(*Result.Metric.Triangulation, theta, Options.Metric, Result.Metric, error, &Newton);
  }

  // Whether v is at least `distance` from the cone at vertex `cone`: in the flat metric e^{2u} g (normalised to
  // the input's area: grid steps are its lengths, and a cone of angle 4π shrinks its surroundings), measured by
  // Dijkstra along the edges with lengths |x_i − x_j| e^{(u_i + u_j)/2}; or in R³ (SeparationInFlatMetric off).
  bool Apart(int cone, int v, double distance) const
  {
    if (!Options.SeparationInFlatMetric || !Topology || Result.Metric.U.size() != static_cast<Eigen::Index>(Used.size()))
    {
      return (Mesh.Points[v] - Mesh.Points[cone]).norm() >= distance;
    }
    auto [it, inserted] = Balls.emplace(cone, std::vector<double>());
    if (inserted)
    {
      const Eigen::VectorXd& u = Result.Metric.U;
      double flatArea = 0.0;
      for (size_t w = 0; w < Used.size(); ++w)
      {
        flatArea += VertexArea[w] * std::exp(2.0 * u[w]);
      }
      const double shift = 0.5 * std::log(flatArea / Area);
      std::vector<double>& d = it->second;
      d.assign(Used.size(), std::numeric_limits<double>::infinity());
      d[cone] = 0.0;
      std::vector<std::pair<double, int>> heap{ { 0.0, cone } };
      while (!heap.empty())
      {
        std::pop_heap(heap.begin(), heap.end(), std::greater<>());
        const auto [dv, a] = heap.back();
        heap.pop_back();
        if (dv > d[a] || dv > Separation)
        {
          continue;
        }
        for (int i = 0; i < Topology->VertexDegree(a); ++i)
        {
          const auto& ends = Topology->EdgeVertices(Topology->VertexEdge(a, i));
          const int b = ends[0] == a ? ends[1] : ends[0];
          const double length = (Mesh.Points[a] - Mesh.Points[b]).norm() * std::exp(0.5 * (u[a] + u[b]) - shift);
          if (dv + length < d[b])
          {
            d[b] = dv + length;
            heap.push_back({ d[b], b });
            std::push_heap(heap.begin(), heap.end(), std::greater<>());
          }
        }
      }
    }
    return it->second[v] >= distance;
  }

  // The vertex of smallest (or largest) u that is at least Separation from every cone; -1 when there is none.
  int Extreme(bool largest) const
  {
    const Eigen::VectorXd& u = Result.Metric.U;
    int best = -1;
    for (int v = 0; v < static_cast<int>(Used.size()); ++v)
    {
      if (!Used[v] || (best >= 0 && (largest ? u[v] <= u[best] : u[v] >= u[best])))
      {
        continue;
      }
      bool far = true;
      for (const Cone& cone : Result.Cones)
      {
        far = far && Apart(cone.Vertex, v, Separation);
      }
      best = far ? v : best;
    }
    return best;
  }

  // ln(e^{2u} at the 95th area percentile / at the 5th), away from the cones: u has a logarithmic pole at every
  // cone, so the vertices within half the separation of one are left out, and the percentiles keep a few
  // extreme vertices from deciding (the greedy improves the bulk of the surface, not one vertex).
  double Spread() const
  {
    const Eigen::VectorXd& u = Result.Metric.U;
    std::vector<std::pair<double, double>> values; // (u, area)
    double total = 0.0;
    for (int v = 0; v < static_cast<int>(Used.size()); ++v)
    {
      bool far = Used[v];
      for (const Cone& cone : Result.Cones)
      {
        far = far && Apart(cone.Vertex, v, 0.5 * Separation);
      }
      if (far)
      {
        values.emplace_back(u[v], VertexArea[v]);
        total += VertexArea[v];
      }
    }
    if (values.empty())
    {
      return 0.0;
    }
    std::sort(values.begin(), values.end());
    double low = values.front().first, high = values.back().first, below = 0.0;
    bool lowFound = false;
    for (const auto& [value, area] : values)
    {
      below += area;
      if (!lowFound && below >= 0.05 * total)
      {
        low = value;
        lowFound = true;
      }
      if (below >= 0.95 * total)
      {
        high = value;
        break;
      }
    }
    return 2.0 * (high - low);
  }

  bool Add(int vertex, int valence, std::string& error)
  {
    if (vertex < 0)
    {
      error = "no vertex is MinSeparation (" + std::to_string(Options.MinSeparation) +
        " × √area) away from the " + std::to_string(Result.Cones.size()) + " cones placed: lower MinSeparation";
      return false;
    }
    Result.Cones.push_back({ vertex, valence });
    Index += 4 - valence;
    return true;
  }
};

// Coefficients of the forms at vertex v in a tangent chart z = x + i y (e1, e2, normal positively oriented):
// ζ_k(t) ≈ a_k t + b_k t̄ fitted on the edges at v (b ≈ 0 for holomorphic forms, kept so that nothing is assumed
// about the chart's orientation).
struct LocalForms
{
  Eigen::Vector3d E1, E2;
  Eigen::VectorXcd A, B;
};

LocalForms FitLocalForms(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::MatrixXcd& zeta, int v)
{
  LocalForms local;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  const int degree = topology.VertexDegree(v);
  for (int i = 0; i < degree; ++i)
  {
    const int e = topology.VertexEdge(v, i);
    for (int f : { topology.LeftFace(e), topology.RightFace(e) })
    {
      if (f >= 0)
      {
        const auto t = Triangle(mesh, f);
        normal += (mesh.Points[t[1]] - mesh.Points[t[0]]).cross(mesh.Points[t[2]] - mesh.Points[t[0]]);
      }
    }
  }
  normal.normalize();
  local.E1 = normal.unitOrthogonal();
  local.E2 = normal.cross(local.E1);
  Eigen::MatrixXcd chart(degree, 2), values(degree, zeta.cols());
  for (int i = 0; i < degree; ++i)
  {
    const int e = topology.VertexEdge(v, i);
    const auto& ends = topology.EdgeVertices(e);
    const int w = ends[0] == v ? ends[1] : ends[0];
    const double sign = ends[0] == v ? 1.0 : -1.0;
    const Eigen::Vector3d d = mesh.Points[w] - mesh.Points[v];
    const std::complex<double> t(d.dot(local.E1), d.dot(local.E2));
    chart(i, 0) = t;
    chart(i, 1) = std::conj(t);
    values.row(i) = sign * zeta.row(e);
  }
  const Eigen::MatrixXcd ab = chart.colPivHouseholderQr().solve(values);
  local.A = ab.row(0).transpose();
  local.B = ab.row(1).transpose();
  return local;
}

// The vertex reached from `from` by steps along edges, each to the neighbour closest to `target`, skipping
// vertices within Separation of another cone (index `self` excluded).
int WalkTowards(const Placer& placer, const MeshTopology& topology, int from, const Eigen::Vector3d& target, int self)
{
  const auto allowed = [&](int w) {
    if (!placer.OpenStar(w, placer.Result.Cones[self].Valence))
    {
      return false;
    }
    for (int c = 0; c < static_cast<int>(placer.Result.Cones.size()); ++c)
    {
      if (c != self && !placer.Apart(placer.Result.Cones[c].Vertex, w, placer.Separation))
      {
        return false;
      }
    }
    return true;
  };
  int current = from;
  for (int step = 0; step < topology.NumberOfVertices(); ++step)
  {
    int best = current;
    for (int i = 0; i < topology.VertexDegree(current); ++i)
    {
      const auto& ends = topology.EdgeVertices(topology.VertexEdge(current, i));
      const int w = ends[0] == current ? ends[1] : ends[0];
      if ((placer.Mesh.Points[w] - target).norm() < (placer.Mesh.Points[best] - target).norm() && allowed(w))
      {
        best = w;
      }
    }
    if (best == current)
    {
      break;
    }
    current = best;
  }
  return current;
}

// One Abel–Jacobi move: the least-norm displacements δz_c with Σ_c (k_c − 4)(a_c δz_c + b_c δz̄_c) = −r.
void MoveConesTowardsAbelJacobi(Placer& placer, const MeshTopology& topology, const HolomorphicForms& forms)
{
  std::vector<Cone>& cones = placer.Result.Cones;
  const int g = forms.Genus, n = static_cast<int>(cones.size());
  std::vector<LocalForms> local;
  Eigen::MatrixXd jacobian(2 * g, 2 * n);
  for (int c = 0; c < n; ++c)
  {
    local.push_back(FitLocalForms(placer.Mesh, topology, placer.Zeta, cones[c].Vertex));
    const double weight = cones[c].Valence - 4;
    const std::complex<double> i(0.0, 1.0);
    const Eigen::VectorXcd dx = weight * (local[c].A + local[c].B), dy = weight * (i * local[c].A - i * local[c].B);
    jacobian.col(2 * c) << dx.real(), dx.imag();
    jacobian.col(2 * c + 1) << dy.real(), dy.imag();
  }
  const Eigen::VectorXcd r = AbelJacobiFromHolonomy(forms, placer.Result.Metric);
  Eigen::VectorXd rhs(2 * g);
  rhs << -r.real(), -r.imag();
  const Eigen::VectorXd step = jacobian.completeOrthogonalDecomposition().solve(rhs);
  for (int c = 0; c < n; ++c)
  {
    const Eigen::Vector3d target =
      placer.Mesh.Points[cones[c].Vertex] + step[2 * c] * local[c].E1 + step[2 * c + 1] * local[c].E2;
    cones[c].Vertex = WalkTowards(placer, topology, cones[c].Vertex, target, c);
  }
}

// Discrete Abel–Jacobi moves: the divisor's μ changes by exactly (k_c − 4) ζ(v → w) when cone c steps from v to
// its neighbour w, so the residual r can be walked down without solving: the best step of one cone, or when none
// helps of two cones at once, in the flat metric ‖r‖² = r* (Im Ω)⁻¹ r of the Jacobian, until nothing shortens r.
// Returns the number of steps.
int PolishAbelJacobi(Placer& placer, const MeshTopology& topology, const HolomorphicForms& forms)
{
  std::vector<Cone>& cones = placer.Result.Cones;
  const int n = static_cast<int>(cones.size());
  const Eigen::MatrixXd Y = 0.5 * (forms.PeriodsB.imag() + forms.PeriodsB.imag().transpose());
  const Eigen::MatrixXd Yinv = Y.inverse();
  const auto norm2 = [&](const Eigen::VectorXcd& z) {
    return (z.real().dot(Yinv * z.real()) + z.imag().dot(Yinv * z.imag()));
  };
  struct Step
  {
    int Vertex;
    Eigen::VectorXcd Change;
  };
  const auto stepsOf = [&](int c) {
    std::vector<Step> steps;
    const int v = cones[c].Vertex;
    for (int i = 0; i < topology.VertexDegree(v); ++i)
    {
      const int e = topology.VertexEdge(v, i);
      const auto& ends = topology.EdgeVertices(e);
      const int w = ends[0] == v ? ends[1] : ends[0];
      bool allowed = placer.OpenStar(w, cones[c].Valence);
      for (int other = 0; other < n && allowed; ++other)
      {
        allowed = other == c || placer.Apart(cones[other].Vertex, w, placer.Separation);
      }
      if (allowed)
      {
        const double sign = (ends[0] == v ? 1.0 : -1.0) * (cones[c].Valence - 4);
        steps.push_back({ w, sign * placer.Zeta.row(e).transpose() });
      }
    }
    return steps;
  };
  Eigen::VectorXcd r = AbelJacobiFromHolonomy(forms, placer.Result.Metric);
  int taken = 0;
  for (; taken < topology.NumberOfVertices(); ++taken)
  {
    std::vector<std::vector<Step>> steps(n);
    for (int c = 0; c < n; ++c)
    {
      steps[c] = stepsOf(c);
    }
    double best = norm2(r) * (1.0 - 1e-12);
    std::array<int, 2> bestCone{ -1, -1 }, bestVertex{ -1, -1 };
    Eigen::VectorXcd bestR;
    const auto consider = [&](const Eigen::VectorXcd& candidate, std::array<int, 2> c, std::array<int, 2> w) {
      const double value = norm2(candidate);
      if (value < best)
      {
        best = value;
        bestCone = c;
        bestVertex = w;
        bestR = candidate;
      }
    };
    for (int c = 0; c < n; ++c)
    {
      for (const Step& step : steps[c])
      {
        consider(r + step.Change, { c, -1 }, { step.Vertex, -1 });
      }
    }
    for (int c = 0; c < n && bestCone[0] < 0; ++c)
    {
      for (int d = c + 1; d < n; ++d)
      {
        for (const Step& first : steps[c])
        {
          for (const Step& second : steps[d])
          {
            // second is next to cone d: its distance from first is about that of cone d.
            if (placer.Apart(cones[d].Vertex, first.Vertex, placer.Separation))
            {
              consider(r + first.Change + second.Change, { c, d }, { first.Vertex, second.Vertex });
            }
          }
        }
      }
    }
    if (bestCone[0] < 0)
    {
      break;
    }
    for (int i = 0; i < 2; ++i)
    {
      if (bestCone[i] >= 0)
      {
        cones[bestCone[i]].Vertex = bestVertex[i];
      }
    }
    r = bestR;
  }
  return taken;
}

// Step 1b: each Gauss–Bonnet cone placed again at the extreme of u with the others fixed, round after round, until
// none moves. The first cones were placed while the curvature of the others was still spread evenly (on the
// generated genus-3 chain: spread 2.88 as placed, 1.75 swept). Kept only when the spread goes down.
bool SweepGaussBonnetCones(Placer& placer, int chi, std::string& error)
{
  std::vector<Cone>& cones = placer.Result.Cones;
  const int count = static_cast<int>(cones.size());
  // Genus 0 keeps its eight cones as placed: the sweeps nearly tripled the placement's time on the shared spheres
  // (bunny 0.10 → 0.28 s) and gave the same cones or a spread lower by 0.02.
  if (placer.Topology->Genus() < 2 || count > placer.Options.GaussBonnetSweepCones ||
    placer.Options.GaussBonnetSweeps <= 0)
  {
    return true;
  }
  const std::vector<Cone> start = cones;
  const Eigen::VectorXd startU = placer.Result.Metric.U;
  const double startSpread = placer.Spread();
  for (int round = 0; round < placer.Options.GaussBonnetSweeps; ++round)
  {
    bool moved = false;
    for (int c = 0; c < count; ++c)
    {
      const Cone cone = cones[c];
      cones.erase(cones.begin() + c);
      placer.Index -= 4 - cone.Valence;
      if (!placer.Solve(chi, error))
      {
        return false;
      }
      const int vertex = placer.Extreme(cone.Valence > 4); // negative curvature where u is largest
      cones.insert(cones.begin() + c, { vertex >= 0 ? vertex : cone.Vertex, cone.Valence });
      placer.Index += 4 - cone.Valence;
      moved = moved || cones[c].Vertex != cone.Vertex;
    }
    if (!placer.Solve(chi, error))
    {
      return false;
    }
    if (!moved)
    {
      break;
    }
  }
  placer.Result.GaussBonnetSpreads = { startSpread, placer.Spread() };
  if (!(placer.Spread() < startSpread))
  {
    cones = start;
    placer.Result.Metric.U = startU;
    return placer.Solve(chi, error);
  }
  return true;
}

// Step 1c (genus ≥ 2): the zeros of a holomorphic form are a divisor whose flat metric |ω|² has trivial holonomy,
// so the Abel–Jacobi condition holds up to the vertex spacing. Candidates: the sum of the normalised basis forms
// ζ_k and the form whose real part has a-periods 0 and b-periods 1 (c = i (Im Ω)⁻¹ 1), the meridian class the
// Strebel quads use. A candidate with simple or multiple zeros (valence 4 + 4 · order) whose cones keep the
// separation replaces the placed cones when its spread is lower. On the generated genus-3 chain: the sum's
// zeros sit at the junctions' tops and bottoms (spread 1.38, holonomy 0.003 rad, against 1.75 and 0.23 swept).
bool TryZerosOfForms(Placer& placer, const MeshTopology& topology, const HolomorphicForms& forms, int chi,
  std::string& error)
{
  const int g = forms.Genus;
  // A basis form alone concentrates on its handle (its |ω| is small on the others): not tried.
  std::vector<Eigen::VectorXcd> coefficients{ Eigen::VectorXcd::Ones(g) };
  const Eigen::MatrixXd imaginaryPeriods = forms.PeriodsB.imag();
  const Eigen::VectorXd y = imaginaryPeriods.ldlt().solve(Eigen::VectorXd::Ones(g));
  coefficients.push_back(std::complex<double>(0.0, 1.0) * y.cast<std::complex<double>>());
  ConePlacement& result = placer.Result;
  std::vector<Cone> best = result.Cones;
  double bestSpread = placer.Spread();
  bool bestSolved = true; // the metric in placer is the best divisor's
  for (size_t candidate = 0; candidate < coefficients.size(); ++candidate)
  {
    const Eigen::VectorXcd& c = coefficients[candidate];
    const Eigen::VectorXd real = forms.HolomorphicReal * c.real() - forms.HolomorphicImag * c.imag();
    std::vector<Zero> zeros;
    int pairs = 0;
    std::string ignored;
    if (!CancelSpuriousZeros(topology, ZerosOfForm(topology, real), 2, zeros, pairs, ignored))
    {
      continue; // a discrete form with an extremum no zero cancels: not a divisor of this kind
    }
    std::vector<Cone> cones;
    for (const Zero& zero : zeros)
    {
      cones.push_back({ zero.Vertex, 4 + 4 * zero.Order });
    }
    result.Cones = cones;
    if (!placer.Solve(chi, error))
    {
      return false;
    }
    bestSolved = false;
    bool apart = true;
    for (size_t i = 0; i < cones.size() && apart; ++i)
    {
      for (size_t j = i + 1; j < cones.size() && apart; ++j)
      {
        apart = placer.Apart(cones[i].Vertex, cones[j].Vertex, placer.Separation);
      }
    }
    const double spread = placer.Spread();
    if (apart && spread < bestSpread)
    {
      best = cones;
      bestSpread = spread;
      bestSolved = true;
      result.GaussBonnetForm = static_cast<int>(candidate);
    }
  }
  result.Cones = best;
  return bestSolved || placer.Solve(chi, error);
}

// Step 4: a cone of valence k ≥ 5 opens every angle at its vertex by k/4 in the quads' charts, so an input angle
// wider than 4π/k there becomes a chart angle wider than π, which no straight chart triangle has: the grid map
// must fold or refine the cone's star. The star refinement and the stiffening of the grid map cope up to about
// 1.5 times that (the shared models' valence-8 cones pass with angles up to 130°); a cone with a wider angle (the
// generated genus-3 chain's at 142° and 172°) moves to the vertex within two edge rings whose widest angle is
// smallest, if that is smaller and keeps MinSeparation from the other cones; the Abel–Jacobi moves after it step
// only onto such vertices (Placer::OpenStar). Moving every cone wider than 4π/k (90° for valence 8) made fertility
// and thingi1146164 fail. Returns whether one moved.
bool MoveConesToOpenStars(Placer& placer, const MeshTopology& topology)
{
  const std::vector<double>& widest = placer.Widest;
  std::vector<Cone>& cones = placer.Result.Cones;
  std::vector<char> isCone(topology.NumberOfVertices(), 0);
  for (const Cone& cone : cones)
  {
    isCone[cone.Vertex] = 1;
  }
  bool moved = false;
  for (size_t c = 0; c < cones.size(); ++c)
  {
    const int v = cones[c].Vertex;
    if (placer.OpenStar(v, cones[c].Valence))
    {
      continue;
    }
    std::vector<int> ring{ v }; // v and its first two edge rings
    const auto addNeighbours = [&](int a) {
      for (int k = 0; k < topology.VertexDegree(a); ++k)
      {
        const auto& ends = topology.EdgeVertices(topology.VertexEdge(a, k));
        const int w = ends[0] == a ? ends[1] : ends[0];
        if (std::find(ring.begin(), ring.end(), w) == ring.end())
        {
          ring.push_back(w);
        }
      }
    };
    addNeighbours(v);
    const size_t firstRing = ring.size();
    for (size_t i = 1; i < firstRing; ++i)
    {
      addNeighbours(ring[i]);
    }
    int best = v;
    for (const int w : ring)
    {
      bool apart = !isCone[w];
      for (size_t other = 0; other < cones.size() && apart; ++other)
      {
        apart = other == c || placer.Apart(cones[other].Vertex, w, placer.Separation);
      }
      if (apart && widest[w] < widest[best])
      {
        best = w;
      }
    }
    if (best != v)
    {
      isCone[v] = 0;
      isCone[best] = 1;
      cones[c].Vertex = best;
      moved = true;
    }
  }
  return moved;
}

// Solves, normalises and measures the holonomy of the current cones.
bool Measure(Placer& placer, const MeshTopology& topology, const HolomorphicForms& forms, int chi, std::string& error)
{
  ConeMetric& metric = placer.Result.Metric;
  if (!placer.Solve(chi, error))
  {
    return false;
  }
  NormalizeConeMetric(placer.Area, placer.Result.Cones, metric);
  metric.Valence.assign(topology.NumberOfVertices(), 4);
  for (const Cone& cone : placer.Result.Cones)
  {
    metric.Valence[cone.Vertex] = cone.Valence;
  }
  ConeMetricOptions measured = placer.Options.Metric; // the moves need both, whatever the caller asked for
  measured.ComputeHolonomy = measured.ComputeAbelJacobi = true;
  return ConeHolonomyFromForms(topology, forms, measured, metric, error);
}

// Least-norm moves while the holonomy improves; ends with the best cones solved and measured.
bool AdjustForAbelJacobi(Placer& placer, const MeshTopology& topology, const HolomorphicForms& forms, int chi,
  std::string& error)
{
  ConePlacement& result = placer.Result;
  if (!Measure(placer, topology, forms, chi, error))
  {
    return false;
  }
  std::vector<Cone> best = result.Cones;
  double bestDeviation = result.Metric.MaxHolonomyDeviation;
  result.HolonomyHistory.push_back(bestDeviation);
  for (int move = 0, failures = 0;
       move < placer.Options.AbelJacobiIterations && bestDeviation > placer.Options.HolonomyTolerance && failures < 2;
       ++move)
  {
    MoveConesTowardsAbelJacobi(placer, topology, forms);
    if (!Measure(placer, topology, forms, chi, error))
    {
      return false;
    }
    result.HolonomyHistory.push_back(result.Metric.MaxHolonomyDeviation);
    if (result.Metric.MaxHolonomyDeviation < bestDeviation)
    {
      bestDeviation = result.Metric.MaxHolonomyDeviation;
      best = result.Cones;
      failures = 0;
    }
    else
    {
      ++failures;
    }
  }
  if (result.Cones.size() == best.size() && std::equal(best.begin(), best.end(), result.Cones.begin(),
        [](const Cone& x, const Cone& y) { return x.Vertex == y.Vertex && x.Valence == y.Valence; }))
  {
    return true;
  }
  result.Cones = best;
  return Measure(placer, topology, forms, chi, error);
}

// 3. Least-norm moves while they help, then single-edge steps down the residual; the best cones are kept.
bool MoveConesForAbelJacobi(Placer& placer, const MeshTopology& topology, const HolomorphicForms& forms, int chi,
  std::string& error)
{
  ConePlacement& result = placer.Result;
  if (!AdjustForAbelJacobi(placer, topology, forms, chi, error))
  {
    return false;
  }
  if (result.Metric.MaxHolonomyDeviation <= placer.Options.HolonomyTolerance)
  {
    return true;
  }
  // Each round re-measures r on the solved metric, which corrects the first-order prediction of the last.
  for (int round = 0; round < placer.Options.AbelJacobiIterations; ++round)
  {
    const std::vector<Cone> before = result.Cones;
    const double deviation = result.Metric.MaxHolonomyDeviation;
    if (deviation <= placer.Options.HolonomyTolerance || PolishAbelJacobi(placer, topology, forms) == 0)
    {
      return true;
    }
    if (!Measure(placer, topology, forms, chi, error))
    {
      return false;
    }
    result.HolonomyHistory.push_back(result.Metric.MaxHolonomyDeviation);
    if (!(result.Metric.MaxHolonomyDeviation < deviation))
    {
      result.Cones = before;
      return Measure(placer, topology, forms, chi, error);
    }
  }
  return true;
}

} // namespace

bool PlaceCones(const SurfaceMesh& mesh, const MeshTopology& topology, const ConePlacementOptions& options,
  ConePlacement& result, std::string& error)
{
  result = ConePlacement{};
  if (!topology.BoundaryLoops().empty() || topology.NumberOfComponents() != 1)
  {
    error = "cone placement needs a closed connected surface (this one has " +
      std::to_string(topology.BoundaryLoops().size()) + " boundary loops and " +
      std::to_string(topology.NumberOfComponents()) + " components)";
    return false;
  }
  if (options.NegativeValence < 5 || options.MinSeparation < 0.0)
  {
    error = "cone placement options: NegativeValence must be ≥ 5 and MinSeparation ≥ 0";
    return false;
  }
  const auto start = std::chrono::steady_clock::now();
  const int chi = topology.EulerCharacteristic();
  ConeMetric& metric = result.Metric;
  metric.Triangulation = std::make_shared<IntrinsicTriangulation>(topology, mesh.Points);
  metric.Triangulation->FlipToDelaunay();
  Placer placer(mesh, options, result);
  placer.Topology = &topology;
  placer.MeasureAreas(*metric.Triangulation);
  placer.MeasureWidestAngles(topology);

  // 1. The cones Gauss–Bonnet needs: positive ones where u is smallest, negative ones where it is largest.
  if (!placer.Solve(chi, error))
  {
    return false;
  }
  while (placer.Index != 4 * chi)
  {
    const int gap = 4 * chi - placer.Index;
    const int valence = gap > 0 ? 3 : 4 - std::max(gap, 4 - options.NegativeValence);
    if (!placer.Add(placer.Extreme(gap < 0), valence, error) || !placer.Solve(chi, error))
    {
      return false;
    }
  }
  if (!SweepGaussBonnetCones(placer, chi, error))
  {
    return false;
  }
  // The holomorphic forms: for the zeros-of-forms divisors (genus ≥ 2) and the Abel–Jacobi moves (genus ≥ 1).
  HolomorphicForms forms;
  const bool measureHolonomy = options.Metric.ComputeHolonomy || options.Metric.ComputeAbelJacobi;
  const bool needForms =
    (topology.Genus() >= 1 && measureHolonomy) || (topology.Genus() >= 2 && options.ZerosOfForms);
  if (needForms)
  {
    HolomorphicFormsOptions formOptions;
    formOptions.IntrinsicDelaunay = true;
    const auto formsStart = std::chrono::steady_clock::now();
    if (!ComputeHolomorphicForms(mesh, topology, formOptions, forms, error))
    {
      error = "the holomorphic forms for the cone placement failed: " + error;
      return false;
    }
    metric.FormsMs = MillisecondsSince(formsStart);
    placer.Zeta = forms.Holomorphic();
  }
  if (topology.Genus() >= 2 && options.ZerosOfForms && !TryZerosOfForms(placer, topology, forms, chi, error))
  {
    return false;
  }
  // 2. Valence-3/5 pairs while the area factor spreads too far, keeping a pair only when it helps.
  double spread = placer.Spread();
  result.SpreadHistory.push_back(spread);
  const int budget = options.MaxSingularities >= 0 ? options.MaxSingularities
                                                 : static_cast<int>(result.Cones.size()) + 12;
  while (spread > options.TargetAreaDistortion && static_cast<int>(result.Cones.size()) + 2 <= budget)
  {
    const std::vector<Cone> before = result.Cones;
    const Eigen::VectorXd beforeU = metric.U;
    if (!placer.Add(placer.Extreme(false), 3, error) || !placer.Add(placer.Extreme(true), 5, error))
    {
      error.clear();
      result.Cones = before;
      placer.Index = 0;
      for (const Cone& cone : before)
      {
        placer.Index += 4 - cone.Valence;
      }
      break;
    }
    if (!placer.Solve(chi, error))
    {
      return false;
    }
    const double next = placer.Spread();
    if (!(next < spread))
    {
      result.Cones = before; // Index is unchanged by a 3/5 pair
      metric.U = beforeU;
      if (!placer.Solve(chi, error))
      {
        return false;
      }
      break;
    }
    spread = next;
    result.SpreadHistory.push_back(spread);
  }
  // 4. Cones off vertices whose stars would fold, before the Abel–Jacobi moves (which then keep them off).
  if (MoveConesToOpenStars(placer, topology) && !placer.Solve(chi, error))
  {
    return false;
  }
  metric.DivisorIndex = placer.Index;
  metric.FourChi = 4 * chi;
  bool ok = true;
  if (topology.Genus() >= 1 && measureHolonomy)
  {
    ok = options.AbelJacobiIterations > 0 ? MoveConesForAbelJacobi(placer, topology, forms, chi, error)
                                          : Measure(placer, topology, forms, chi, error);
  }
  else
  {
    metric.Valence.assign(topology.NumberOfVertices(), 4);
    for (const Cone& cone : result.Cones)
    {
      metric.Valence[cone.Vertex] = cone.Valence;
    }
    NormalizeConeMetric(placer.Area, result.Cones, metric);
    metric.AbelJacobiReason = "genus 0: every divisor that satisfies Gauss–Bonnet is Abel–Jacobi";
  }
  result.Spread = placer.Spread();
  metric.SolveMs = MillisecondsSince(start) - metric.FormsMs;
  result.Ms = MillisecondsSince(start);
  return ok;
}

} // namespace cm
