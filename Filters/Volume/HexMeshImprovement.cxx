#include "HexMeshImprovement.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/LU>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>

namespace cm
{

bool PlaceByGraphHarmonicMap(HexMesh& mesh, const std::vector<std::vector<int>>& neighbours,
  const std::vector<char>& placed, std::string& error)
{
  std::vector<int> freeIndex(mesh.Points.size(), -1), freeVertices;
  for (size_t v = 0; v < mesh.Points.size(); ++v)
  {
    if (!placed[v])
    {
      freeIndex[v] = static_cast<int>(freeVertices.size());
      freeVertices.push_back(static_cast<int>(v));
    }
  }
  const int numFree = static_cast<int>(freeVertices.size());
  if (numFree == 0)
  {
    return true;
  }
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(numFree, 3);
  Eigen::MatrixXd x(numFree, 3);
  for (int i = 0; i < numFree; ++i)
  {
    const int v = freeVertices[i];
    x.row(i) = mesh.Points[v].transpose();
    triplets.emplace_back(i, i, static_cast<double>(neighbours[v].size()));
    for (int w : neighbours[v])
    {
      if (freeIndex[w] >= 0)
      {
        triplets.emplace_back(i, freeIndex[w], -1.0);
      }
      else
      {
        rhs.row(i) += mesh.Points[w].transpose();
      }
    }
  }
  Eigen::SparseMatrix<double> laplacian(numFree, numFree);
  laplacian.setFromTriplets(triplets.begin(), triplets.end());
  // Conjugate gradients with an incomplete Cholesky preconditioner: a direct factorization of this 3D grid
  // Laplacian fills in badly (tens of seconds at 100k vertices), while CG needs a few hundred cheap steps.
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
    Eigen::IncompleteCholesky<double>>
    solver;
  solver.setTolerance(1e-10);
  solver.setMaxIterations(10000);
  solver.compute(laplacian);
  if (solver.info() != Eigen::Success)
  {
    error = "the harmonic placement's Laplacian could not be preconditioned";
    return false;
  }
  for (int c = 0; c < 3; ++c)
  {
    const Eigen::VectorXd column = solver.solveWithGuess(rhs.col(c), x.col(c));
    if (solver.info() != Eigen::Success)
    {
      error = "the harmonic placement did not converge";
      return false;
    }
    x.col(c) = column;
  }
  for (int i = 0; i < numFree; ++i)
  {
    mesh.Points[freeVertices[i]] = x.row(i).transpose();
  }
  return true;
}

namespace
{

// Quality objective of one corner: the squared shortfall of its scaled Jacobian below `target` (a degenerate corner
// costs a large constant).
double CornerPenalty(const Eigen::Matrix3d& frame, double target)
{
  const double lengths = frame.col(0).norm() * frame.col(1).norm() * frame.col(2).norm();
  if (!(lengths > 0.0))
  {
    return 1e6;
  }
  const double scaled = frame.determinant() / lengths;
  const double shortfall = std::max(0.0, target - scaled);
  return shortfall * shortfall;
}

// The phases' stopping rules besides their sweep limits: the untangling stops when the number of inverted hexes has
// not fallen below its best for this many sweeps (on the subdivided bunny it stalls at about 210 of 3242 after 400
// of its 1000 sweeps, which took 3.3 s more; the smoothing and quality phases that follow end with as few or fewer
// inverted hexes: 266 against 283 measured), and the quality descent when its penalty fell by less than 2.5% over
// 10 sweeps.
constexpr int UntangleStallSweeps = 50;
constexpr size_t QualityStallSweeps = 10;
constexpr double QualityStallDecrease = 0.025;

// Corner c and its three neighbours in a VTK hexahedron, sorted: the corners whose frames contain corner c's
// vertex (the neighbour relation is symmetric).
constexpr int DependentCorners[8][4] = { { 0, 1, 3, 4 }, { 0, 1, 2, 5 }, { 1, 2, 3, 6 }, { 0, 2, 3, 7 },
  { 0, 4, 5, 7 }, { 1, 4, 5, 6 }, { 2, 5, 6, 7 }, { 3, 4, 6, 7 } };

// The hexes and corners at each vertex, and each movable vertex's reference edge length from the placement:
// steps and thresholds are measured against it, not against the moving neighbourhood (which would let a vertex
// run away).
// The frame of corner `corner` of a hex: its three edge vectors e_i = x(neighbour i) − x(corner), with the
// determinant α = e₀ · (e₁ × e₂) and its exact gradient with respect to one point v: ∂α/∂(neighbour i) =
// e_{i+1} × e_{i+2} (cyclic), ∂α/∂(corner) = −Σ of those.
struct CornerFrame
{
  int Corner;
  std::array<int, 3> Neighbour;
  std::array<Eigen::Vector3d, 3> Edge;

