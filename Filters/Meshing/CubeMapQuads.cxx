#include "CubeMapQuads.h"
#include "CubeMapQuadsSteps.h"

#include "DomainGeometry.h"
#include "SurfaceDistance.h"
#include "Timing.h"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

namespace cm
{

using cubemap::RelaxOnSurface;
using cubemap::SurfaceFrame;

namespace
{

constexpr double QuarterPi = M_PI / 4.0;

// Point location on the sphere among the image triangles: a uniform grid over [−1, 1]³ whose cells list the
// triangles whose spherical region (chord triangle pushed out to the sphere) meets them. A point p lies in
// triangle (a, b, c) when p·(b×c), p·(c×a), p·(a×b) ≥ 0; those numbers, normalized, are the barycentric
// coordinates of the chord-triangle point on the ray through p (central projection).
class SphereLocator
{
public:
  SphereLocator(const std::vector<Eigen::Vector3d>& x, const std::vector<std::array<int, 3>>& triangles)
    : X(x)
    , Triangles(triangles)
  {
    const int numTriangles = static_cast<int>(triangles.size());
    // About two triangles per cell on the sphere (4π ≈ the cells' cross sections).
    this->Dims = std::clamp(static_cast<int>(std::sqrt(numTriangles / 2.0) * 0.6), 1, 256);
    this->Cell = 2.0 / this->Dims;
    std::vector<std::array<int, 6>> boxes(numTriangles);
    std::vector<int> counts(static_cast<size_t>(this->Dims) * this->Dims * this->Dims + 1, 0);
    for (int t = 0; t < numTriangles; ++t)
    {
      const auto& tri = triangles[t];
      Eigen::Vector3d lo = x[tri[0]].cwiseMin(x[tri[1]]).cwiseMin(x[tri[2]]);
      Eigen::Vector3d hi = x[tri[0]].cwiseMax(x[tri[1]]).cwiseMax(x[tri[2]]);
      const double edge = std::max({ (x[tri[0]] - x[tri[1]]).norm(), (x[tri[1]] - x[tri[2]]).norm(),
        (x[tri[2]] - x[tri[0]]).norm() });
      const double bulge = 0.25 * edge * edge + 1e-9; // the cap over a chord of length L rises L²/8
      lo.array() -= bulge;
      hi.array() += bulge;
      for (int k = 0; k < 3; ++k)
      {
        boxes[t][k] = this->Index(lo[k]);
        boxes[t][3 + k] = this->Index(hi[k]);
      }
      this->ForCells(boxes[t], [&](size_t c) { ++counts[c + 1]; });
    }
    for (size_t c = 1; c < counts.size(); ++c)
    {
      counts[c] += counts[c - 1];
    }
    this->Start = counts;
    this->Items.resize(counts.back());
    for (int t = 0; t < numTriangles; ++t)
    {
      this->ForCells(boxes[t], [&](size_t c) { this->Items[counts[c]++] = t; });
    }
  }

  /// The triangle containing the direction p (unit) and its barycentric coordinates; `exhaustive` is set when
  /// the grid cell held none (rounding at shared edges), then every triangle is tried.
  int Locate(const Eigen::Vector3d& p, Eigen::Vector3d& bary, bool& exhaustive) const
  {
    exhaustive = false;
    const size_t c = this->Flat(this->Index(p.x()), this->Index(p.y()), this->Index(p.z()));
    int best = -1;
    double bestScore = -std::numeric_limits<double>::infinity();
    auto test = [&](int t) {
      const auto& tri = this->Triangles[t];
      const Eigen::Vector3d &a = this->X[tri[0]], &b = this->X[tri[1]], &cc = this->X[tri[2]];
      const Eigen::Vector3d w(p.dot(b.cross(cc)), p.dot(cc.cross(a)), p.dot(a.cross(b)));
      const double sum = w.sum();
      if (!(sum > 0.0))
      {
        return;
      }
      const double score = w.minCoeff() / sum;
      if (score > bestScore)
      {
        bestScore = score;
        best = t;
        bary = w / sum;
      }
    };
    for (int i = this->Start[c]; i < this->Start[c + 1]; ++i)
    {
      test(this->Items[i]);
    }
    if (best < 0 || bestScore < -1e-9)
    {
      exhaustive = true;
      for (int t = 0; t < static_cast<int>(this->Triangles.size()); ++t)
      {
        test(t);
      }
    }
    if (best >= 0 && bestScore < 0.0)
    {
      // On an edge up to rounding: clamp to the triangle.
      bary = bary.cwiseMax(0.0);
      bary /= bary.sum();
    }
    return best;
  }

private:
  int Index(double v) const { return std::clamp(static_cast<int>((v + 1.0) / this->Cell), 0, this->Dims - 1); }
  size_t Flat(int i, int j, int k) const
  {
    return (static_cast<size_t>(i) * this->Dims + j) * this->Dims + k;
  }
  template <typename F>
  void ForCells(const std::array<int, 6>& box, F f) const
  {
    for (int i = box[0]; i <= box[3]; ++i)
    {
      for (int j = box[1]; j <= box[4]; ++j)
      {
        for (int k = box[2]; k <= box[5]; ++k)
        {
          f(this->Flat(i, j, k));
        }
      }
    }
  }

