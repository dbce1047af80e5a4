#include "DensityEqualizingMap.h"

#include "SparseCholesky.h"
#include "Timing.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>

namespace cm
{

double SolidAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const double numerator = a.dot(b.cross(c));
  const double denominator = 1.0 + a.dot(b) + b.dot(c) + c.dot(a);
  return 2.0 * std::atan2(numerator, denominator);
}

namespace
{

using Triangles = std::vector<std::array<int, 3>>;

// Areas of the chord triangles (signed by orientation: det(a, b, c) ≤ 0 is a flip).
std::vector<double> ChordAreas(const Triangles& triangles, const std::vector<Eigen::Vector3d>& x, int& flipped)
{
  std::vector<double> area(triangles.size());
  flipped = 0;
  for (size_t f = 0; f < triangles.size(); ++f)
  {
    const auto& t = triangles[f];
    area[f] = 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm();
    if (!(x[t[0]].dot(x[t[1]].cross(x[t[2]])) > 0.0))
    {
      ++flipped;
    }
  }
  return area;
}

struct Deviation
{
  double MeanLog = 0.0, Min = 0.0, Max = 0.0;
};

// image fraction / target fraction per face, and its summary.
Deviation AreaRatios(const std::vector<double>& image, const std::vector<double>& targetFraction,
  std::vector<double>& ratio)
{
  double total = 0.0;
  for (double a : image)
  {
    total += a;
  }
  ratio.resize(image.size());
  Deviation d{ 0.0, std::numeric_limits<double>::infinity(), 0.0 };
  for (size_t f = 0; f < image.size(); ++f)
  {
    ratio[f] = (image[f] / total) / targetFraction[f];
    d.MeanLog += targetFraction[f] * std::abs(std::log(std::max(ratio[f], 1e-300)));
    d.Min = std::min(d.Min, ratio[f]);
    d.Max = std::max(d.Max, ratio[f]);
  }
  return d;
}

// Lumped mass (a third of the adjacent chord areas) + dt × cotan Laplacian of the chord triangles.
Eigen::SparseMatrix<double> DiffusionMatrix(
  const Triangles& triangles, const std::vector<Eigen::Vector3d>& x, const std::vector<double>& area, double dt)
{
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(12 * triangles.size());
  for (size_t f = 0; f < triangles.size(); ++f)
  {
    const auto& t = triangles[f];
    for (int c = 0; c < 3; ++c)
    {
      const int i = t[c], j = t[(c + 1) % 3], k = t[(c + 2) % 3];
      const Eigen::Vector3d u = x[j] - x[i], v = x[k] - x[i];
      // ½ cot of the angle at i, on the opposite edge (j, k).
      const double w = 0.5 * dt * u.dot(v) / std::max(u.cross(v).norm(), 1e-300);
      entries.emplace_back(j, j, w);
      entries.emplace_back(k, k, w);
      entries.emplace_back(j, k, -w);
      entries.emplace_back(k, j, -w);
      entries.emplace_back(i, i, area[f] / 3.0);
    }
  }
  Eigen::SparseMatrix<double> A(static_cast<Eigen::Index>(x.size()), static_cast<Eigen::Index>(x.size()));
  A.setFromTriplets(entries.begin(), entries.end());
  return A;
}

// Zonal equalization about the pole p: every vertex keeps its direction from p and moves to the polar angle θ'
// whose cap holds the target mass of the vertices nearer to p, (1 − cos θ')/2 = Σ_{θ_u < θ_v} m_u + m_v/2
// (vertex masses: a third of the faces' target fractions). A monotone map of the polar angle is a homeomorphism of
// the sphere, and it resolves a speck of any size at p in one step (the diffusion flow needs a time step of the
// speck's size squared). The move is blended, halving until no chord triangle flips; returns the blend used.
double ZonalEqualization(const Triangles& triangles, const std::vector<double>& targetFraction,
  const Eigen::Vector3d& p, std::vector<Eigen::Vector3d>& x)
{
  const int numPoints = static_cast<int>(x.size());
  std::vector<double> mass(numPoints, 0.0), angle(numPoints);
  for (size_t f = 0; f < triangles.size(); ++f)
  {
    for (int v : triangles[f])
    {
      mass[v] += targetFraction[f] / 3.0;
    }
  }
  for (int v = 0; v < numPoints; ++v)
  {
    // atan2 keeps the angle accurate near the pole, where the specks are.
    angle[v] = std::atan2(x[v].cross(p).norm(), x[v].dot(p));
  }
  // The cumulative target mass as a piecewise-linear function of s = log tan(θ/2) (the log of the stereographic
  // radius about p, scale-free like the specks), binned by the faces' centroids: smooth at the bins' scale, so
  // neighbouring vertices move alike.
  auto logRadius = [](double theta) { return std::log(std::tan(0.5 * std::clamp(theta, 1e-300, M_PI - 1e-15))); };
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int v = 0; v < numPoints; ++v)
  {
    lo = std::min(lo, logRadius(angle[v]));
    hi = std::max(hi, logRadius(angle[v]));
  }
  const int bins = 1024;
  const double width = (hi - lo) / bins + 1e-300;
  std::vector<double> cumulative(bins + 1, 0.0);
  for (size_t f = 0; f < triangles.size(); ++f)
  {
    const auto& t = triangles[f];
    const double theta = std::atan2((x[t[0]] + x[t[1]] + x[t[2]]).cross(p).norm(), (x[t[0]] + x[t[1]] + x[t[2]]).dot(p));
    const int b = std::clamp(static_cast<int>((logRadius(theta) - lo) / width), 0, bins - 1);
    cumulative[b + 1] += targetFraction[f];
  }
  for (int b = 0; b < bins; ++b)
  {
    cumulative[b + 1] += cumulative[b];
  }
  std::vector<double> equalized(numPoints);
  for (int v = 0; v < numPoints; ++v)
  {
    const double u = std::clamp((logRadius(angle[v]) - lo) / width, 0.0, static_cast<double>(bins));
    const int b = std::min(static_cast<int>(u), bins - 1);
    const double cap = std::clamp((cumulative[b] + (u - b) * (cumulative[b + 1] - cumulative[b])) / cumulative[bins], 0.0, 1.0);
    // (1 − cos θ)/2 = cap  ⇔  θ = 2 asin √cap.
    equalized[v] = 2.0 * std::asin(std::sqrt(cap));
  }
  std::vector<Eigen::Vector3d> moved(numPoints);
  for (double blend = 1.0; blend > 1e-3; blend *= 0.5)
  {
    for (int v = 0; v < numPoints; ++v)
    {
      const Eigen::Vector3d side = x[v] - x[v].dot(p) * p;
      const double norm = side.norm();
      if (!(norm > 0.0))
      {
        moved[v] = x[v];
        continue;
      }
      // Interpolate log tan(θ/2) (the stereographic radius about p): scale-free, as the specks are.
      const double a = logRadius(angle[v]), b = logRadius(equalized[v]);
      const double theta = 2.0 * std::atan(std::exp(a + blend * (b - a)));
      moved[v] = std::cos(theta) * p + std::sin(theta) * side / norm;
    }
    int flipped = 0;
    ChordAreas(triangles, moved, flipped);
    if (flipped == 0)
    {
      x.swap(moved);
      return blend;
    }
  }
  return 0.0;
}

