// The corner choice, turning angles and lattice counts of the boundary-aligned quads (BoundaryQuads.h). Pure C++.
#include "BoundaryQuads.h"
#include "BoundaryQuadsSteps.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cm
{

namespace
{
constexpr double Pi = 3.14159265358979323846;
/// How much more (radians) the bend rule's flattest corner must turn than the shape rule's to be preferred: a
/// round disk turns the same everywhere and keeps the shape rule's quarters.
constexpr double BendMargin = 0.05;
}

std::vector<double> BoundaryTurningAngles(const SurfaceMesh& mesh, const MeshTopology& topology)
{
  std::vector<double> angleSum(mesh.NumberOfPoints(), 0.0), turning(mesh.NumberOfPoints(), 0.0);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const int* v = mesh.Faces.Begin(f);
    for (int c = 0; c < 3; ++c)
    {
      const Eigen::Vector3d a = mesh.Points[v[(c + 1) % 3]] - mesh.Points[v[c]];
      const Eigen::Vector3d b = mesh.Points[v[(c + 2) % 3]] - mesh.Points[v[c]];
      angleSum[v[c]] += std::atan2(a.cross(b).norm(), a.dot(b));
    }
  }
  for (const auto& loop : topology.BoundaryLoops())
  {
    for (int v : loop)
    {
      turning[v] = Pi - angleSum[v];
    }
  }
  return turning;
}

namespace
{

/// Per loop position: the turning of the loop vertices within ±window/2 of it along the loop (arc length): how far
/// the boundary turns across one quad edge there, so that a rectangle corner there gets a quad angle of about
/// π minus it.
std::vector<double> WindowedTurning(const std::vector<int>& loop, const std::vector<double>& arc,
  const std::vector<double>& turning, double window)
{
  const int n = static_cast<int>(loop.size());
  const double length = arc[n];
  std::vector<double> sum(n, 0.0);
  for (int k = 0; k < n; ++k)
  {
    sum[k] = turning[loop[k]];
    for (int step = -1; step <= 1; step += 2)
    {
      for (int d = 1; d < n; ++d)
      {
        const int j = ((k + step * d) % n + n) % n;
        double along = step > 0 ? arc[j] - arc[k] : arc[k] - arc[j];
        along += along < 0.0 ? length : 0.0;
        if (along > 0.5 * window || 2 * d >= n)
        {
          break;
        }
        sum[k] += turning[loop[j]];
      }
    }
  }
  return sum;
}

/// The 4 loop positions that turn most across a window (WindowedTurning), each at least an eighth of the loop's
/// length from the others, sorted; empty when there are not 4 such positions.
std::vector<int> BendCorners(const std::vector<double>& arc, const std::vector<double>& windowed)
{
  const int n = static_cast<int>(windowed.size());
  std::vector<int> order(n);
  for (int k = 0; k < n; ++k)
  {
    order[k] = k;
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return windowed[a] > windowed[b]; });
  std::vector<int> picked;
  for (int k : order)
  {
    bool apart = true;
    for (int p : picked)
    {
      const double d = std::abs(arc[p] - arc[k]);
      apart = apart && std::min(d, arc[n] - d) >= arc[n] / 8.0;
    }
    if (apart)
    {
      picked.push_back(k);
    }
    if (picked.size() == 4)
    {
      break;
    }
  }
  std::sort(picked.begin(), picked.end());
  return picked.size() == 4 ? picked : std::vector<int>{};
}

/// The bend rule of ChooseDiskCorners: replaces `at` (the shape rule's corners) and returns true when the bend
/// corners' flattest corner turns at least BendMargin more across a grid step.
bool BendRule(const std::vector<int>& loop, const std::vector<double>& arc, const std::vector<double>& turning,
  double gridStep, std::array<int, 4>& at)
{
  const int n = static_cast<int>(loop.size());
  const std::vector<double> windowed = WindowedTurning(loop, arc, turning, gridStep);
  std::vector<int> bends = BendCorners(arc, windowed);
  auto flattest = [&](const auto& corners) {
    double least = std::numeric_limits<double>::infinity();
    for (int k : corners)
    {
      least = std::min(least, windowed[k]);
    }
    return least;
  };
  if (bends.empty() || !(flattest(bends) > flattest(at) + BendMargin))
  {
    return false;
  }
  // Each at the vertex of its window that turns most itself (a sharp turn, not its neighbour).
  std::vector<int> sharpest = bends;
  for (int& k : sharpest)
  {
    const int centre = k;
    for (int d = -n / 2; d <= n / 2; ++d)
    {
      const int j = ((centre + d) % n + n) % n;
      const double along = std::abs(arc[j] - arc[centre]);
      if (std::min(along, arc[n] - along) <= 0.5 * gridStep && turning[loop[j]] > turning[loop[k]])
      {
        k = j;
      }
    }
  }
  std::sort(sharpest.begin(), sharpest.end());
  if (std::adjacent_find(sharpest.begin(), sharpest.end()) == sharpest.end())
  {
    bends = sharpest;
  }
  std::copy(bends.begin(), bends.end(), at.begin());
  return true;
}

} // namespace