  const std::vector<Eigen::Vector3d>& X;
  const std::vector<std::array<int, 3>>& Triangles;
  int Dims = 1;
  double Cell = 2.0;
  std::vector<int> Start, Items;
};

// Grid angles t_0 = −π/4 < ... < t_n = π/4 along one box axis. `surface` and `sphere` are histograms over
// [−π/4, π/4] of the surface area and the image area of the four patches that run along the axis; t_i is where
// the surface fraction equals the sphere fraction of the uniform angle, blended by `balance`, with every step at
// least a quarter of the uniform one.
std::vector<double> GridAngles(int n, const std::vector<double>& surface, const std::vector<double>& sphere,
  double balance)
{
  const int bins = static_cast<int>(surface.size());
  auto cumulative = [&](const std::vector<double>& h) {
    std::vector<double> c(bins + 1, 0.0);
    double total = 0.0;
    for (double v : h)
    {
      total += v;
    }
    for (int b = 0; b < bins; ++b)
    {
      // A tiny uniform part keeps the inverse defined where a band holds no area.
      c[b + 1] = c[b] + (h[b] + 1e-9 * total / bins);
    }
    for (double& v : c)
    {
      v /= c[bins];
    }
    return c;
  };
  const std::vector<double> S = cumulative(surface), P = cumulative(sphere);
  const double binWidth = 2.0 * QuarterPi / bins;
  std::vector<double> t(n + 1);
  for (int i = 0; i <= n; ++i)
  {
    const double uniform = -QuarterPi + i * 2.0 * QuarterPi / n;
    // Sphere fraction at the uniform angle (piecewise linear).
    const double s = std::clamp((uniform + QuarterPi) / binWidth, 0.0, static_cast<double>(bins));
    const int b = std::min(static_cast<int>(s), bins - 1);
    const double fraction = P[b] + (s - b) * (P[b + 1] - P[b]);
    // Inverse of the surface fraction.
    const int k = static_cast<int>(std::upper_bound(S.begin(), S.end(), fraction) - S.begin()) - 1;
    const int kk = std::clamp(k, 0, bins - 1);
    const double local = S[kk + 1] > S[kk] ? (fraction - S[kk]) / (S[kk + 1] - S[kk]) : 0.0;
    const double balanced = -QuarterPi + (kk + std::clamp(local, 0.0, 1.0)) * binWidth;
    t[i] = (1.0 - balance) * uniform + balance * balanced;
  }
  // Minimum step, then rescale to the full range.
  const double minimum = 0.25 * 2.0 * QuarterPi / n;
  std::vector<double> step(n);
  double total = 0.0;
  for (int i = 0; i < n; ++i)
  {
    step[i] = std::max(t[i + 1] - t[i], minimum);
    total += step[i];
  }
  t[0] = -QuarterPi;
  for (int i = 0; i < n; ++i)
  {
    t[i + 1] = t[i] + step[i] * 2.0 * QuarterPi / total;
  }
  t[n] = QuarterPi;
  return t;
}

// tan of a grid angle, exactly ±1 at the ends (the box faces).
double Tangent(const std::vector<double>& t, int i)
{
  const int n = static_cast<int>(t.size()) - 1;
  return i == 0 ? -1.0 : i == n ? 1.0 : std::tan(t[i]);
}

} // namespace

std::array<int, 3> CubeCounts(const Eigen::Vector3d& extents, int targetQuads)
{
  const Eigen::Vector3d e = extents.cwiseMax(1e-12 * extents.maxCoeff());
  const double s = std::sqrt(std::max(1, targetQuads) / (2.0 * (e[0] * e[1] + e[1] * e[2] + e[2] * e[0])));
  std::array<int, 3> n{};
  for (int k = 0; k < 3; ++k)
  {
    n[k] = std::max(1, static_cast<int>(std::lround(s * e[k])));
  }
  return n;
}

double QuadScaledJacobian(
  const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& p3)
{
  const Eigen::Vector3d* p[4] = { &p0, &p1, &p2, &p3 };
  const Eigen::Vector3d normal = (p2 - p0).cross(p3 - p1).normalized();
  double worst = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 4; ++c)
  {
    const Eigen::Vector3d next = *p[(c + 1) % 4] - *p[c], prev = *p[(c + 3) % 4] - *p[c];
    const double scale = next.norm() * prev.norm();
    worst = std::min(worst, scale > 0.0 ? next.cross(prev).dot(normal) / scale : -1.0);
  }
  return worst;
}