// One step of the diffusion flow (Choi–Rycroft) on the sphere: the density ρ = target / image per vertex, one
// implicit step (M + δt L) ρ̃ = M ρ on the current image, the vertices moved by −δt ∇ρ̃ / ρ̃ (shortened, then
// halved until no chord triangle flips; `halvings` counts the halvings). False with `error` when the step cannot
// be factored.
bool DiffusionStep(const Triangles& triangles, const std::vector<double>& targetFraction,
  const DensityEqualizingOptions& options, std::vector<Eigen::Vector3d>& x, std::vector<double>& image,
  int& halvings, std::string& error)
{
  const int numPoints = static_cast<int>(x.size()), numFaces = static_cast<int>(triangles.size());
  const double dt = options.TimeStep;
  Eigen::VectorXd rho(numPoints), mass(numPoints);
  std::vector<Eigen::Vector3d> gradient(numPoints), moved(numPoints);
  std::vector<double> star(numPoints);
  int flipped = 0;
    // 1. Density per vertex: target mass of the star over its image area (both as fractions).
    double imageTotal = 0.0;
    for (double a : image)
    {
      imageTotal += a;
    }
    Eigen::VectorXd targetStar = Eigen::VectorXd::Zero(numPoints);
    std::fill(star.begin(), star.end(), 0.0);
    for (int f = 0; f < numFaces; ++f)
    {
      for (int v : triangles[f])
      {
        targetStar[v] += targetFraction[f];
        star[v] += image[f] / imageTotal;
      }
    }
    for (int v = 0; v < numPoints; ++v)
    {
      rho[v] = targetStar[v] / star[v];
    }
    // 2. One implicit diffusion step on the current image.
    mass.setZero();
    for (int f = 0; f < numFaces; ++f)
    {
      for (int v : triangles[f])
      {
        mass[v] += image[f] / 3.0;
      }
    }
    SparseCholesky solver(DiffusionMatrix(triangles, x, image, dt));
    if (!solver.ok())
    {
      error = "the density-equalizing diffusion step could not be factored";
      return false;
    }
    const Eigen::VectorXd diffused = solver.Solve(mass.cwiseProduct(rho)).col(0);
    // 3. Velocity −∇ρ̃/ρ̃ at the vertices: image-area-weighted mean of the face gradients, tangent to the sphere.
    std::fill(gradient.begin(), gradient.end(), Eigen::Vector3d::Zero());
    for (int f = 0; f < numFaces; ++f)
    {
      const auto& t = triangles[f];
      const Eigen::Vector3d n = (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]);
      const double twiceArea = n.norm();
      if (!(twiceArea > 0.0))
      {
        continue;
      }
      const Eigen::Vector3d N = n / twiceArea;
      Eigen::Vector3d g = Eigen::Vector3d::Zero();
      for (int c = 0; c < 3; ++c)
      {
        // ∇φ_c = N × (edge opposite c) / 2A.
        g += diffused[t[c]] * N.cross(x[t[(c + 2) % 3]] - x[t[(c + 1) % 3]]);
      }
      g /= twiceArea;
      for (int v : t)
      {
        gradient[v] += image[f] * g;
      }
    }
    std::vector<Eigen::Vector3d> velocity(numPoints);
    for (int v = 0; v < numPoints; ++v)
    {
      const Eigen::Vector3d g = gradient[v] / (3.0 * mass[v]);
      const Eigen::Vector3d tangent = g - g.dot(x[v]) * x[v];
      velocity[v] = -tangent / std::max(diffused[v], 1e-300);
    }
    // 4. Move by δt v, shortened so that no vertex moves more than MaxRelativeMove of its smallest altitude in the
    // image (one global step: a per-vertex clamp distorts the field's divergence and measured unstable), then
    // halved until no chord triangle flips.
    std::fill(star.begin(), star.end(), std::numeric_limits<double>::infinity());
    for (int f = 0; f < numFaces; ++f)
    {
      const auto& t = triangles[f];
      for (int c = 0; c < 3; ++c)
      {
        const double opposite = (x[t[(c + 2) % 3]] - x[t[(c + 1) % 3]]).norm();
        star[t[c]] = std::min(star[t[c]], 2.0 * image[f] / std::max(opposite, 1e-300));
      }
    }
    double step = dt;
    for (int v = 0; v < numPoints; ++v)
    {
      const double speed = velocity[v].norm();
      if (speed * step > options.MaxRelativeMove * star[v])
      {
        step = options.MaxRelativeMove * star[v] / speed;
      }
    }
    for (int attempt = 0;; ++attempt)
    {
      for (int v = 0; v < numPoints; ++v)
      {
        moved[v] = (x[v] + step * velocity[v]).normalized();
      }
      std::vector<double> movedArea = ChordAreas(triangles, moved, flipped);
      if (flipped == 0)
      {
        x.swap(moved);
        image.swap(movedArea);
        break;
      }
      if (attempt == 40)
      {
        break; // no move keeps the map bijective: stay
      }
      step *= 0.5;
      ++halvings;
    }
  return true;
}

} // namespace

