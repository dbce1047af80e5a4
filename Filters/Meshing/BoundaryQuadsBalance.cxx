// Area balancing of a boundary map (BoundaryQuadOptions::AreaBalance): the conformal rectangle of a face shrinks
// its nose and chin, and equal lattice squares there are large on the surface. As-rigid-as-possible iterations
// (Liu et al. 2008, as the closed surfaces' AreaBalance.cxx) move the map towards faces of equal area while each
// side stays on its line: a coordinate is held where it is fixed (u on the vertical sides, v on the horizontal
// ones), the other slides along.
#include "BoundaryQuadsSteps.h"
#include "IsometricFrames.h"

#include <cmath>
#include <limits>

namespace cm
{
namespace boundaryquads
{

int BalanceBoundaryMap(const MeshTopology& topology, const std::vector<Eigen::Vector3d>& points,
  const Eigen::SparseMatrix<double>& laplacian, const std::array<std::vector<char>, 2>& fixed, double balance,
  int maxIterations, std::vector<Eigen::Vector2d>& map, std::string& error)
{
  const int numFaces = topology.NumberOfFaces(), nv = topology.NumberOfVertices();
  const FaceList& faces = topology.GetFaces();
  const IsometricFrames frames(faces, points);
  const auto& frameInverse = frames.FrameInverse;
  const auto& side = frames.Side;
  const auto& halfCot = frames.HalfCot;
  const auto& area = frames.Area;
  auto jacobian = [&](const std::vector<Eigen::Vector2d>& m, int f) {
    const Eigen::Vector2d& y0 = m[faces.Vertex(f, 0)];
    Eigen::Matrix2d chart;
    chart << m[faces.Vertex(f, 1)] - y0, m[faces.Vertex(f, 2)] - y0;
    return Eigen::Matrix2d(chart * frameInverse[f]);
  };
  auto foldFree = [&](const std::vector<Eigen::Vector2d>& m) {
    for (int f = 0; f < numFaces; ++f)
    {
      if (!(jacobian(m, f).determinant() > 0.0))
      {
        return false;
      }
    }
    return true;
  };
  if (!foldFree(map))
  {
    return 0; // balancing keeps a map fold-free; it does not repair one
  }
  // Target scales σ_f = λ_f^{1−β} s^β (λ_f = √det J_f), normalised to the map's chart area.
  std::vector<double> determinant(numFaces);
  for (int f = 0; f < numFaces; ++f)
  {
    determinant[f] = jacobian(map, f).determinant();
  }
  const std::vector<double> sigma = BalancedScales(determinant, area, balance);
  const DirichletSolver solveU(laplacian, fixed[0]), solveV(laplacian, fixed[1]);
  if (!solveU.ok() || !solveV.ok())
  {
    error = "the area balancing's Laplacian could not be factored";
    return -1;
  }
  Eigen::VectorXd fixedU(nv), fixedV(nv);
  for (int v = 0; v < nv; ++v)
  {
    fixedU[v] = map[v].x();
    fixedV[v] = map[v].y();
  }
  int iterations = 0;
  double previousEnergy = std::numeric_limits<double>::infinity();
  for (; iterations < maxIterations; ++iterations)
  {
    // Local step: σ_f R_f, R_f the rotation closest to J_f; global step: L x = Σ w (δ_head − δ_tail) σ R side.
    Eigen::VectorXd bU = Eigen::VectorXd::Zero(nv), bV = Eigen::VectorXd::Zero(nv);
    double energy = 0.0;
    for (int f = 0; f < numFaces; ++f)
    {
      const Eigen::Matrix2d j = jacobian(map, f);
      const Eigen::Matrix2d target = ScaledClosestRotation(j, sigma[f]);
      energy += area[f] * (j - target).squaredNorm();
      for (int c = 0; c < 3; ++c)
      {
        const Eigen::Vector2d r = halfCot[f][c] * (target * side[f][c]);
        const int tail = faces.Vertex(f, c), head = faces.Vertex(f, (c + 1) % 3);
        bU[tail] -= r.x();
        bU[head] += r.x();
        bV[tail] -= r.y();
        bV[head] += r.y();
      }
    }
    if (energy > (1.0 - 1e-3) * previousEnergy)
    {
      break;
    }
    previousEnergy = energy;
    const Eigen::VectorXd u = solveU.Solve(fixedU, &bU), v = solveV.Solve(fixedV, &bV);
    if (!u.allFinite() || !v.allFinite())
    {
      break;
    }
    // Keep the map fold-free: halve the step while the new one folds a face.
    std::vector<Eigen::Vector2d> next(nv);
    for (int i = 0; i < nv; ++i)
    {
      next[i] = Eigen::Vector2d(u[i], v[i]);
    }
    bool accepted = false;
    for (int halving = 0; halving <= 8 && !accepted; ++halving)
    {
      if (foldFree(next))
      {
        map = next;
        accepted = true;
      }
      else
      {
        for (int i = 0; i < nv; ++i)
        {
          next[i] = 0.5 * (map[i] + next[i]);
        }
      }
    }
    if (!accepted)
    {
      break;
    }
  }
  return iterations;
}

} // namespace boundaryquads
} // namespace cm