double MinQuadScaledJacobian(
  const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 4>>& quads, int* nonPositive)
{
  double smallest = 1.0;
  int count = 0;
  for (const auto& q : quads)
  {
    const double j = QuadScaledJacobian(points[q[0]], points[q[1]], points[q[2]], points[q[3]]);
    smallest = std::min(smallest, j);
    count += j > 0.0 ? 0 : 1;
  }
  if (nonPositive)
  {
    *nonPositive = count;
  }
  return smallest;
}

void QuadSurfaceHausdorff(const SurfaceMesh& surface, const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads, double& forward, double& backward)
{
  const QuadSurfaceDistances distances =
    MeasureQuadSurfaceDistances(surface.Points, TriangulateFaces(surface), points, quads);
  forward = distances.QuadToSurface;
  backward = distances.SurfaceToQuads;
}

namespace
{


bool MeasureSurface(
  const SurfaceMesh& mesh, const std::vector<Eigen::Vector3d>& sphere, SurfaceFrame& s, std::string& error)
{
  const int numFaces = mesh.NumberOfFaces();
  const auto& P = mesh.Points;
  std::vector<std::array<int, 3>>& triangles = s.Triangles;
  std::vector<double>& area = s.Area;
  std::vector<double>& imageArea = s.ImageArea;
  triangles.resize(numFaces);
  area.resize(numFaces);
  imageArea.resize(numFaces);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double totalArea = 0.0;
  for (int f = 0; f < numFaces; ++f)
  {
    if (mesh.Faces.Degree(f) != 3)
    {
      error = "the cube map needs a triangle surface";
      return false;
    }
    triangles[f] = Triangle(mesh, f);
    const auto& t = triangles[f];
    area[f] = 0.5 * (P[t[1]] - P[t[0]]).cross(P[t[2]] - P[t[0]]).norm();
    imageArea[f] = 0.5 * (sphere[t[1]] - sphere[t[0]]).cross(sphere[t[2]] - sphere[t[0]]).norm();
    centroid += area[f] * (P[t[0]] + P[t[1]] + P[t[2]]) / 3.0;
    totalArea += area[f];
  }
  s.Centroid = centroid / totalArea;

  return true;
}

// Principal axes of the surface (area-weighted covariance of the face centroids), largest first, det +1.
void PrincipalBox(const SurfaceMesh& mesh, const SurfaceFrame& s, CubeMapQuadMesh& result)
{
  const auto& P = mesh.Points;
  const auto& triangles = s.Triangles;
  const auto& area = s.Area;
  const Eigen::Vector3d& centroid = s.Centroid;
  const int numFaces = mesh.NumberOfFaces();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int f = 0; f < numFaces; ++f)
  {
    const auto& t = triangles[f];
    const Eigen::Vector3d d = (P[t[0]] + P[t[1]] + P[t[2]]) / 3.0 - centroid;
    covariance += area[f] * d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  Eigen::Matrix3d axes;
  for (int k = 0; k < 3; ++k)
  {
    axes.col(k) = eigen.eigenvectors().col(2 - k);
    // Deterministic sign: the largest component positive.
    int largest = 0;
    axes.col(k).cwiseAbs().maxCoeff(&largest);
    if (axes(largest, k) < 0.0)
    {
      axes.col(k) *= -1.0;
    }
  }
  if (axes.determinant() < 0.0)
  {
    axes.col(2) *= -1.0;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    const Eigen::Vector3d y = axes.transpose() * (P[v] - centroid);
    lo = lo.cwiseMin(y);
    hi = hi.cwiseMax(y);
  }
  result.Axes = axes;
  result.Extents = hi - lo;

}

// Rotation of the sphere that best aligns the image with the directions from the centroid (Kabsch); the box
// axes on the sphere are then the principal axes pulled back by it.
void AlignSphere(
  const SurfaceMesh& mesh, const std::vector<Eigen::Vector3d>& sphere, const SurfaceFrame& s, CubeMapQuadMesh& result)
{
  const auto& P = mesh.Points;
  const auto& triangles = s.Triangles;
  const auto& area = s.Area;
  const Eigen::Vector3d& centroid = s.Centroid;
  const int numFaces = mesh.NumberOfFaces();
  const Eigen::Matrix3d& axes = result.Axes;
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (int f = 0; f < numFaces; ++f)
  {
    const auto& t = triangles[f];
    for (int v : t)
    {
      H += area[f] * sphere[v] * (P[v] - centroid).transpose();
    }
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() > 0.0 ? 1.0 : -1.0;
  const Eigen::Matrix3d Q = svd.matrixV() * D * svd.matrixU().transpose(); // sphere → surface directions
  result.Frame = Q.transpose() * axes;

}

// Area balancing histograms: each face by the cube-frame direction of its image centroid.
void BalanceGridAngles(const std::vector<Eigen::Vector3d>& sphere, const SurfaceFrame& s,
  const CubeMapOptions& options, CubeMapQuadMesh& result)
{
  const auto& triangles = s.Triangles;
  const auto& area = s.Area;
  const auto& imageArea = s.ImageArea;
  const int numFaces = static_cast<int>(triangles.size());
  const std::array<int, 3>& n = result.Counts;
  for (int axis = 0; axis < 3; ++axis)
  {
    const int bins = std::max(64, 8 * n[axis]);
    std::vector<double> surface(bins, 0.0), image(bins, 0.0);
    for (int f = 0; f < numFaces; ++f)
    {
      const auto& t = triangles[f];
      const Eigen::Vector3d y = result.Frame.transpose() * (sphere[t[0]] + sphere[t[1]] + sphere[t[2]]);
      int dominant = 0;
      y.cwiseAbs().maxCoeff(&dominant);
      if (dominant == axis)
      {
        continue; // an end patch: no grid lines of this axis cross it
      }
      const double angle = std::atan(y[axis] / std::abs(y[dominant]));
      const int b = std::clamp(static_cast<int>((angle + QuarterPi) / (2.0 * QuarterPi) * bins), 0, bins - 1);
      surface[b] += area[f];
      image[b] += imageArea[f];
    }
    result.GridAngles[axis] = GridAngles(n[axis], surface, image, options.AreaBalance);
  }

}

// The lattice points on the box surface, and the six patches' quads (outward: e_a × e_b = e_m on the + side).
void BuildBoxQuads(CubeMapQuadMesh& result)
{
  const std::array<int, 3>& n = result.Counts;
  const int sx = n[0] + 1, sy = n[1] + 1, sz = n[2] + 1;
  std::vector<int> id(static_cast<size_t>(sx) * sy * sz, -1);
  auto lattice = [&](int i, int j, int k) -> int& { return id[(static_cast<size_t>(i) * sy + j) * sz + k]; };
  for (int i = 0; i < sx; ++i)
  {
    for (int j = 0; j < sy; ++j)
    {
      for (int k = 0; k < sz; ++k)
      {
        if (i == 0 || i == n[0] || j == 0 || j == n[1] || k == 0 || k == n[2])
        {
          lattice(i, j, k) = static_cast<int>(result.Lattice.size());
          result.Lattice.push_back({ i, j, k });
        }
      }
    }
  }
  for (int m = 0; m < 3; ++m)
  {
    const int a = (m + 1) % 3, b = (m + 2) % 3;
    for (int side = 0; side < 2; ++side)
    {
      for (int u = 0; u < n[a]; ++u)
      {
        for (int v = 0; v < n[b]; ++v)
        {
          std::array<int, 4> q;
          const int du[4] = { 0, 1, 1, 0 }, dv[4] = { 0, 0, 1, 1 };
          for (int c = 0; c < 4; ++c)
          {
            std::array<int, 3> ijk{};
            ijk[m] = side == 0 ? 0 : n[m];
            ijk[a] = u + du[c];
            ijk[b] = v + dv[c];
            q[c] = lattice(ijk[0], ijk[1], ijk[2]);
          }
          if (side == 0)
          {
            std::swap(q[1], q[3]);
          }
          result.Quads.push_back(q);
          result.QuadPatch.push_back(2 * m + side);
        }
      }
    }
  }

}

// Sphere points by the central projection of the (warped) equiangular grid, located in the image triangles.
bool LocateGridPoints(const SurfaceMesh& mesh, const std::vector<Eigen::Vector3d>& sphere, const SurfaceFrame& s,
  CubeMapQuadMesh& result, std::string& error)
{
  const auto& P = mesh.Points;
  const auto& triangles = s.Triangles;
  const auto locateStart = std::chrono::steady_clock::now();
  const SphereLocator locator(sphere, triangles);
  const int numPoints = static_cast<int>(result.Lattice.size());
  result.Points.resize(numPoints);
  result.SpherePoints.resize(numPoints);
  result.PointFace.resize(numPoints);
  result.PointBarycentric.resize(numPoints);
  for (int p = 0; p < numPoints; ++p)
  {
    const auto& l = result.Lattice[p];
    const Eigen::Vector3d cube(
      Tangent(result.GridAngles[0], l[0]), Tangent(result.GridAngles[1], l[1]), Tangent(result.GridAngles[2], l[2]));
    const Eigen::Vector3d s = (result.Frame * cube).normalized();
    Eigen::Vector3d bary;
    bool exhaustive = false;
    const int f = locator.Locate(s, bary, exhaustive);
    if (f < 0)
    {
      error = "a grid point could not be located on the spherical image (is the map bijective?)";
      return false;
    }
    result.LocationFallbacks += exhaustive ? 1 : 0;
    const auto& t = triangles[f];
    result.SpherePoints[p] = s;
    result.PointFace[p] = f;
    result.PointBarycentric[p] = bary;
    result.Points[p] = bary[0] * P[t[0]] + bary[1] * P[t[1]] + bary[2] * P[t[2]];
  }
  result.LocateMs = MillisecondsSince(locateStart);

  return true;
}

// Checks: valences, closed oriented manifold, folds against the surface, scaled Jacobian, patch balance.
void CheckCubeMapQuads(const SurfaceMesh& mesh, const SurfaceFrame& s, CubeMapQuadMesh& result)
{
  const auto& P = mesh.Points;
  const auto& triangles = s.Triangles;
  const int numFaces = mesh.NumberOfFaces();
  const int numPoints = static_cast<int>(result.Lattice.size());
  result.Valence.assign(numPoints, 0);
  std::map<std::pair<int, int>, int> directed;
  for (const auto& q : result.Quads)
  {
    for (int c = 0; c < 4; ++c)
    {
      ++result.Valence[q[c]];
      ++directed[{ q[c], q[(c + 1) % 4] }];
    }
  }
  result.ClosedManifold = true;
  for (const auto& [edge, count] : directed)
  {
    const auto reverse = directed.find({ edge.second, edge.first });
    if (count != 1 || reverse == directed.end() || reverse->second != 1)
    {
      result.ClosedManifold = false;
    }
  }
  for (int k : result.Valence)
  {
    result.Valence3Vertices += k == 3 ? 1 : 0;
    result.IrregularVertices += k == 4 ? 0 : 1;
  }
  std::vector<Eigen::Vector3d> faceNormal(numFaces);
  for (int f = 0; f < numFaces; ++f)
  {
    const auto& t = triangles[f];
    faceNormal[f] = (P[t[1]] - P[t[0]]).cross(P[t[2]] - P[t[0]]);
  }
  result.ScaledJacobian.resize(result.Quads.size());
  double sum = 0.0;
  result.MinScaledJacobian = std::numeric_limits<double>::infinity();
  std::array<double, 6> patchArea{}, patchQuads{};
  for (size_t i = 0; i < result.Quads.size(); ++i)
  {
    const auto& q = result.Quads[i];
    const auto& X = result.Points;
    bool folded = false;
    for (int c = 0; c < 4; ++c)
    {
      const Eigen::Vector3d corner =
        (X[q[(c + 1) % 4]] - X[q[c]]).cross(X[q[(c + 3) % 4]] - X[q[c]]);
      folded = folded || !(corner.dot(faceNormal[result.PointFace[q[c]]]) > 0.0);
    }
    result.FoldedQuads += folded ? 1 : 0;
    const double j = QuadScaledJacobian(X[q[0]], X[q[1]], X[q[2]], X[q[3]]);
    result.ScaledJacobian[i] = j;
    result.MinScaledJacobian = std::min(result.MinScaledJacobian, j);
    sum += j;
    patchArea[result.QuadPatch[i]] += 0.5 * ((X[q[2]] - X[q[0]]).cross(X[q[3]] - X[q[1]])).norm();
    patchQuads[result.QuadPatch[i]] += 1.0;
  }
  result.MeanScaledJacobian = sum / static_cast<double>(result.Quads.size());
  double most = 0.0, least = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 6; ++k)
  {
    most = std::max(most, patchArea[k] / patchQuads[k]);
    least = std::min(least, patchArea[k] / patchQuads[k]);
  }
  result.PatchQuadAreaSpread = most / least;
}

} // namespace