  CornerFrame(const HexMesh& mesh, int hexIndex, int corner)
  {
    const auto& hex = mesh.Hexes[hexIndex];
    this->Corner = hex[corner];
    for (int i = 0; i < 3; ++i)
    {
      this->Neighbour[i] = hex[HexCornerNeighbours[corner][i]];
      this->Edge[i] = mesh.Points[this->Neighbour[i]] - mesh.Points[this->Corner];
    }
  }
  double Determinant() const { return this->Edge[0].dot(this->Edge[1].cross(this->Edge[2])); }
  Eigen::Vector3d DeterminantGradient(int v) const
  {
    Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i)
    {
      const Eigen::Vector3d d = this->Edge[(i + 1) % 3].cross(this->Edge[(i + 2) % 3]);
      gradient += this->Neighbour[i] == v ? d : Eigen::Vector3d::Zero();
      gradient -= this->Corner == v ? d : Eigen::Vector3d::Zero();
    }
    return gradient;
  }
};

class HexStars
{
public:
  HexStars(const HexMesh& mesh, int numFixed, const std::vector<std::vector<int>>& neighbours)
    : Mesh(mesh)
    , Corners(mesh.Points.size())
    , Reference(mesh.Points.size(), 0.0)
    , HexMinimum(mesh.Hexes.size(), 1.0)
    , CornerScaled(mesh.Hexes.size())
    , Changed(mesh.Points.size(), 0)
    , FailedAt(mesh.Points.size(), -1)
  {
    this->HexMark.assign(mesh.Hexes.size(), 0);
    this->VertexMark.assign(mesh.Points.size(), 0);
    for (int h = 0; h < static_cast<int>(mesh.Hexes.size()); ++h)
    {
      for (int c = 0; c < 8; ++c)
      {
        this->CornerScaled[h][c] = HexCornerScaledJacobian(mesh, h, c);
      }
      this->HexMinimum[h] = this->CachedHexMinimum(h);
      this->Inverted += this->HexMinimum[h] <= 0.0;
      for (int c = 0; c < 8; ++c)
      {
        this->Corners[mesh.Hexes[h][c]].push_back({ h, c });
      }
    }
    for (size_t v = numFixed; v < mesh.Points.size(); ++v)
    {
      for (int w : neighbours[v])
      {
        this->Reference[v] += (mesh.Points[w] - mesh.Points[v]).norm();
      }
      this->Reference[v] /= static_cast<double>(std::max<size_t>(1, neighbours[v].size()));
    }
  }

  /// The hexes at any of `vertices`, sorted, once each: the only ones whose quality a move of them changes.
  /// (Unsorted: the callers only read the hexes' minima and sort the vertices they collect.)
  std::vector<int> HexesAround(const std::vector<int>& vertices)
  {
    std::vector<int> hexes;
    const int stamp = this->NextStamp();
    for (int v : vertices)
    {
      for (const auto& hc : this->Corners[v])
      {
        if (this->HexMark[hc.first] != stamp)
        {
          this->HexMark[hc.first] = stamp;
          hexes.push_back(hc.first);
        }
      }
    }
    return hexes;
  }