std::array<int, 4> ChooseDiskCorners(const SurfaceMesh& mesh, const std::vector<int>& loop,
  const std::vector<double>& turning, double tolerance, int& sharpCandidates, int& reflexCandidates, bool& sharp,
  double gridStep, bool* bend)
{
  if (bend)
  {
    *bend = false;
  }
  const int n = static_cast<int>(loop.size());
  std::vector<int> candidates;
  sharpCandidates = reflexCandidates = 0;
  for (int k = 0; k < n; ++k)
  {
    const double kappa = turning[loop[k]];
    if (std::abs(kappa - Pi / 2) < tolerance)
    {
      candidates.push_back(k);
    }
    reflexCandidates += std::abs(kappa + Pi / 2) < tolerance ? 1 : 0;
  }
  sharpCandidates = static_cast<int>(candidates.size());
  std::array<int, 4> at{};
  const std::vector<double> arc = boundaryquads::LoopArc(mesh, loop);
  sharp = sharpCandidates >= 4;
  if (sharp)
  {
    std::stable_sort(candidates.begin(), candidates.end(),
      [&](int a, int b) { return turning[loop[a]] > turning[loop[b]]; });
    std::copy(candidates.begin(), candidates.begin() + 4, at.begin());
    std::sort(at.begin(), at.end());
  }
  else
  {
    // Principal axes of the boundary points.
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int v : loop)
    {
      centre += mesh.Points[v];
    }
    centre /= n;
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (int v : loop)
    {
      covariance += (mesh.Points[v] - centre) * (mesh.Points[v] - centre).transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
    const Eigen::Vector3d e1 = eigen.eigenvectors().col(2), e2 = eigen.eigenvectors().col(1);
    double a = 0.0, b = 0.0;
    std::vector<Eigen::Vector2d> plane(n);
    for (int k = 0; k < n; ++k)
    {
      plane[k] = Eigen::Vector2d((mesh.Points[loop[k]] - centre).dot(e1), (mesh.Points[loop[k]] - centre).dot(e2));
      a = std::max(a, std::abs(plane[k].x()));
      b = std::max(b, std::abs(plane[k].y()));
    }
    b = std::max(b, 1e-300);
    // Start at the loop vertex nearest the box corner (+a, +b) in the scaled frame.
    auto nearest = [&](const Eigen::Vector2d& corner) {
      int best = 0;
      for (int k = 1; k < n; ++k)
      {
        if ((plane[k] - corner).squaredNorm() < (plane[best] - corner).squaredNorm())
        {
          best = k;
        }
      }
      return best;
    };
    const int start = nearest(Eigen::Vector2d(a, b));
    double bestCost = std::numeric_limits<double>::infinity();
    for (const double alpha : { a / (2.0 * (a + b)), b / (2.0 * (a + b)) })
    {
      std::array<int, 4> trial{ start, 0, 0, 0 };
      const std::array<double, 3> fraction{ alpha, 0.5, 0.5 + alpha };
      for (int c = 0; c < 3; ++c)
      {
        double target = arc[start] + fraction[c] * arc[n];
        target -= target >= arc[n] ? arc[n] : 0.0;
        int best = 0;
        for (int k = 1; k < n; ++k)
        {
          best = std::abs(arc[k] - target) < std::abs(arc[best] - target) ? k : best;
        }
        trial[c + 1] = best;
      }
      double cost = 0.0;
      for (int c = 1; c < 4; ++c)
      {
        double distance = std::numeric_limits<double>::infinity();
        for (const Eigen::Vector2d corner : { Eigen::Vector2d(-a, b), Eigen::Vector2d(-a, -b), Eigen::Vector2d(a, -b) })
        {
          distance = std::min(distance, (plane[trial[c]] - corner).squaredNorm());
        }
        cost += distance;
      }
      std::array<int, 4> sorted = trial;
      std::sort(sorted.begin(), sorted.end());
      const bool distinct = std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
      if (distinct && cost < bestCost)
      {
        bestCost = cost;
        at = sorted;
      }
    }
    if (!(bestCost < std::numeric_limits<double>::infinity()))
    {
      at = { 0, n / 4, n / 2, 3 * n / 4 };
    }
    // The bend rule when it leaves the worst corner quad clearly less flat than the shape rule's.
    if (gridStep > 0.0 && BendRule(loop, arc, turning, gridStep, at) && bend)
    {
      *bend = true;
    }
  }
  // Rotate so that sides 0 and 2 are the longer pair.
  auto side = [&](int k) {
    const int from = at[k], to = at[(k + 1) % 4];
    return to > from ? arc[to] - arc[from] : arc[n] - arc[from] + arc[to];
  };
  if (side(1) + side(3) > side(0) + side(2))
  {
    at = { at[1], at[2], at[3], at[0] };
  }
  return at;
}

std::array<int, 2> BoundaryQuadCounts(double aspect, int target, int minV)
{
  aspect = std::isfinite(aspect) && aspect > 0.0 ? aspect : 1.0;
  target = std::max(1, target);
  const int nu = std::max(1, static_cast<int>(std::lround(std::sqrt(target * aspect))));
  const int nv = std::max(minV, static_cast<int>(std::lround(std::sqrt(target / aspect))));
  return { nu, nv };
}

} // namespace cm