bool ComputeDensityEqualizingMap(const SurfaceMesh& mesh, const std::vector<Eigen::Vector3d>& sphere,
  const std::vector<double>& target, const DensityEqualizingOptions& options, DensityEqualizingMap& result,
  std::string& error)
{
  const auto start = std::chrono::steady_clock::now();
  result = DensityEqualizingMap();
  const int numPoints = mesh.NumberOfPoints(), numFaces = mesh.NumberOfFaces();
  if (static_cast<int>(sphere.size()) != numPoints || static_cast<int>(target.size()) != numFaces || numFaces < 4)
  {
    error = "the density-equalizing map needs one sphere point per vertex and one target per face";
    return false;
  }
  if (!(options.TimeStep > 0.0) || options.MaxIterations < 0)
  {
    error = "the density-equalizing map needs a positive time step";
    return false;
  }
  Triangles triangles(numFaces);
  std::vector<double> targetFraction(numFaces);
  double targetTotal = 0.0;
  for (int f = 0; f < numFaces; ++f)
  {
    if (mesh.Faces.Degree(f) != 3 || !(target[f] > 0.0) || !std::isfinite(target[f]))
    {
      error = "the density-equalizing map needs triangles with positive finite targets";
      return false;
    }
    triangles[f] = Triangle(mesh, f);
    targetTotal += target[f];
  }
  for (int f = 0; f < numFaces; ++f)
  {
    targetFraction[f] = target[f] / targetTotal;
  }

  std::vector<Eigen::Vector3d> x = sphere;
  int flipped = 0;
  std::vector<double> image = ChordAreas(triangles, x, flipped);
  if (flipped > 0)
  {
    error = "the density-equalizing map needs a bijective start (" + std::to_string(flipped) + " flipped faces)";
    return false;
  }
  Deviation deviation = AreaRatios(image, targetFraction, result.AreaRatio);
  result.InitialLogDeviation = deviation.MeanLog;
  result.InitialMinAreaRatio = deviation.Min;

  // Specks: zonal equalization about the image of the most shrunken face, while any face is shrunken more than
  // SpeckRatio.
  for (int zonal = 0; zonal < options.MaxZonalSteps && deviation.Min < options.SpeckRatio; ++zonal)
  {
    const int worst = static_cast<int>(
      std::min_element(result.AreaRatio.begin(), result.AreaRatio.end()) - result.AreaRatio.begin());
    const auto& t = triangles[worst];
    const Eigen::Vector3d pole = (x[t[0]] + x[t[1]] + x[t[2]]).normalized();
    const double blend = ZonalEqualization(triangles, targetFraction, pole, x);
    ++result.ZonalSteps;
    image = ChordAreas(triangles, x, flipped);
    deviation = AreaRatios(image, targetFraction, result.AreaRatio);
    if (blend == 0.0)
    {
      break;
    }
  }

  while (result.Iterations < options.MaxIterations && deviation.MeanLog > options.Tolerance)
  {
    ++result.Iterations;
    if (!DiffusionStep(triangles, targetFraction, options, x, image, result.StepHalvings, error))
    {
      return false;
    }
    deviation = AreaRatios(image, targetFraction, result.AreaRatio);
  }

  result.Sphere = x;
  result.LogDeviation = deviation.MeanLog;
  result.MinAreaRatio = deviation.Min;
  result.MaxAreaRatio = deviation.Max;
  ChordAreas(triangles, x, result.FlippedFaces);
  double solid = 0.0;
  for (const auto& t : triangles)
  {
    solid += SolidAngle(x[t[0]], x[t[1]], x[t[2]]);
  }
  result.Degree = solid / (4.0 * M_PI);
  result.Bijective = result.FlippedFaces == 0 && std::abs(result.Degree - 1.0) < 1e-6;
  result.TotalMs = MillisecondsSince(start);
  return true;
}

bool ComputeAreaEqualizingMap(const SurfaceMesh& mesh, const std::vector<Eigen::Vector3d>& sphere,
  const DensityEqualizingOptions& options, DensityEqualizingMap& result, std::string& error)
{
  std::vector<double> area(mesh.NumberOfFaces(), 0.0);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    if (mesh.Faces.Degree(f) == 3)
    {
      const auto t = Triangle(mesh, f);
      const auto& P = mesh.Points;
      area[f] = 0.5 * (P[t[1]] - P[t[0]]).cross(P[t[2]] - P[t[0]]).norm();
    }
  }
  return ComputeDensityEqualizingMap(mesh, sphere, area, options, result, error);
}

} // namespace cm
