// The relaxation of the cube-map quad points on the input surface (CubeMapQuadsSteps.h).
#include "CubeMapQuadsSteps.h"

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

// A move may lower the worst corner it changes to this scaled Jacobian (not below, unless that corner was already
// worse).
constexpr double RelaxationKeep = 0.2;

// Post-layout relaxation on the input surface (CubeMapOptions::SurfaceRelaxation). The points move in the tangent
// plane of the triangle under them and are projected back to the closest point of the surface near them; the quads'
// connectivity never changes, so the box structure stays exact.

// Closest point of the triangle (a, b, c) to p and its barycentric coordinates (Ericson, Real-Time Collision
// Detection 5.1.5: by the Voronoi regions of the vertices and edges).
Eigen::Vector3d ClosestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
  const Eigen::Vector3d& c, Eigen::Vector3d& bary)
{
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    bary = { 1, 0, 0 };
    return a;
  }
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    bary = { 0, 1, 0 };
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double v = d1 / (d1 - d3);
    bary = { 1 - v, v, 0 };
    return a + v * ab;
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    bary = { 0, 0, 1 };
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double w = d2 / (d2 - d6);
    bary = { 1 - w, 0, w };
    return a + w * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    bary = { 0, 1 - w, w };
    return b + w * (c - b);
  }
  const double denominator = va + vb + vc;
  if (!(denominator > 0.0))
  {
    bary = { 1, 0, 0 }; // degenerate triangle
    return a;
  }
  const double v = vb / denominator, w = vc / denominator;
  bary = { 1 - v - w, v, w };
  return a + v * ab + w * ac;
}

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

