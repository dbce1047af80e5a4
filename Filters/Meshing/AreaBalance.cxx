// Area balancing of the integer grid map (IntegerGridMapOptions::AreaBalance): as-rigid-as-possible iterations
// that deform a fold-free map towards quads of equal surface area while keeping every period, every zero value and
// the rigid disks exact.
#include "IntegerGridMapSteps.h"
#include "IsometricFrames.h"

#include "Timing.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cm
{
namespace gridmap
{

namespace
{

// Signed area of face f's chart under the cochain `map`, in grid units².
double ChartArea(const MeshTopology& topology, const Eigen::MatrixXd& map, int f)
{
  const int e01 = topology.FaceEdge(f, 0), e20 = topology.FaceEdge(f, 2);
  const double s01 = topology.FaceEdgeSign(f, 0), s20 = topology.FaceEdgeSign(f, 2);
  const Eigen::Vector2d g1 = s01 * map.row(e01).transpose(), g2 = -s20 * map.row(e20).transpose();
  return 0.5 * (g1.x() * g2.y() - g1.y() * g2.x());
}

// Largest |log(r_f / r̄)| over the faces, r_f the chart area per unit surface area of face f and r̄ = total chart
// area / total surface area: 0 when every quad covers the same surface area.
double AreaDistortion(const MeshTopology& topology, const Eigen::MatrixXd& map, const std::vector<double>& areas)
{
  double chart = 0.0, surface = 0.0;
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    chart += ChartArea(topology, map, f);
    surface += areas[f];
  }
  const double mean = chart / surface;
  double worst = 0.0;
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    const double r = ChartArea(topology, map, f) / areas[f];
    worst = std::max(worst, r > 0.0 ? std::abs(std::log(r / mean)) : std::numeric_limits<double>::infinity());
  }
  return worst;
}

// Area balancing of a fold-free grid map (IntegerGridMapOptions::AreaBalance): local-global iterations of the
// as-rigid-as-possible energy Σ_f A_f ‖J_f − σ_f R_f‖² (Liu et al. 2008), J_f the Jacobian of face f's chart in an
// isometric frame of the triangle, R_f its closest rotation (local step), and target scales σ_f = λ_f^{1−β} s^β
// blending the map's own scale λ_f = √det J_f (β = 0: the map is already optimal) with one common scale s (β = 1:
// every quad the same size on the surface), normalised to the map's total chart area. The global step adds d of a
// function φ on the free vertices, solved with the Laplacian `solver` has factored (Σ of the per-face half
// cotangents below is CotanWeights): every period, every zero value and the pinned disks stay exact. A step that
// would fold a chart is halved until it does not (at most 8 times); iterating stops when none helps or when the
// energy decreases by less than 0.1%. Returns the number of iterations.
int BalanceChartAreas(const MeshTopology& topology, const std::vector<Eigen::Vector3d>& points,
  const std::vector<int>& unknown, int numUnknowns,
  const SparseCholesky& solver, double balance, int maxIterations,
  Eigen::MatrixXd& map)
{
  if (numUnknowns == 0 || !solver.ok())
  {
    return 0; // nothing to move (every vertex pinned), or no factor to move it with
  }
  const int numFaces = topology.NumberOfFaces();
  const FaceList& faces = topology.GetFaces();
  const IsometricFrames frames(faces, points);
  const auto& frameInverse = frames.FrameInverse;
  const auto& side = frames.Side;
  const auto& halfCot = frames.HalfCot;
  const auto& area = frames.Area;
  auto sideValue = [&](const Eigen::MatrixXd& m, int f, int c) -> Eigen::Vector2d {
    return topology.FaceEdgeSign(f, c) * m.row(topology.FaceEdge(f, c)).transpose();
  };
  auto jacobian = [&](const Eigen::MatrixXd& m, int f) {
    Eigen::Matrix2d chart;
    chart << sideValue(m, f, 0), -sideValue(m, f, 2);
    return Eigen::Matrix2d(chart * frameInverse[f]);
  };

  std::vector<double> determinant(numFaces);
  for (int f = 0; f < numFaces; ++f)
  {
    determinant[f] = std::max(jacobian(map, f).determinant(), 1e-300);
  }
  const std::vector<double> sigma = BalancedScales(determinant, area, balance);

  const Eigen::MatrixXd base = map;
  Eigen::MatrixXd phi = Eigen::MatrixXd::Zero(topology.NumberOfVertices(), 2);
  auto withDisplacement = [&](const Eigen::MatrixXd& displacement) {
    Eigen::MatrixXd m = base;
    for (int e = 0; e < topology.NumberOfEdges(); ++e)
    {
      const auto& ev = topology.EdgeVertices(e);
      m.row(e) += displacement.row(ev[1]) - displacement.row(ev[0]);
    }
    return m;
  };
  auto foldFree = [&](const Eigen::MatrixXd& m) {
    for (int f = 0; f < numFaces; ++f)
    {
      if (!ChartPositive(topology, m, f))
      {
        return false;
      }
    }
    return true;
  };
  int iterations = 0;
  double previousEnergy = std::numeric_limits<double>::infinity();
  for (; iterations < maxIterations; ++iterations)
  {
    // Local step: the target σ_f R_f per face, and the right-hand side of the global step L φ = b, with
    // b = Σ_sides w (δ_head − δ_tail)(σ_f R_f x_side − base_side).
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(numUnknowns, 2);
    double energy = 0.0;
    for (int f = 0; f < numFaces; ++f)
    {
      const Eigen::Matrix2d j = jacobian(map, f);
      const Eigen::Matrix2d target = ScaledClosestRotation(j, sigma[f]);
      energy += area[f] * (j - target).squaredNorm();
      for (int c = 0; c < 3; ++c)
      {
        const Eigen::RowVector2d r = halfCot[f][c] * (target * side[f][c] - sideValue(base, f, c)).transpose();
        const int tail = unknown[faces.Vertex(f, c)], head = unknown[faces.Vertex(f, (c + 1) % 3)];
        if (tail >= 0)
        {
          rhs.row(tail) -= r;
        }
        if (head >= 0)
        {
          rhs.row(head) += r;
        }
      }
    }
    if (energy > (1.0 - 1e-3) * previousEnergy)
    {
      break;
    }
    previousEnergy = energy;
    const Eigen::MatrixXd x = solver.Solve(rhs);
    if (!x.allFinite())
    {
      break;
    }
    Eigen::MatrixXd next = Eigen::MatrixXd::Zero(phi.rows(), 2);
    for (int v = 0; v < static_cast<int>(unknown.size()); ++v)
    {
      if (unknown[v] >= 0)
      {
        next.row(v) = x.row(unknown[v]);
      }
    }
    // Keep the map fold-free: halve the step from the current displacement while the new one folds a chart.
    bool accepted = false;
    for (int halving = 0; halving <= 8 && !accepted; ++halving)
    {
      const Eigen::MatrixXd candidate = withDisplacement(next);
      if (foldFree(candidate))
      {
        phi = next;
        map = candidate;
        accepted = true;
      }
      else
      {
        next = 0.5 * (phi + next);
      }
    }
    if (!accepted)
    {
      break;
    }
  }
  return iterations;
}

} // namespace

void BalanceAreas(const SurfaceMesh& mesh, const MeshTopology& topology, const HarmonicCorrection& correction,
  const IntegerGridMapOptions& options, Eigen::MatrixXd& final, IntegerGridMap& result)
{
  std::vector<double> areas(topology.NumberOfFaces());
  const FaceList& faces = topology.GetFaces();
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    const Eigen::Vector3d& p0 = mesh.Points[faces.Vertex(f, 0)];
    areas[f] = 0.5 * (mesh.Points[faces.Vertex(f, 1)] - p0).cross(mesh.Points[faces.Vertex(f, 2)] - p0).norm();
  }
  result.AreaDistortionBefore = AreaDistortion(topology, final, areas);
  const auto balanceStart = std::chrono::steady_clock::now();
  result.AreaBalanceIterations = BalanceChartAreas(topology, mesh.Points, correction.Unknown,
    correction.NumUnknowns, correction.Solver, std::min(options.AreaBalance, 1.0), options.AreaBalanceIterations,
    final);
  result.AreaBalanceMs = MillisecondsSince(balanceStart);
  result.AreaDistortionAfter = AreaDistortion(topology, final, areas);
}

} // namespace gridmap
} // namespace cm