  /// A new stamp for HexMark and VertexMark: the entries equal to it are marked.
  int NextStamp()
  {
    if (++this->Stamp == std::numeric_limits<int>::max())
    {
      std::fill(this->HexMark.begin(), this->HexMark.end(), 0);
      std::fill(this->VertexMark.begin(), this->VertexMark.end(), 0);
      this->Stamp = 1;
    }
    return this->Stamp;
  }
  std::vector<int> HexMark, VertexMark;

  /// The smallest corner scaled Jacobian of the hexes at v (cached: every committed move updates it).
  double LocalMinimum(int v) const
  {
    double smallest = 1.0;
    for (const auto& hc : this->Corners[v])
    {
      smallest = std::min(smallest, this->HexMinimum[hc.first]);
    }
    return smallest;
  }

  /// Whether every hex at v, at v's current (trial) position, has its smallest corner scaled Jacobian ≥ floor;
  /// stops at the first that has not. When true, Commit(v) stores the values computed.
  /// Only the four corners whose frames contain v (its own and its three neighbours') are recomputed; the other
  /// four come from the cache, so the values are exactly those of HexMinCornerScaledJacobian.
  bool LocalMinimumAtLeast(int v, double floor, bool keepPositive = false)
  {
    const auto& corners = this->Corners[v];
    this->Trial.resize(corners.size());
    for (size_t i = 0; i < corners.size(); ++i)
    {
      const auto [h, c] = corners[i];
      std::array<double, 8>& trial = this->Trial[i];
      trial = this->CornerScaled[h];
      trial[c] = HexCornerScaledJacobian(this->Mesh, h, c);
      for (int k : HexCornerNeighbours[c])
      {
        trial[k] = HexCornerScaledJacobian(this->Mesh, h, k);
      }
      const double trialMinimum = MinimumOf(trial);
      if (!(trialMinimum >= floor) || (keepPositive && trialMinimum <= 0.0 && this->HexMinimum[h] > 0.0))
      {
        return false;
      }
    }
    return true;
  }

  /// Both tests of a quality step at v's trial position in one pass over the corners whose frames contain v (the
  /// same values in the same order as QualityObjective and LocalMinimumAtLeast, half the corner evaluations):
  /// QualityObjective(v, target) < before and LocalMinimumAtLeast(v, floor, true). When true, Commit(v, true)
  /// stores the values computed.
  bool QualityStepAccepted(int v, double target, double before, double floor)
  {
    const auto& corners = this->Corners[v];
    this->Trial.resize(corners.size());
    double total = 0.0;
    for (size_t i = 0; i < corners.size(); ++i)
    {
      const auto [h, c] = corners[i];
      std::array<double, 8>& trial = this->Trial[i];
      trial = this->CornerScaled[h];
      for (int cc : DependentCorners[c])
      {
        const Eigen::Matrix3d frame = HexCornerFrame(this->Mesh, h, cc);
        const double lengths = frame.col(0).norm() * frame.col(1).norm() * frame.col(2).norm();
        if (!(lengths > 0.0))
        {
          trial[cc] = -1.0; // as HexCornerScaledJacobian; CornerPenalty's degenerate cost
          total += 1e6;
          continue;
        }
        trial[cc] = frame.determinant() / lengths;
        const double shortfall = std::max(0.0, target - trial[cc]);
        total += shortfall * shortfall;
      }
    }
    if (!(total < before))
    {
      return false;
    }
    for (size_t i = 0; i < corners.size(); ++i)
    {
      const double trialMinimum = MinimumOf(this->Trial[i]);
      if (!(trialMinimum >= floor) || (trialMinimum <= 0.0 && this->HexMinimum[corners[i].first] > 0.0))
      {
        return false;
      }
    }
    return true;
  }

