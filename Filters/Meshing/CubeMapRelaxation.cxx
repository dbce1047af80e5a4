// The relaxation of the cube-map quad points on the input surface (CubeMapQuadsSteps.h).
#include "CubeMapQuadsSteps.h"

#include "QuadSurfaceRelaxation.h"
#include "Timing.h"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace cm
{
namespace cubemap
{

namespace
{

// Post-layout relaxation on the input surface (CubeMapOptions::SurfaceRelaxation), by the moves of
// QuadSurfaceRelaxation.h; the quads' connectivity never changes, so the box structure stays exact.

// Nearest quad point to a query among those whose surface normal faces the same way (so samples on the far side of
// a thin ear go to the points on that side): a uniform grid of the points searched in growing shells of cells, at
// most MaxRing rings (a sample farther than that from every point counts as uncovered and is left out).
class PointGrid
{
public:
  PointGrid(const std::vector<Eigen::Vector3d>& x, double cell)
    : X(x)
  {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const auto& p : x)
    {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    this->Cell = std::max({ cell, (hi - lo).maxCoeff() / 200.0, 1e-300 });
    this->Origin = lo;
    for (int k = 0; k < 3; ++k)
    {
      this->Dims[k] = std::max(1, static_cast<int>(std::ceil((hi[k] - lo[k]) / this->Cell)) + 1);
    }
    std::vector<int> count(static_cast<size_t>(this->Dims[0]) * this->Dims[1] * this->Dims[2] + 1, 0);
    std::vector<size_t> cellOf(x.size());
    for (size_t i = 0; i < x.size(); ++i)
    {
      cellOf[i] = this->Flat(this->Index(x[i]));
      ++count[cellOf[i] + 1];
    }
    for (size_t c = 1; c < count.size(); ++c)
    {
      count[c] += count[c - 1];
    }
    this->Start = count;
    this->Items.resize(x.size());
    for (size_t i = 0; i < x.size(); ++i)
    {
      this->Items[count[cellOf[i]]++] = static_cast<int>(i);
    }
  }

  template <typename Accept>
  int Nearest(const Eigen::Vector3d& p, Accept accept, double& distance2) const
  {
    const std::array<int, 3> centre = this->Index(p);
    int best = -1;
    distance2 = std::numeric_limits<double>::infinity();
    for (int r = 0; r <= MaxRing; ++r)
    {
      if (r > 0 && best >= 0 && distance2 <= ((r - 1) * this->Cell) * ((r - 1) * this->Cell))
      {
        break; // every cell of shell r is farther than (r − 1) cells
      }
      std::array<int, 3> lo, hi;
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::max(0, centre[k] - r);
        hi[k] = std::min(this->Dims[k] - 1, centre[k] + r);
      }
      for (int i = lo[0]; i <= hi[0]; ++i)
      {
        for (int j = lo[1]; j <= hi[1]; ++j)
        {
          const bool inner = std::abs(i - centre[0]) < r && std::abs(j - centre[1]) < r;
          for (int k = lo[2]; k <= hi[2]; ++k)
          {
            if (inner && std::abs(k - centre[2]) < r)
            {
              k = centre[2] + r - 1; // cells of earlier shells
              continue;
            }
            const size_t c = this->Flat({ i, j, k });
            for (int n = this->Start[c]; n < this->Start[c + 1]; ++n)
            {
              const int q = this->Items[n];
              const double d2 = (this->X[q] - p).squaredNorm();
              if (d2 < distance2 && accept(q))
              {
                distance2 = d2;
                best = q;
              }
            }
          }
        }
      }
    }
    return best;
  }

  static constexpr int MaxRing = 6;

private:
  std::array<int, 3> Index(const Eigen::Vector3d& p) const
  {
    std::array<int, 3> c;
    for (int k = 0; k < 3; ++k)
    {
      c[k] = std::clamp(static_cast<int>((p[k] - this->Origin[k]) / this->Cell), 0, this->Dims[k] - 1);
    }
    return c;
  }
  size_t Flat(const std::array<int, 3>& c) const
  {
    return (static_cast<size_t>(c[0]) * this->Dims[1] + c[1]) * this->Dims[2] + c[2];
  }

  const std::vector<Eigen::Vector3d>& X;
  Eigen::Vector3d Origin = Eigen::Vector3d::Zero();
  double Cell = 1.0;
  std::array<int, 3> Dims{ 1, 1, 1 };
  std::vector<int> Start, Items;
};

// The coverage figure of the cube-map relaxation, over the shared point moves (QuadSurfaceRelaxation.h).
class SurfaceRelaxation
{
public:
  SurfaceRelaxation(const SurfaceMesh& mesh, const SurfaceFrame& s, CubeMapQuadMesh& result)
    : R(result)
    , Moves(mesh.Points, s.Triangles, result.Quads, result.Points, result.PointFace, result.PointBarycentric)
  {
    const auto& P = mesh.Points;
    const int numFaces = static_cast<int>(s.Triangles.size());
    const int n = static_cast<int>(result.Points.size());
    // Surface samples for the coverage figure: each triangle cut into m² congruent triangles, their centroids;
    // m such that there are about 4 samples per quad point.
    double area = 0.0;
    for (double a : s.Area)
    {
      area += a;
    }
    for (int f = 0; f < numFaces; ++f)
    {
      const int m = std::clamp(
        static_cast<int>(std::ceil(std::sqrt(4.0 * n * s.Area[f] / std::max(area, 1e-300)))), 1, 16);
      const auto& t = s.Triangles[f];
      auto add = [&](double u, double v) {
        this->Samples.push_back((1.0 - u - v) * P[t[0]] + u * P[t[1]] + v * P[t[2]]);
        this->SampleFace.push_back(f);
      };
      for (int i = 0; i < m; ++i)
      {
        for (int j = 0; i + j < m; ++j)
        {
          add((i + 1.0 / 3.0) / m, (j + 1.0 / 3.0) / m);
          if (i + j < m - 1)
          {
            add((i + 2.0 / 3.0) / m, (j + 2.0 / 3.0) / m);
          }
        }
      }
    }
  }

  int Folded() const { return this->Moves.FoldedQuads(); }

  // The coverage: max over the surface samples of the distance to the nearest quad point (facing the same way),
  // over the mean quad edge; samples beyond MaxRing cells count as that far. A figure of the result only.
  double Assign()
  {
    const auto& X = this->R.Points;
    const int n = static_cast<int>(X.size());
    double edge = 0.0;
    int edges = 0;
    for (int p = 0; p < n; ++p)
    {
      for (int a : this->Moves.Adjacent()[p])
      {
        edge += (X[a] - X[p]).norm();
        ++edges;
      }
    }
    this->MeanEdge = edge / std::max(edges, 1);
    const PointGrid grid(X, 2.0 * this->MeanEdge);
    double worst = 0.0;
    for (size_t i = 0; i < this->Samples.size(); ++i)
    {
      const Eigen::Vector3d& normal = this->Moves.FaceNormal(this->SampleFace[i]);
      double d2 = 0.0;
      const int p = grid.Nearest(
        this->Samples[i], [&](int q) { return this->Moves.FaceNormal(this->R.PointFace[q]).dot(normal) > 0.0; }, d2);
      if (p < 0)
      {
        worst = std::max(worst, 2.0 * PointGrid::MaxRing * this->MeanEdge);
        continue;
      }
      worst = std::max(worst, std::sqrt(d2));
    }
    return worst / this->MeanEdge;
  }

  // Gauss–Seidel sweeps over the points of folded quads and their edge neighbours (the rest of the layout is left
  // as it is: smoothing it all pulled the grid out of the protrusions and raised the Hausdorff distance, see
  // GenusZero.md); the sweeps made.
  int Unfold(int maxSweeps) { return this->Moves.Unfold({}, maxSweeps, false); }
  int RaiseWorstQuads(double target, int maxSweeps) { return this->Moves.RaiseWorstQuads(target, maxSweeps); }

  double MeanEdge = 1.0;

private:
  CubeMapQuadMesh& R;
  QuadSurfaceRelaxation Moves;
  std::vector<Eigen::Vector3d> Samples;
  std::vector<int> SampleFace;
};

} // namespace

void RelaxOnSurface(const SurfaceMesh& mesh, const SurfaceFrame& s, const CubeMapOptions& options,
  CubeMapQuadMesh& result)
{
  const auto start = std::chrono::steady_clock::now();
  SurfaceRelaxation relax(mesh, s, result);
  result.FoldedQuadsBeforeRelaxation = relax.Folded();
  result.CoverageBefore = relax.Assign();
  result.Coverage = result.CoverageBefore;
  result.RelaxationIterations = relax.Unfold(options.SurfaceRelaxation);
  result.MinScaledJacobianBeforeQuality = MinQuadScaledJacobian(result.Points, result.Quads);
  bool qualityMoved = false;
  if (relax.Folded() == 0 && options.QualitySweeps > 0)
  {
    const std::vector<Eigen::Vector3d> before = result.Points;
    result.QualitySweeps = relax.RaiseWorstQuads(options.QualityTarget, options.QualitySweeps);
    qualityMoved = result.Points != before;
  }
  const bool moved = result.RelaxationIterations > 0 || qualityMoved;
  result.Coverage = moved ? relax.Assign() : result.CoverageBefore;
  // The sphere images follow the points (the layout map interpolated in their new triangles).
  for (size_t p = 0; p < result.Points.size() && moved; ++p)
  {
    const auto& t = s.Triangles[result.PointFace[p]];
    const Eigen::Vector3d& b = result.PointBarycentric[p];
    result.SpherePoints[p] =
      (b[0] * result.VertexSphere[t[0]] + b[1] * result.VertexSphere[t[1]] + b[2] * result.VertexSphere[t[2]])
        .normalized();
  }
  result.RelaxationMs = MillisecondsSince(start);
}

} // namespace cubemap
} // namespace cm
