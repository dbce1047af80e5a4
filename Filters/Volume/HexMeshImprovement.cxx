#include "HexMeshImprovement.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/LU>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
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

// The hexes and corners at each vertex, and each movable vertex's reference edge length from the placement:
// steps and thresholds are measured against it, not against the moving neighbourhood (which would let a vertex
// run away).
class HexStars
{
public:
  HexStars(const HexMesh& mesh, int numFixed, const std::vector<std::vector<int>>& neighbours)
    : Mesh(mesh)
    , Corners(mesh.Points.size())
    , Reference(mesh.Points.size(), 0.0)
  {
    for (int h = 0; h < static_cast<int>(mesh.Hexes.size()); ++h)
    {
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
  std::vector<int> HexesAround(const std::vector<int>& vertices) const
  {
    std::vector<int> hexes;
    for (int v : vertices)
    {
      for (const auto& hc : this->Corners[v])
      {
        hexes.push_back(hc.first);
      }
    }
    std::sort(hexes.begin(), hexes.end());
    hexes.erase(std::unique(hexes.begin(), hexes.end()), hexes.end());
    return hexes;
  }

  /// The smallest corner scaled Jacobian of the hexes at v.
  double LocalMinimum(int v) const
  {
    double smallest = 1.0;
    for (const auto& hc : this->Corners[v])
    {
      smallest = std::min(smallest, HexMinCornerScaledJacobian(this->Mesh, hc.first));
    }
    return smallest;
  }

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
      const auto& hex = this->Mesh.Hexes[hc.first];
      for (int cc = 0; cc < 8; ++cc)
      {
        const int corner = hex[cc];
        const int n[3] = { hex[HexCornerNeighbours[cc][0]], hex[HexCornerNeighbours[cc][1]],
          hex[HexCornerNeighbours[cc][2]] };
        if (corner != v && n[0] != v && n[1] != v && n[2] != v)
        {
          continue;
        }
        const auto& p = this->Mesh.Points;
        const Eigen::Vector3d e[3] = { p[n[0]] - p[corner], p[n[1]] - p[corner], p[n[2]] - p[corner] };
        const double alpha = e[0].dot(e[1].cross(e[2]));
        const double shortfall = beta - alpha;
        if (shortfall <= 0.0)
        {
          continue;
        }
        total += shortfall * shortfall;
        if (gradient)
        {
          Eigen::Vector3d dAlpha = Eigen::Vector3d::Zero();
          for (int i = 0; i < 3; ++i)
          {
            const Eigen::Vector3d d = e[(i + 1) % 3].cross(e[(i + 2) % 3]);
            if (n[i] == v)
            {
              dAlpha += d;
            }
            if (corner == v)
            {
              dAlpha -= d;
            }
          }
          *gradient -= 2.0 * shortfall * dAlpha;
        }
      }
    }
    return total;
  }

  /// Σ of the corner penalties of every corner of every hex at v.
  double QualityObjective(int v, double target) const
  {
    double total = 0.0;
    for (const auto& hc : this->Corners[v])
    {
      for (int cc = 0; cc < 8; ++cc)
      {
        total += CornerPenalty(HexCornerFrame(this->Mesh, hc.first, cc), target);
      }
    }
    return total;
  }

  const HexMesh& Mesh;
  std::vector<std::vector<std::pair<int, int>>> Corners; // (hex, corner) at each vertex
  std::vector<double> Reference;
};

// The movable vertices of the `candidates` hexes whose smallest corner scaled Jacobian is at most (or, with
// strict, below) `threshold`, with their movable neighbours when `withNeighbours`; sorted, once each.
std::vector<int> ActiveVertices(const HexMesh& mesh, int numFixed, const std::vector<std::vector<int>>& neighbours,
  const std::vector<int>& candidates, double threshold, bool strict, bool withNeighbours)
{
  std::vector<int> active;
  for (int h : candidates)
  {
    const double q = HexMinCornerScaledJacobian(mesh, h);
    if (strict ? q < threshold : q <= threshold)
    {
      for (int v : mesh.Hexes[h])
      {
        if (v < numFixed)
        {
          continue;
        }
        active.push_back(v);
        if (withNeighbours)
        {
          for (int w : neighbours[v])
          {
            if (w >= numFixed)
            {
              active.push_back(w);
            }
          }
        }
      }
    }
  }
  std::sort(active.begin(), active.end());
  active.erase(std::unique(active.begin(), active.end()), active.end());
  return active;
}