bool ComputeCubeMapQuads(const SurfaceMesh& mesh, const std::vector<Eigen::Vector3d>& sphere,
  const CubeMapOptions& options, CubeMapQuadMesh& result, std::string& error)
{
  const auto start = std::chrono::steady_clock::now();
  result = CubeMapQuadMesh();
  const int numFaces = mesh.NumberOfFaces();
  if (static_cast<int>(sphere.size()) != mesh.NumberOfPoints() || numFaces < 4)
  {
    error = "the cube map needs one sphere point per surface vertex (" + std::to_string(sphere.size()) + " for " +
      std::to_string(mesh.NumberOfPoints()) + ")";
    return false;
  }
  if (!(options.AreaBalance >= 0.0 && options.AreaBalance <= 1.0))
  {
    error = "AreaBalance must lie in [0, 1]";
    return false;
  }
  // The sphere the layout samples: area-equalized so that equal image areas are equal surface areas.
  result.VertexSphere = sphere;
  if (options.AreaEqualizing)
  {
    DensityEqualizingMap equalized;
    std::string equalizingError;
    if (ComputeAreaEqualizingMap(mesh, sphere, options.AreaEqualizingOptions, equalized, equalizingError) &&
      equalized.Bijective)
    {
      result.VertexSphere = std::move(equalized.Sphere);
      result.AreaEqualized = true;
      result.AreaEqualizingIterations = equalized.Iterations;
      result.MinAreaRatioBefore = equalized.InitialMinAreaRatio;
      result.MinAreaRatio = equalized.MinAreaRatio;
      result.AreaEqualizingMs = equalized.TotalMs;
    }
  }
  const std::vector<Eigen::Vector3d>& layoutSphere = result.VertexSphere;
  SurfaceFrame frame;
  if (!MeasureSurface(mesh, layoutSphere, frame, error))
  {
    return false;
  }
  PrincipalBox(mesh, frame, result);
  AlignSphere(mesh, layoutSphere, frame, result);
  const bool given = options.Counts[0] > 0 && options.Counts[1] > 0 && options.Counts[2] > 0;
  result.Counts = given ? options.Counts : CubeCounts(result.Extents, options.TargetQuadCount);
  BalanceGridAngles(layoutSphere, frame, options, result);
  BuildBoxQuads(result);
  if (!LocateGridPoints(mesh, layoutSphere, frame, result, error))
  {
    return false;
  }
  if (options.SurfaceRelaxation > 0)
  {
    RelaxOnSurface(mesh, frame, options, result);
  }
  CheckCubeMapQuads(mesh, frame, result);
  result.TotalMs = MillisecondsSince(start);
  return true;
}

} // namespace cm