  /// v has moved (to where LocalMinimumAtLeast or QualityStepAccepted just returned true, or anywhere with `measured` false): the
  /// cached minima of its hexes are updated and the vertices of those hexes are marked changed.
  void Commit(int v, bool measured)
  {
    const auto& corners = this->Corners[v];
    const long long now = ++this->Clock;
    for (size_t i = 0; i < corners.size(); ++i)
    {
      const auto [h, c] = corners[i];
      for (int k : DependentCorners[c])
      {
        this->Penalty -= this->Tracking ? this->CornerShortfall(this->CornerScaled[h][k]) : 0.0;
      }
      if (measured)
      {
        this->CornerScaled[h] = this->Trial[i];
      }
      else
      {
        this->CornerScaled[h][c] = HexCornerScaledJacobian(this->Mesh, h, c);
        for (int k : HexCornerNeighbours[c])
        {
          this->CornerScaled[h][k] = HexCornerScaledJacobian(this->Mesh, h, k);
        }
      }
      for (int k : DependentCorners[c])
      {
        this->Penalty += this->Tracking ? this->CornerShortfall(this->CornerScaled[h][k]) : 0.0;
      }
      const bool wasInverted = this->HexMinimum[h] <= 0.0;
      this->HexMinimum[h] = this->CachedHexMinimum(h);
      this->Inverted += (this->HexMinimum[h] <= 0.0) - wasInverted;
      for (int u : this->Mesh.Hexes[h])
      {
        this->Changed[u] = now;
      }
    }
  }

  /// Each phase's step at v is a function of the positions of the vertices of v's hexes only: once it has
  /// failed (not moved v), it fails again until one of them moves. These skip such vertices, with exactly the
  /// result of trying them again.
  void Failed(int v) { this->FailedAt[v] = this->Clock; }
  bool FailsAgain(int v) const { return this->FailedAt[v] >= this->Changed[v]; }
  /// From now on Penalty is Σ over all corners of max(0, target − scaled Jacobian)², kept current by Commit.
  void TrackPenalty(double target)
  {
    this->PenaltyTarget = target;
    this->Tracking = true;
    this->Penalty = 0.0;
    for (const auto& corners : this->CornerScaled)
    {
      for (double q : corners)
      {
        this->Penalty += this->CornerShortfall(q);
      }
    }
  }
  double CornerShortfall(double q) const
  {
    const double shortfall = std::max(0.0, this->PenaltyTarget - q);
    return shortfall * shortfall;
  }
  double Penalty = 0.0;

  /// A new phase: its steps differ, so earlier failures say nothing.
  void ForgetFailures() { std::fill(this->FailedAt.begin(), this->FailedAt.end(), -1); }

  /// Σ max(0, β − α_c)² over the corner determinants α_c that depend on v, with the analytic gradient
  /// ∂α/∂(neighbour i) = e_j × e_k (cyclic) and ∂α/∂(corner) = −Σ of those.
  double UntangleObjective(int v, double beta, Eigen::Vector3d* gradient) const
  {
    double total = 0.0;
    if (gradient)
    {
      gradient->setZero();
    }
    for (const auto& hc : this->Corners[v])
    {
      // The corners whose frames contain v: its own and its three neighbours', in corner order.
      for (int cc : DependentCorners[hc.second])
      {
        const CornerFrame frame(this->Mesh, hc.first, cc);
        const double shortfall = beta - frame.Determinant();
        if (shortfall <= 0.0)
        {
          continue;
        }
        total += shortfall * shortfall;
        if (gradient)
        {
          *gradient -= 2.0 * shortfall * frame.DeterminantGradient(v);
        }
      }
    }
    return total;
  }