// Phase 1, untangling (Knupp): minimise the untangling objective at each movable vertex of an inverted hex (and
// its neighbours), β = 0.05 × (the vertex's reference edge length)³, with a backtracking step. Only the hexes
// around the vertices moved in the last sweep can change: recheck just those.
void UntangleInvertedHexes(HexMesh& mesh, int numFixed, const std::vector<std::vector<int>>& neighbours,
  const HexStars& stars, int maxSweeps, HexImprovementStatistics& statistics)
{
  std::vector<int> candidates(mesh.Hexes.size());
  std::iota(candidates.begin(), candidates.end(), 0);
  for (int sweep = 0; sweep < maxSweeps && !candidates.empty(); ++sweep)
  {
    const std::vector<int> active = ActiveVertices(mesh, numFixed, neighbours, candidates, 0.0, false, true);
    candidates = stars.HexesAround(active);
    ++statistics.Sweeps;
    ++statistics.UntangleSweeps;
    statistics.UntangleVisits += static_cast<long long>(active.size());
    bool moved = false;
    for (int v : active)
    {
      const double length = stars.Reference[v];
      const double beta = 0.05 * length * length * length;
      Eigen::Vector3d gradient;
      const double before = stars.UntangleObjective(v, beta, &gradient);
      const double norm = gradient.norm();
      if (before <= 0.0 || !(norm > 0.0))
      {
        continue;
      }
      const Eigen::Vector3d origin = mesh.Points[v];
      // Gauss–Newton-like first step (objective / |gradient|), capped at half an edge length.
      double step = std::min(0.5 * length, 2.0 * before / norm);
      for (int attempt = 0; attempt < 20; ++attempt, step *= 0.5)
      {
        mesh.Points[v] = origin - step * gradient / norm;
        if (stars.UntangleObjective(v, beta, nullptr) < (1.0 - 1e-9) * before)
        {
          moved = true;
          break;
        }
        mesh.Points[v] = origin;
      }
    }
    if (!moved)
    {
      break;
    }
  }
}

// Smart Laplacian smoothing: move each movable vertex halfway to the mean of its grid neighbours when that does
// not lower the worst scaled Jacobian of its hexes (the grid-harmonic placement is the fixed point; the guard
// keeps a volumetric placement's good behaviour in concave cross-sections).
int GuardedSmoothing(HexMesh& mesh, int numFixed, const std::vector<std::vector<int>>& neighbours,
  const HexStars& stars, int iterations)
{
  int passes = 0;
  for (int iteration = 0; iteration < iterations; ++iteration, ++passes)
  {
    int accepted = 0;
    for (size_t v = numFixed; v < mesh.Points.size(); ++v)
    {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (int w : neighbours[v])
      {
        mean += mesh.Points[w];
      }
      mean /= static_cast<double>(neighbours[v].size());
      const Eigen::Vector3d origin = mesh.Points[v];
      const double before = stars.LocalMinimum(static_cast<int>(v));
      mesh.Points[v] = 0.5 * (origin + mean);
      if (stars.LocalMinimum(static_cast<int>(v)) >= before)
      {
        ++accepted;
      }
      else
      {
        mesh.Points[v] = origin;
      }
    }
    if (accepted == 0)
    {
      break;
    }
  }
  return passes;
}

// Phase 2, quality: descent on the scaled-Jacobian shortfall below the target (numerical gradient; the objective
// is cheap and local), accepting only moves that lower the penalty without making the worst hex at v worse.
void RaiseQualityToTarget(HexMesh& mesh, int numFixed, const std::vector<std::vector<int>>& neighbours,
  const HexStars& stars, const HexImprovementOptions& options, HexImprovementStatistics& statistics)
{
  std::vector<char> touched(mesh.Points.size(), 0);
  std::vector<int> candidates(mesh.Hexes.size());
  std::iota(candidates.begin(), candidates.end(), 0);
  for (int sweep = 0; sweep < options.Sweeps && !candidates.empty(); ++sweep)
  {
    const std::vector<int> active =
      ActiveVertices(mesh, numFixed, neighbours, candidates, options.Target, true, false);
    if (active.empty())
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
      const double before = stars.QualityObjective(v, options.Target);
      if (before <= 0.0)
      {
        continue;
      }
      const Eigen::Vector3d origin = mesh.Points[v];
      const double scale = stars.Reference[v];
      const double worstBefore = stars.LocalMinimum(v);
      const double hstep = 1e-4 * scale;
      Eigen::Vector3d gradient;
      for (int a = 0; a < 3; ++a)
      {
        mesh.Points[v][a] = origin[a] + hstep;
        const double plus = stars.QualityObjective(v, options.Target);
        mesh.Points[v][a] = origin[a] - hstep;
        const double minus = stars.QualityObjective(v, options.Target);
        mesh.Points[v][a] = origin[a];
        gradient[a] = (plus - minus) / (2.0 * hstep);
      }
      const double norm = gradient.norm();
      if (!(norm > 0.0))
      {
        continue;
      }
      double step = 0.25 * scale;
      for (int attempt = 0; attempt < 12; ++attempt, step *= 0.5)
      {
        mesh.Points[v] = origin - step * gradient / norm;
        if (stars.QualityObjective(v, options.Target) < before &&
          stars.LocalMinimum(v) >= std::min(worstBefore, options.Target))
        {
          moved = true;
          if (!touched[v])
          {
            touched[v] = 1;
            ++statistics.ImprovedVertices;
          }
          break;
        }
        mesh.Points[v] = origin;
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
  const HexStars stars(mesh, numFixed, neighbours);
  auto clock = std::chrono::steady_clock::now();
  auto lap = [&clock] {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - clock).count();
    clock = now;
    return ms;
  };
  UntangleInvertedHexes(mesh, numFixed, neighbours, stars, 10 * options.Sweeps, statistics);
  statistics.UntangleMs += lap();
  statistics.SmoothingPasses +=
    GuardedSmoothing(mesh, numFixed, neighbours, stars, options.SmoothingIterations);
  statistics.SmoothingMs += lap();
  RaiseQualityToTarget(mesh, numFixed, neighbours, stars, options, statistics);
  statistics.QualityMs += lap();
}

} // namespace cm