class SurfaceRelaxation
{
public:
  SurfaceRelaxation(const SurfaceMesh& mesh, const SurfaceFrame& s, CubeMapQuadMesh& result)
    : P(mesh.Points)
    , Triangles(s.Triangles)
    , R(result)
  {
    const int numFaces = static_cast<int>(this->Triangles.size());
    this->Normal.resize(numFaces);
    for (int f = 0; f < numFaces; ++f)
    {
      const auto& t = this->Triangles[f];
      this->Normal[f] = (P[t[1]] - P[t[0]]).cross(P[t[2]] - P[t[0]]).normalized();
    }
    // Face neighbours across each edge (the surface is a closed oriented manifold: the reverse edge is unique).
    std::unordered_map<long long, int> edgeFace;
    const long long numPoints = static_cast<long long>(P.size());
    for (int f = 0; f < numFaces; ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        edgeFace[this->Triangles[f][c] * numPoints + this->Triangles[f][(c + 1) % 3]] = f;
      }
    }
    this->Neighbour.assign(numFaces, { -1, -1, -1 });
    for (int f = 0; f < numFaces; ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        const auto it = edgeFace.find(this->Triangles[f][(c + 1) % 3] * numPoints + this->Triangles[f][c]);
        this->Neighbour[f][c] = it == edgeFace.end() ? -1 : it->second;
      }
    }
    this->Stamp.assign(numFaces, 0);
    // Quads around each point (with the corner index) and the edge neighbours.
    const int n = static_cast<int>(result.Points.size());
    this->Corners.assign(n, {});
    this->Adjacent.assign(n, {});
    for (int q = 0; q < static_cast<int>(result.Quads.size()); ++q)
    {
      for (int c = 0; c < 4; ++c)
      {
        const int p = result.Quads[q][c];
        this->Corners[p].push_back({ q, c });
        this->Adjacent[p].push_back(result.Quads[q][(c + 1) % 4]); // each edge once: the outgoing one
      }
    }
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
      const auto& t = this->Triangles[f];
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

  // Scaled Jacobian of corner c of quad q against the surface normal at that corner's point.
  double Corner(int q, int c) const
  {
    const auto& quad = this->R.Quads[q];
    const auto& X = this->R.Points;
    const Eigen::Vector3d next = X[quad[(c + 1) % 4]] - X[quad[c]], prev = X[quad[(c + 3) % 4]] - X[quad[c]];
    const double scale = next.norm() * prev.norm();
    return scale > 0.0 ? next.cross(prev).dot(this->Normal[this->R.PointFace[quad[c]]]) / scale : -1.0;
  }

  // The worst corner that moving point p changes: its own corners and the two next to each.
  double WorstAround(int p) const
  {
    double worst = std::numeric_limits<double>::infinity();
    for (const auto& [q, c] : this->Corners[p])
    {
      worst = std::min({ worst, this->Corner(q, c), this->Corner(q, (c + 1) % 4), this->Corner(q, (c + 3) % 4) });
    }
    return worst;
  }

  int Folded() const
  {
    int folded = 0;
    for (int q = 0; q < static_cast<int>(this->R.Quads.size()); ++q)
    {
      bool bad = false;
      for (int c = 0; c < 4; ++c)
      {
        bad = bad || !(this->Corner(q, c) > 0.0);
      }
      folded += bad ? 1 : 0;
    }
    return folded;
  }

  // Closest surface point to x among the triangles reachable from `face` through triangles within `radius` of the
  // best distance so far (so a point never jumps across a thin part to its other side).
  Eigen::Vector3d Project(const Eigen::Vector3d& x, double radius, int& face, Eigen::Vector3d& bary)
  {
    if (++this->Query == 0)
    {
      std::fill(this->Stamp.begin(), this->Stamp.end(), 0);
      this->Query = 1;
    }
    auto closest = [&](int f, Eigen::Vector3d& b) {
      const auto& t = this->Triangles[f];
      return ClosestOnTriangle(x, P[t[0]], P[t[1]], P[t[2]], b);
    };
    Eigen::Vector3d best = closest(face, bary);
    double bestDistance = (best - x).norm();
    this->Queue.assign(1, face);
    this->Stamp[face] = this->Query;
    for (size_t i = 0; i < this->Queue.size() && i < 512; ++i)
    {
      for (int g : this->Neighbour[this->Queue[i]])
      {
        if (g < 0 || this->Stamp[g] == this->Query)
        {
          continue;
        }
        this->Stamp[g] = this->Query;
        Eigen::Vector3d b;
        const Eigen::Vector3d y = closest(g, b);
        const double d = (y - x).norm();
        if (d < bestDistance)
        {
          bestDistance = d;
          best = y;
          bary = b;
          face = g;
        }
        if (d <= bestDistance + radius)
        {
          this->Queue.push_back(g);
        }
      }
    }
    return best;
  }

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
      for (int a : this->Adjacent[p])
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
      const Eigen::Vector3d& normal = this->Normal[this->SampleFace[i]];
      double d2 = 0.0;
      const int p = grid.Nearest(
        this->Samples[i], [&](int q) { return this->Normal[this->R.PointFace[q]].dot(normal) > 0.0; }, d2);
      if (p < 0)
      {
        worst = std::max(worst, 2.0 * PointGrid::MaxRing * this->MeanEdge);
        continue;
      }
      worst = std::max(worst, std::sqrt(d2));
    }
    return worst / this->MeanEdge;
  }

  // Points to move: those of folded quads and their edge neighbours (the rest of the layout is left as it is:
  // smoothing it all pulled the grid out of the protrusions and raised the Hausdorff distance, see GenusZero.md).
  std::vector<char> NearFolds() const
  {
    std::vector<char> active(this->R.Points.size(), 0);
    for (int q = 0; q < static_cast<int>(this->R.Quads.size()); ++q)
    {
      bool bad = false;
      for (int c = 0; c < 4; ++c)
      {
        bad = bad || !(this->Corner(q, c) > 0.0);
      }
      for (int c = 0; c < 4 && bad; ++c)
      {
        const int p = this->R.Quads[q][c];
        active[p] = 1;
        for (const auto& [r, k] : this->Corners[p])
        {
          active[this->R.Quads[r][(k + 1) % 4]] = 1;
        }
      }
    }
    return active;
  }

  // One Gauss–Seidel sweep over the points near folds: each towards the mean of its edge neighbours or of its
  // quads' centroids, in its tangent plane, at most one mean edge, projected back to the surface; a move is kept
  // when the worst corner it changes gets better (where one was folded) or stays ≥ min(before, keep).
  void Sweep(double keep)
  {
    auto& X = this->R.Points;
    const std::vector<char> active = this->NearFolds();
    for (int p = 0; p < static_cast<int>(X.size()); ++p)
    {
      if (!active[p])
      {
        continue;
      }
      Eigen::Vector3d laplace = Eigen::Vector3d::Zero(), centroids = Eigen::Vector3d::Zero();
      double edge = 0.0;
      for (const auto& [q, c] : this->Corners[p])
      {
        const auto& quad = this->R.Quads[q];
        laplace += X[quad[(c + 1) % 4]];
        edge += (X[quad[(c + 1) % 4]] - X[p]).norm();
        centroids += 0.25 * (X[quad[0]] + X[quad[1]] + X[quad[2]] + X[quad[3]]);
      }
      const double k = static_cast<double>(this->Corners[p].size());
      laplace /= k;
      centroids /= k;
      edge /= k;
      const double before = this->WorstAround(p);
      const Eigen::Vector3d& normal = this->Normal[this->R.PointFace[p]];
      const Eigen::Vector3d x0 = X[p], b0 = this->R.PointBarycentric[p];
      const int f0 = this->R.PointFace[p];
      // Candidates: both targets at full, half and quarter step; the one with the best worst corner.
      double bestAfter = before;
      Eigen::Vector3d bestX = x0, bestB = b0;
      int bestF = f0;
      for (const Eigen::Vector3d& target : { laplace, centroids })
      {
        Eigen::Vector3d d = target - x0;
        d -= normal * normal.dot(d);
        if (d.norm() > edge)
        {
          d *= edge / d.norm();
        }
        for (int attempt = 0; attempt < 3; ++attempt, d *= 0.5)
        {
          int face = f0;
          Eigen::Vector3d bary = b0;
          X[p] = this->Project(x0 + d, d.norm(), face, bary);
          this->R.PointFace[p] = face;
          const double after = this->WorstAround(p);
          const bool ok = before > 0.0 ? after >= std::min(before, keep) : after > before;
          if (ok && after > bestAfter)
          {
            bestAfter = after;
            bestX = X[p];
            bestB = bary;
            bestF = face;
          }
        }
      }
      X[p] = bestX;
      this->R.PointFace[p] = bestF;
      this->R.PointBarycentric[p] = bestB;
    }
  }

  double MeanEdge = 1.0;

private:
  const std::vector<Eigen::Vector3d>& P;
  const std::vector<std::array<int, 3>>& Triangles;
  CubeMapQuadMesh& R;
  std::vector<Eigen::Vector3d> Normal;
  std::vector<std::array<int, 3>> Neighbour;
  std::vector<unsigned> Stamp;
  unsigned Query = 0;
  std::vector<int> Queue;
  std::vector<std::vector<std::pair<int, int>>> Corners;
  std::vector<std::vector<int>> Adjacent;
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
  const double keep = RelaxationKeep;
  for (int it = 0; it < options.SurfaceRelaxation && relax.Folded() > 0; ++it)
  {
    relax.Sweep(keep);
    ++result.RelaxationIterations;
  }
  result.Coverage = result.RelaxationIterations > 0 ? relax.Assign() : result.CoverageBefore;
  // The sphere images follow the points (the layout map interpolated in their new triangles).
  for (size_t p = 0; p < result.Points.size() && result.RelaxationIterations > 0; ++p)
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