  /// Each corner determinant that depends on v along the ray x_v − s·u: α(s) = α + s·k exactly (α is
  /// multilinear in the edge vectors and a determinant with two columns u vanishes), k = −(∂α/∂x_v)·u. So the
  /// line search evaluates UntangleOnRay instead of the 32 determinants.
  void UntangleRay(int v, const Eigen::Vector3d& u, std::vector<double>& alpha, std::vector<double>& slope) const
  {
    alpha.clear();
    slope.clear();
    for (const auto& hc : this->Corners[v])
    {
      for (int cc : DependentCorners[hc.second])
      {
        const CornerFrame frame(this->Mesh, hc.first, cc);
        alpha.push_back(frame.Determinant());
        slope.push_back(-frame.DeterminantGradient(v).dot(u));
      }
    }
  }
  static double UntangleOnRay(const std::vector<double>& alpha, const std::vector<double>& slope, double beta, double s)
  {
    double total = 0.0;
    for (size_t c = 0; c < alpha.size(); ++c)
    {
      const double shortfall = beta - (alpha[c] + s * slope[c]);
      total += shortfall > 0.0 ? shortfall * shortfall : 0.0;
    }
    return total;
  }

  /// Σ of the corner penalties of the corners whose frames contain v (the others do not change when v moves),
  /// with the analytic gradient: for J = det(e₀, e₁, e₂) / (|e₀||e₁||e₂|), ∂J/∂e_i = (e_{i+1} × e_{i+2}) / L
  /// − J e_i / |e_i|², e_i = x(neighbour i) − x(corner).
  double QualityObjective(int v, double target, Eigen::Vector3d* gradient = nullptr) const
  {
    double total = 0.0;
    if (gradient)
    {
      gradient->setZero();
    }
    for (const auto [h, c] : this->Corners[v])
    {
      const auto& hex = this->Mesh.Hexes[h];
      for (int cc : DependentCorners[c])
      {
        const Eigen::Matrix3d frame = HexCornerFrame(this->Mesh, h, cc);
        const double penalty = CornerPenalty(frame, target);
        total += penalty;
        if (!gradient || !(penalty > 0.0) || penalty >= 1e6)
        {
          continue;
        }
        const Eigen::Vector3d e[3] = { frame.col(0), frame.col(1), frame.col(2) };
        const double squared[3] = { e[0].squaredNorm(), e[1].squaredNorm(), e[2].squaredNorm() };
        const double lengths = std::sqrt(squared[0] * squared[1] * squared[2]);
        const double scaled = frame.determinant() / lengths;
        const double shortfall = target - scaled; // > 0: the penalty is shortfall²
        for (int i = 0; i < 3; ++i)
        {
          const Eigen::Vector3d dJ = e[(i + 1) % 3].cross(e[(i + 2) % 3]) / lengths - scaled * e[i] / squared[i];
          const int neighbour = hex[HexCornerNeighbours[cc][i]];
          if (neighbour == v)
          {
            *gradient -= 2.0 * shortfall * dJ;
          }
          if (hex[cc] == v)
          {
            *gradient += 2.0 * shortfall * dJ;
          }
        }
      }
    }
    return total;
  }

  const HexMesh& Mesh;
  std::vector<std::vector<std::pair<int, int>>> Corners; // (hex, corner) at each vertex
  std::vector<double> Reference;
  std::vector<double> HexMinimum; // smallest corner scaled Jacobian of each hex, kept current by Commit
  int Inverted = 0;               // hexes whose HexMinimum is ≤ 0

private:
  static double MinimumOf(const std::array<double, 8>& corner)
  {
    double smallest = 1.0; // as HexMinCornerScaledJacobian
    for (double q : corner)
    {
      smallest = std::min(smallest, q);
    }
    return smallest;
  }
  double CachedHexMinimum(int h) const { return MinimumOf(this->CornerScaled[h]); }

