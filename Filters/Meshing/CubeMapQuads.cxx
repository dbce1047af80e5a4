#include "CubeMapQuads.h"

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

namespace
{

constexpr double QuarterPi = M_PI / 4.0;
// Surface relaxation: a move may lower the worst corner it changes to this scaled Jacobian (not below, unless that
// corner was already worse).
constexpr double RelaxationKeep = 0.2;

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

void QuadSurfaceHausdorff(const SurfaceMesh& surface, const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads, double& forward, double& backward)
{
  std::vector<Eigen::Vector3d> samples;
  samples.reserve(5 * quads.size());
  for (const auto& q : quads)
  {
    for (int c = 0; c < 4; ++c)
    {
      samples.push_back(0.5 * (points[q[c]] + points[q[(c + 1) % 4]]));
    }
    samples.push_back(0.25 * (points[q[0]] + points[q[1]] + points[q[2]] + points[q[3]]));
  }
  std::vector<std::array<int, 3>> triangles(surface.NumberOfFaces());
  for (int f = 0; f < surface.NumberOfFaces(); ++f)
  {
    triangles[f] = Triangle(surface, f);
  }
  int where = -1;
  forward = MaxDistance(TriangleGrid(surface.Points, triangles), samples, where);
  std::vector<std::array<int, 3>> quadTriangles;
  quadTriangles.reserve(2 * quads.size());
  for (const auto& q : quads)
  {
    quadTriangles.push_back({ q[0], q[1], q[2] });
    quadTriangles.push_back({ q[0], q[2], q[3] });
  }
  backward = MaxDistance(TriangleGrid(points, quadTriangles), surface.Points, where);
}

namespace
{

// The surface's triangles with their areas, their images' areas on the sphere, and its area centroid.
struct SurfaceFrame
{
  std::vector<std::array<int, 3>> Triangles;
  std::vector<double> Area, ImageArea;
  Eigen::Vector3d Centroid = Eigen::Vector3d::Zero();
};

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