  std::vector<std::array<double, 8>> CornerScaled; // each hex's corner scaled Jacobians, kept current by Commit
  std::vector<long long> Changed, FailedAt; // Clock of the last move among v's hexes' vertices, of v's last failure
  long long Clock = 0;
  int Stamp = 0;
  double PenaltyTarget = 0.0;
  bool Tracking = false;
  std::vector<std::array<double, 8>> Trial;
};

// The movable vertices of the `candidates` hexes whose smallest corner scaled Jacobian is at most (or, with
// strict, below) `threshold`, with their movable neighbours when `withNeighbours`; sorted, once each.
std::vector<int> ActiveVertices(const HexMesh& mesh, int numFixed, const std::vector<std::vector<int>>& neighbours,
  HexStars& stars, const std::vector<int>& candidates, double threshold, bool strict, bool withNeighbours)
{
  std::vector<int> active;
  const int stamp = stars.NextStamp();
  auto add = [&](int v) {
    if (v >= numFixed && stars.VertexMark[v] != stamp)
    {
      stars.VertexMark[v] = stamp;
      active.push_back(v);
    }
  };
  for (int h : candidates)
  {
    const double q = stars.HexMinimum[h];
    if (strict ? q < threshold : q <= threshold)
    {
      for (int v : mesh.Hexes[h])
      {
        if (v < numFixed)
        {
          continue;
        }
        add(v);
        if (withNeighbours)
        {
          for (int w : neighbours[v])
          {
            add(w);
          }
        }
      }
    }
  }
  std::sort(active.begin(), active.end());
  return active;
}

// Phase 1, untangling (Knupp): minimise the untangling objective at each movable vertex of an inverted hex (and
// its neighbours), β = 0.05 × (the vertex's reference edge length)³, with a backtracking step. Only the hexes
// around the vertices moved in the last sweep can change: recheck just those.
void UntangleInvertedHexes(HexMesh& mesh, int numFixed, const std::vector<std::vector<int>>& neighbours,
  HexStars& stars, int maxSweeps, HexImprovementStatistics& statistics)
{
  std::vector<int> candidates(mesh.Hexes.size());
  std::iota(candidates.begin(), candidates.end(), 0);
  int fewest = stars.Inverted, fewestSweep = 0;
  std::vector<double> alpha, slope;
  for (int sweep = 0; sweep < maxSweeps && !candidates.empty(); ++sweep)
  {
    if (stars.Inverted < fewest)
    {
      fewest = stars.Inverted;
      fewestSweep = sweep;
    }
    else if (sweep - fewestSweep >= UntangleStallSweeps)
    {
      break; // no fewer inverted hexes for that long: it has stalled
    }
    const std::vector<int> active = ActiveVertices(mesh, numFixed, neighbours, stars, candidates, 0.0, false, true);
    candidates = stars.HexesAround(active);
    ++statistics.Sweeps;
    ++statistics.UntangleSweeps;
    statistics.UntangleVisits += static_cast<long long>(active.size());
    bool moved = false;
    for (int v : active)
    {
      if (stars.FailsAgain(v))
      {
        continue;
      }
      const double length = stars.Reference[v];
      const double beta = 0.05 * length * length * length;
      Eigen::Vector3d gradient;
      const double before = stars.UntangleObjective(v, beta, &gradient);
      const double norm = gradient.norm();
      bool improved = false;
      if (before > 0.0 && norm > 0.0)
      {
        const Eigen::Vector3d origin = mesh.Points[v];
        // Gauss–Newton-like first step (objective / |gradient|), capped at half an edge length. (Starting from
        // twice the step last taken at v instead halved the evaluations but left more hexes inverted: 311 against
        // 265 on the subdivided bunny.)
        double step = std::min(0.5 * length, 2.0 * before / norm);
        stars.UntangleRay(v, gradient / norm, alpha, slope);
        for (int attempt = 0; attempt < 20; ++attempt, step *= 0.5)
        {
          if (HexStars::UntangleOnRay(alpha, slope, beta, step) < (1.0 - 1e-9) * before)
          {
            mesh.Points[v] = origin - step * gradient / norm;
            improved = true;
            break;
          }
        }
      }
      if (improved)
      {
        moved = true;
        stars.Commit(v, false);
      }
      else
      {
        stars.Failed(v);
      }
    }
    if (!moved)
    {
      break;
    }
  }
}

// Smart Laplacian smoothing: move each movable vertex halfway to the mean of its grid neighbours when that does
// not lower the worst scaled Jacobian of its hexes nor invert one of them that was not (the grid-harmonic
// placement is the fixed point; the guard keeps a volumetric placement's good behaviour in concave
// cross-sections). Guarding the worst hex alone let a vertex whose worst hex is inverted invert others: on the
// subdivided bunny the 10 passes turned 212 inverted hexes into 821.
int GuardedSmoothing(HexMesh& mesh, int numFixed, const std::vector<std::vector<int>>& neighbours,
  HexStars& stars, int iterations)
{
  int passes = 0;
  for (int iteration = 0; iteration < iterations; ++iteration, ++passes)
  {
    int accepted = 0;
    for (size_t v = numFixed; v < mesh.Points.size(); ++v)
    {
      if (stars.FailsAgain(static_cast<int>(v)))
      {
        continue;
      }
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (int w : neighbours[v])
      {
        mean += mesh.Points[w];
      }
      mean /= static_cast<double>(neighbours[v].size());
      const Eigen::Vector3d origin = mesh.Points[v];
      const double before = stars.LocalMinimum(static_cast<int>(v));
      mesh.Points[v] = 0.5 * (origin + mean);
      if (stars.LocalMinimumAtLeast(static_cast<int>(v), before, true))
      {
        ++accepted;
        stars.Commit(static_cast<int>(v), true);
      }
      else
      {
        mesh.Points[v] = origin;
        stars.Failed(static_cast<int>(v));
      }
    }
    if (accepted == 0)
    {
      break;
    }
  }
  return passes;
}

// Phase 2, quality: descent on the scaled-Jacobian shortfall below the target (analytic gradient over the corners
// that depend on v), accepting only moves that lower the penalty without making the worst hex at v worse or
// inverting a hex at v that was not (the same guard as the smoothing's; without it the first sweep on the
// subdivided bunny inverted 514 hexes where 205 were).
void RaiseQualityToTarget(HexMesh& mesh, int numFixed, const std::vector<std::vector<int>>& neighbours,
  HexStars& stars, const HexImprovementOptions& options, HexImprovementStatistics& statistics)
{
  std::vector<char> touched(mesh.Points.size(), 0);
  std::vector<double> stepHint(mesh.Points.size(), 0.0); // the step last accepted at each vertex
  std::vector<int> candidates(mesh.Hexes.size());
  std::iota(candidates.begin(), candidates.end(), 0);
  std::vector<double> penalty; // the whole mesh's at the start of each sweep
  stars.TrackPenalty(options.Target);
  for (int sweep = 0; sweep < options.Sweeps && !candidates.empty(); ++sweep)
  {
    const std::vector<int> active =
      ActiveVertices(mesh, numFixed, neighbours, stars, candidates, options.Target, true, false);
    if (active.empty())
    {
      break;
    }
    // Converged: over the last QualityStallSweeps sweeps the mesh's penalty fell by less than QualityStallDecrease
    // of itself. (Measured on the subdivided bunny: 20 / 40 / 100 sweeps left 267 / 265 / 283 inverted hexes,
    // mean scaled Jacobian 0.7073 / 0.7068 / 0.7042: the late sweeps trade good corners for a slowly falling sum.)
    penalty.push_back(stars.Penalty);
    if (penalty.size() > QualityStallSweeps &&
      penalty[penalty.size() - 1 - QualityStallSweeps] - penalty.back() <
        QualityStallDecrease * penalty[penalty.size() - 1 - QualityStallSweeps])
    {
      break;
    }
    candidates = stars.HexesAround(active);
    ++statistics.Sweeps;
    ++statistics.QualitySweeps;
    statistics.QualityVisits += static_cast<long long>(active.size());
    bool moved = false;
    for (int v : active)
    {
      if (stars.FailsAgain(v))
      {
        continue;
      }
      Eigen::Vector3d gradient;
      const double before = stars.QualityObjective(v, options.Target, &gradient);
      if (before <= 0.0)
      {
        stars.Failed(v);
        continue;
      }
      const Eigen::Vector3d origin = mesh.Points[v];
      const double scale = stars.Reference[v];
      if (!(scale > 0.0))
      {
        // Every edge at v had length 0 in the placement: no step size to search (the halving below would never
        // fall under a smallest step of 0, and looped forever on a collapsed interior).
        stars.Failed(v);
        continue;
      }
      const double worstBefore = stars.LocalMinimum(v);
      const double norm = gradient.norm();
      double& hint = stepHint[v];
      const double largest = 0.25 * scale;
      const double smallest = largest * std::ldexp(1.0, -11); // the last of 12 halvings
      const double floor = std::min(worstBefore, options.Target);
      // Steps from `from` halved down to `to` (inclusive); the first that lowers the penalty without making the
      // worst hex at v worse or inverting a hex that was not, is taken.
      auto search = [&](double from, double to) {
        for (double step = from; step >= to && norm > 0.0; step *= 0.5)
        {
          mesh.Points[v] = origin - step * gradient / norm;
          if (stars.QualityStepAccepted(v, options.Target, before, floor))
          {
            hint = step;
            return true;
          }
          mesh.Points[v] = origin;
        }
        return false;
      };
      // From twice the step last accepted at v (the accepted steps shrink as the descent converges; from a
      // quarter edge every time, 7.6 steps per visit were measured), then the larger steps not tried yet.
      const double first = hint > 0.0 ? std::min(largest, 2.0 * hint) : largest;
      const bool improved = search(first, smallest) || (first < largest && search(largest, 1.5 * first));
      if (!improved)
      {
        hint = 0.0;
        stars.Failed(v);
        continue;
      }
      stars.Commit(v, true);
      moved = true;
      if (!touched[v])
      {
        touched[v] = 1;
        ++statistics.ImprovedVertices;
      }
    }
    if (!moved)
    {
      break;
    }
  }
}

} // namespace

void ImproveHexMesh(HexMesh& mesh, int numFixed, const std::vector<std::vector<int>>& neighbours,
  const HexImprovementOptions& options, HexImprovementStatistics& statistics)
{
  auto clock = std::chrono::steady_clock::now();
  const int mode = options.Sweeps > 0 ? options.GlobalUntangling : 0; // Sweeps = 0: no improvement at all
  if (mode == 2)
  {
    UntangleHexMeshGlobally(mesh, numFixed, HexUntanglingOptions(), statistics.Global);
  }
  auto stars = std::make_unique<HexStars>(mesh, numFixed, neighbours);
  auto lap = [&clock] {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - clock).count();
    clock = now;
    return ms;
  };
  UntangleInvertedHexes(mesh, numFixed, neighbours, *stars, 10 * options.Sweeps, statistics);
  statistics.UntangleMs += lap();
  if (mode == 1)
  {
    int inverted = 0;
    double smallest = 0.0;
    HexQualityCensus(mesh, inverted, smallest);
    if (inverted > 0)
    {
      UntangleHexMeshGlobally(mesh, numFixed, HexUntanglingOptions(), statistics.Global);
      stars = std::make_unique<HexStars>(mesh, numFixed, neighbours); // its cached corners are stale
    }
    statistics.UntangleMs += lap();
  }
  stars->ForgetFailures();
  statistics.SmoothingPasses +=
    GuardedSmoothing(mesh, numFixed, neighbours, *stars, options.SmoothingIterations);
  statistics.SmoothingMs += lap();
  stars->ForgetFailures();
  RaiseQualityToTarget(mesh, numFixed, neighbours, *stars, options, statistics);
  statistics.QualityMs += lap();
}

} // namespace cm
