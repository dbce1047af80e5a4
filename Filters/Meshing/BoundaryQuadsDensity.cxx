// Area balancing of a disk's rectangle map by a density-equalizing flow (Gastner–Newman 2004, "Diffusion-based
// method for producing density-equalizing maps"). A protrusion on a narrow neck (a head on its shoulders) shrinks
// exponentially in the conformal map: the crown of a head scan is 10⁵ times smaller there than the shoulders, and
// as-rigid-as-possible iterations from the conformal map stall long before it gets its share. The flow does not.
// Each face has a mass (its surface area); the density ρ(x, 0) = mass / map area, rasterized on a grid over the
// rectangle, diffuses by the five-point Laplacian with no flux through the sides, and points move with the flux
// velocity v = −∇ρ / ρ. The density is exact at any t (a cosine transform); v is smooth, tangent to the sides and
// zero at the corners, and its flow Φ is a diffeomorphism of the rectangle that carries the mass to where it is
// even. The lattice is pulled back through Φ into the conformal map, which is not deformed: no triangle can fold.
// Passes run coarse to fine, each from the densities the previous ones left.
#include "BoundaryQuadsSteps.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <memory>
#include <tuple>

namespace cm
{
namespace boundaryquads
{
namespace
{

constexpr double Pi = 3.14159265358979323846;

/// The image of face f, its y unwrapped to the nearest copies of its first vertex's when y has period `period` > 0
/// (a face across the seam of the annulus's cylinder).
std::array<Eigen::Vector2d, 3> FaceImage(const FaceList& faces, const std::vector<Eigen::Vector2d>& map, int f,
  double period)
{
  std::array<Eigen::Vector2d, 3> p{ map[faces.Vertex(f, 0)], map[faces.Vertex(f, 1)], map[faces.Vertex(f, 2)] };
  if (period > 0.0)
  {
    for (int c = 1; c < 3; ++c)
    {
      p[c].y() -= period * std::round((p[c].y() - p[0].y()) / period);
    }
  }
  return p;
}

double MapArea(const std::array<Eigen::Vector2d, 3>& p)
{
  return 0.5 * Cross2(p[1] - p[0], p[2] - p[0]);
}

/// The density of a rectangle [x0, x0 + width] × [y0, y0 + height] on an nx × ny cell grid that diffuses with no flux
/// through the sides, ∂ρ/∂t = Δ_h ρ with the five-point Laplacian: ρ(t) = Cᵀ (e^{−(λ_k + μ_l) t} ⊙ C ρ(0) Cᵀ) C, C the
/// orthonormal DCT-II, λ_k = (2 − 2 cos(π k / nx)) / h_x² (and μ_l) its eigenvalues. Exact at any t and positive
/// (e^{tΔ_h} is a positive operator), which the flux velocity −∇ρ/ρ needs.
class DiffusingDensity
{
public:
  DiffusingDensity(
    const Eigen::MatrixXd& cells, const Eigen::Vector2d& origin, const Eigen::Vector2d& size, bool periodicY)
    : Origin(origin)
    , Size(size)
    , PeriodicY(periodicY)
    , Cx(Dct(static_cast<int>(cells.rows())))
    , Cy(periodicY ? Dft(static_cast<int>(cells.cols())) : Dct(static_cast<int>(cells.cols())))
  {
    const int nx = static_cast<int>(cells.rows()), ny = static_cast<int>(cells.cols());
    this->Coefficients = this->Cx * cells * this->Cy.transpose();
    this->Floor = 1e-12 * std::max(cells.mean(), std::numeric_limits<double>::min());
    this->Hx = size.x() / nx;
    this->Hy = size.y() / ny;
    this->Lambda.resize(nx);
    this->Mu.resize(ny);
    for (int k = 0; k < nx; ++k)
    {
      this->Lambda[k] = (2.0 - 2.0 * std::cos(Pi * k / nx)) / (this->Hx * this->Hx);
    }
    for (int l = 0; l < ny; ++l)
    {
      // Periodic: rows 2m − 1 and 2m of the real DFT are the cosine and sine of frequency m (row n − 1 the
      // Nyquist cosine when n is even).
      const double angle = periodicY ? 2.0 * Pi * ((l + 1) / 2) / ny : Pi * l / ny;
      this->Mu[l] = (2.0 - 2.0 * std::cos(angle)) / (this->Hy * this->Hy);
    }
  }

  /// The velocity −∇ρ/ρ at time t on the (nx + 1) × (ny + 1) grid nodes: ρ the mean of the cells around a node, ∇ρ
  /// their differences; the normal component is 0 on the sides.
  void Velocity(double t, Eigen::MatrixXd& vx, Eigen::MatrixXd& vy) const
  {
    const int nx = static_cast<int>(this->Lambda.size()), ny = static_cast<int>(this->Mu.size());
    Eigen::MatrixXd damped(nx, ny);
    for (int k = 0; k < nx; ++k)
    {
      for (int l = 0; l < ny; ++l)
      {
        damped(k, l) = this->Coefficients(k, l) * std::exp(-(this->Lambda[k] + this->Mu[l]) * t);
      }
    }
    const Eigen::MatrixXd rho = this->Cx.transpose() * damped * this->Cy;
    vx.setZero(nx + 1, ny + 1);
    vy.setZero(nx + 1, ny + 1);
    for (int i = 0; i <= nx; ++i)
    {
      for (int j = 0; j <= ny; ++j)
      {
        const int i0 = std::max(0, i - 1), i1 = std::min(nx - 1, i);
        const int j0 = this->PeriodicY ? (j - 1 + ny) % ny : std::max(0, j - 1);
        const int j1 = this->PeriodicY ? j % ny : std::min(ny - 1, j);
        // Floored: an empty neighbourhood (no mass at all, only at t = 0) must not divide by zero.
        const double mean = std::max(0.25 * (rho(i0, j0) + rho(i1, j0) + rho(i0, j1) + rho(i1, j1)), this->Floor);
        const double dx = i0 == i1 ? 0.0 : 0.5 * (rho(i1, j0) + rho(i1, j1) - rho(i0, j0) - rho(i0, j1)) / this->Hx;
        const double dy = j0 == j1 ? 0.0 : 0.5 * (rho(i0, j1) + rho(i1, j1) - rho(i0, j0) - rho(i1, j0)) / this->Hy;
        vx(i, j) = -dx / mean;
        vy(i, j) = -dy / mean;
      }
    }
  }

  /// The smallest non-zero decay rate: the slowest mode's.
  double SlowestRate() const
  {
    const double a = this->Lambda.size() > 1 ? this->Lambda[1] : std::numeric_limits<double>::infinity();
    const double b = this->Mu.size() > 1 ? this->Mu[1] : std::numeric_limits<double>::infinity();
    return std::min(a, b);
  }

  Eigen::Vector2d Origin, Size;
  bool PeriodicY = false; // y has period Size.y() (the annulus's flat cylinder)

private:
  /// The orthonormal real DFT: the constant, then cos and sin of each frequency (and the Nyquist cosine).
  static Eigen::MatrixXd Dft(int n)
  {
    Eigen::MatrixXd c(n, n);
    for (int k = 0; k < n; ++k)
    {
      const int frequency = (k + 1) / 2;
      const bool nyquist = n % 2 == 0 && k == n - 1, sine = k % 2 == 0 && k > 0 && !nyquist;
      for (int j = 0; j < n; ++j)
      {
        const double angle = 2.0 * Pi * frequency * j / n;
        c(k, j) = k == 0 || nyquist ? (nyquist ? std::cos(Pi * j) : 1.0) / std::sqrt(double(n))
                                    : std::sqrt(2.0 / n) * (sine ? std::sin(angle) : std::cos(angle));
      }
    }
    return c;
  }

  static Eigen::MatrixXd Dct(int n)
  {
    Eigen::MatrixXd c(n, n);
    for (int k = 0; k < n; ++k)
    {
      for (int j = 0; j < n; ++j)
      {
        c(k, j) = std::sqrt((k == 0 ? 1.0 : 2.0) / n) * std::cos(Pi * k * (j + 0.5) / n);
      }
    }
    return c;
  }

  Eigen::MatrixXd Cx, Cy, Coefficients;
  double Hx = 1.0, Hy = 1.0, Floor = 0.0;
  std::vector<double> Lambda, Mu;
};

/// Bilinear interpolation of node values at x, clamped to the rectangle.
Eigen::Vector2d Interpolate(const Eigen::MatrixXd& vx, const Eigen::MatrixXd& vy, const DiffusingDensity& density,
  const Eigen::Vector2d& x)
{
  const int nx = static_cast<int>(vx.rows()) - 1, ny = static_cast<int>(vx.cols()) - 1;
  const double s = std::clamp((x.x() - density.Origin.x()) / density.Size.x() * nx, 0.0, double(nx));
  double r = (x.y() - density.Origin.y()) / density.Size.y() * ny;
  r = density.PeriodicY ? r - ny * std::floor(r / ny) : std::clamp(r, 0.0, double(ny));
  const int i = std::min(nx - 1, static_cast<int>(s)), j = std::min(ny - 1, static_cast<int>(r));
  const double a = s - i, b = r - j;
  auto blend = [&](const Eigen::MatrixXd& v) {
    return (1 - a) * (1 - b) * v(i, j) + a * (1 - b) * v(i + 1, j) + (1 - a) * b * v(i, j + 1) + a * b * v(i + 1, j + 1);
  };
  return Eigen::Vector2d(blend(vx), blend(vy));
}

/// Area of the polygon `polygon` clipped to the box [low, high] (Sutherland–Hodgman against its four sides).
double ClippedArea(std::vector<Eigen::Vector2d> polygon, const Eigen::Vector2d& low, const Eigen::Vector2d& high)
{
  for (int side = 0; side < 4 && !polygon.empty(); ++side)
  {
    const int axis = side % 2;
    const double bound = side < 2 ? low[axis] : high[axis], sign = side < 2 ? 1.0 : -1.0;
    std::vector<Eigen::Vector2d> clipped;
    for (size_t k = 0; k < polygon.size(); ++k)
    {
      const Eigen::Vector2d& p = polygon[k];
      const Eigen::Vector2d& q = polygon[(k + 1) % polygon.size()];
      const double dp = sign * (p[axis] - bound), dq = sign * (q[axis] - bound);
      if (dp >= 0.0)
      {
        clipped.push_back(p);
      }
      if ((dp >= 0.0) != (dq >= 0.0))
      {
        clipped.push_back(p + dp / (dp - dq) * (q - p));
      }
    }
    polygon.swap(clipped);
  }
  double area = 0.0;
  for (size_t k = 0; k < polygon.size(); ++k)
  {
    area += Cross2(polygon[k], polygon[(k + 1) % polygon.size()]);
  }
  return 0.5 * std::abs(area);
}

/// The density mass / map area on nx × ny cells: each face's mass is spread over the cells in proportion to the
/// area of its image in each (exact overlaps, so an even density rasterizes to an even one).
Eigen::MatrixXd RasterizedDensity(const FaceList& faces, const std::vector<double>& mass,
  const std::vector<Eigen::Vector2d>& map, const Eigen::Vector2d& origin, const Eigen::Vector2d& size, int nx, int ny,
  bool periodicY)
{
  Eigen::MatrixXd cells = Eigen::MatrixXd::Zero(nx, ny);
  const Eigen::Vector2d h(size.x() / nx, size.y() / ny);
  // Cell indices; with a periodic y they run past the grid (a face across the seam) and wrap where mass is added.
  auto cellOf = [&](const Eigen::Vector2d& p, int axis) {
    const int index = static_cast<int>(std::floor((p[axis] - origin[axis]) / h[axis]));
    return axis == 1 && periodicY ? index : std::clamp(index, 0, (axis == 0 ? nx : ny) - 1);
  };
  auto add = [&](int x, int y, double m) { cells(x, periodicY ? ((y % ny) + ny) % ny : y) += m; };
  for (int f = 0; f < faces.Size(); ++f)
  {
    const auto image = FaceImage(faces, map, f, periodicY ? size.y() : 0.0);
    const std::vector<Eigen::Vector2d> triangle(image.begin(), image.end());
    const double area = 0.5 * std::abs(Cross2(triangle[1] - triangle[0], triangle[2] - triangle[0]));
    Eigen::AlignedBox2d box;
    for (const Eigen::Vector2d& p : triangle)
    {
      box.extend(p);
    }
    const int x0 = cellOf(box.min(), 0), x1 = cellOf(box.max(), 0), y0 = cellOf(box.min(), 1),
              y1 = cellOf(box.max(), 1);
    if (x0 == x1 && y0 == y1)
    {
      add(x0, y0, mass[f]);
      continue;
    }
    if ((x1 - x0 + 1) * (y1 - y0 + 1) > 256)
    {
      // A triangle over many cells (a long sliver the flow stretched): its mass spread over the centroids of the
      // k² triangles of its regular subdivision, which bounds the work per triangle.
      const int k = 1 + static_cast<int>(std::sqrt(double((x1 - x0 + 1) * (y1 - y0 + 1))));
      for (int i = 0; i < k; ++i)
      {
        for (int j = 0; i + j < k; ++j)
        {
          for (int up = 0; up < (i + j + 1 < k ? 2 : 1); ++up)
          {
            const double a = (i + (up == 0 ? 1.0 : 2.0) / 3.0) / k, b = (j + (up == 0 ? 1.0 : 2.0) / 3.0) / k;
            const Eigen::Vector2d p = triangle[0] + a * (triangle[1] - triangle[0]) + b * (triangle[2] - triangle[0]);
            add(cellOf(p, 0), cellOf(p, 1), mass[f] / (k * k));
          }
        }
      }
      continue;
    }
    double covered = 0.0;
    std::vector<std::tuple<int, int, double>> overlaps;
    for (int x = x0; x <= x1; ++x)
    {
      for (int y = y0; y <= y1; ++y)
      {
        const Eigen::Vector2d low = origin + Eigen::Vector2d(x * h.x(), y * h.y());
        const double overlap = ClippedArea(triangle, low, low + h);
        if (overlap > 0.0)
        {
          overlaps.emplace_back(x, y, overlap);
          covered += overlap;
        }
      }
    }
    if (!(covered > 1e-12 * area) || overlaps.empty())
    {
      const Eigen::Vector2d centroid = (triangle[0] + triangle[1] + triangle[2]) / 3.0;
      add(cellOf(centroid, 0), cellOf(centroid, 1), mass[f]);
      continue;
    }
    for (const auto& [x, y, overlap] : overlaps)
    {
      add(x, y, mass[f] * overlap / covered);
    }
  }
  return cells / (h.x() * h.y());
}

} // namespace

struct DensityEqualizingWarp::Pass
{
  DiffusingDensity Density;
  std::vector<std::pair<double, double>> Steps; // (t, dt) of the forward steps
};

DensityEqualizingWarp::DensityEqualizingWarp() = default;
DensityEqualizingWarp::~DensityEqualizingWarp() = default;

int DensityEqualizingWarp::NumberOfSteps() const
{
  int steps = 0;
  for (const auto& pass : this->Passes)
  {
    steps += static_cast<int>(pass->Steps.size());
  }
  return steps;
}

namespace
{

/// x + dt v(t + dt/2, x + dt/2 v(t, x)) for every point (midpoint rule), the held coordinates kept; the error
/// estimate is the largest dt |v(t + dt/2, ·) − v(t, x)|.
double MidpointStep(const DiffusingDensity& density, double t, double dt, const std::vector<std::array<bool, 2>>& held,
  std::vector<Eigen::Vector2d>& x)
{
  Eigen::MatrixXd vx, vy;
  auto velocities = [&](double time, const std::vector<Eigen::Vector2d>& at) {
    density.Velocity(time, vx, vy);
    std::vector<Eigen::Vector2d> v(at.size());
    for (size_t i = 0; i < at.size(); ++i)
    {
      v[i] = Interpolate(vx, vy, density, at[i]);
      for (int c = 0; c < 2; ++c)
      {
        if (held[i][c])
        {
          v[i][c] = 0.0;
        }
      }
    }
    return v;
  };
  const std::vector<Eigen::Vector2d> v0 = velocities(t, x);
  std::vector<Eigen::Vector2d> half(x);
  for (size_t i = 0; i < x.size(); ++i)
  {
    half[i] += 0.5 * dt * v0[i];
  }
  const std::vector<Eigen::Vector2d> v1 = velocities(t + 0.5 * dt, half);
  double error = 0.0;
  const Eigen::Vector2d low = density.Origin, high = density.Origin + density.Size;
  for (size_t i = 0; i < x.size(); ++i)
  {
    const Eigen::Vector2d moved = x[i] + dt * v1[i];
    x[i].x() = std::clamp(moved.x(), low.x(), high.x());
    x[i].y() = density.PeriodicY
      ? moved.y() - density.Size.y() * std::floor((moved.y() - low.y()) / density.Size.y())
      : std::clamp(moved.y(), low.y(), high.y());
    error = std::max(error, std::abs(dt) * (v1[i] - v0[i]).norm());
  }
  return error;
}

} // namespace

bool DensityEqualizingWarp::Build(const FaceList& faces, const std::vector<Eigen::Vector3d>& points,
  const std::vector<Eigen::Vector2d>& map, const std::array<std::vector<char>, 2>& fixed, double balance,
  const DensityFlowOptions& options, std::string& error)
{
  this->Passes.clear();
  const int numFaces = faces.Size();
  const bool periodic = options.PeriodY > 0.0;
  Eigen::AlignedBox2d box;
  for (int f = 0; f < numFaces; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      box.extend(map[faces.Vertex(f, c)]);
    }
  }
  if (periodic)
  {
    box.min().y() = 0.0;
    box.max().y() = options.PeriodY;
  }
  const Eigen::Vector2d size = box.sizes();
  if (!(size.minCoeff() > 0.0))
  {
    error = "the map to balance is degenerate";
    return false;
  }
  // Mass per face: surface area^β · map area^(1−β), scaled to the rectangle's area (which the flow keeps).
  std::vector<double> mass(numFaces);
  double totalMass = 0.0;
  for (int f = 0; f < numFaces; ++f)
  {
    const double area = std::abs(MapArea(FaceImage(faces, map, f, options.PeriodY)));
    const Eigen::Vector3d& p = points[faces.Vertex(f, 0)];
    const double surface = 0.5 * (points[faces.Vertex(f, 1)] - p).cross(points[faces.Vertex(f, 2)] - p).norm();
    mass[f] = std::pow(surface, balance) * std::pow(area, 1.0 - balance);
    totalMass += mass[f];
  }
  if (!(totalMass > 0.0))
  {
    error = "the surface to balance has no area";
    return false;
  }
  for (double& m : mass)
  {
    m *= size.x() * size.y() / totalMass;
  }
  // The mesh's vertices are carried along only to rasterize the next pass's densities; the flow itself never
  // deforms a triangle, so it cannot fold one.
  std::vector<Eigen::Vector2d> advected(map);
  std::vector<std::array<bool, 2>> held(map.size());
  for (size_t v = 0; v < map.size(); ++v)
  {
    held[v] = { fixed[0][v] != 0, fixed[1][v] != 0 };
  }
  // Coarse to fine: the first grid moves mass at the scale of the whole map (the crown of a head, which the
  // conformal map shrinks most); each next grid, twice as fine, equalizes what the last one could not resolve.
  for (int cells = options.CoarsestCells; cells <= options.GridCells; cells *= 2)
  {
    const double side = std::max(size.x(), size.y()) / cells;
    const int nx = std::max(2, static_cast<int>(std::round(size.x() / side)));
    const int ny = std::max(2, static_cast<int>(std::round(size.y() / side)));
    const double cell = std::min(size.x() / nx, size.y() / ny);
    auto pass = std::make_unique<Pass>(
      Pass{ DiffusingDensity(
              RasterizedDensity(faces, mass, advected, box.min(), size, nx, ny, periodic), box.min(), size, periodic),
        {} });
    // ρ(·, t) is smooth on the grid's scale from t ~ cell²; the pass ends when the slowest mode is e^{−8} of itself.
    const double end = 8.0 / pass->Density.SlowestRate();
    double t = 0.0, dt = 0.01 * cell * cell;
    for (int attempt = 0; t < end && attempt < 4 * options.MaxSteps; ++attempt)
    {
      std::vector<Eigen::Vector2d> next(advected);
      // Accepted when the Euler and midpoint steps differ by less than a tenth of a cell.
      if (MidpointStep(pass->Density, t, dt, held, next) > 0.1 * cell)
      {
        dt *= 0.5;
        continue;
      }
      advected.swap(next);
      pass->Steps.emplace_back(t, dt);
      t += dt;
      dt = std::min(2.0 * dt, end - t);
      if (static_cast<int>(pass->Steps.size()) >= options.MaxSteps)
      {
        break;
      }
    }
    this->Passes.push_back(std::move(pass));
  }
  return true;
}

void DensityEqualizingWarp::Pullback(std::vector<Eigen::Vector2d>& x, const std::vector<std::array<bool, 2>>& held) const
{
  for (auto pass = this->Passes.rbegin(); pass != this->Passes.rend(); ++pass)
  {
    const auto& steps = (*pass)->Steps;
    for (auto step = steps.rbegin(); step != steps.rend(); ++step)
    {
      // Backwards from t + dt to t.
      MidpointStep((*pass)->Density, step->first + step->second, -step->second, held, x);
    }
  }
}

} // namespace boundaryquads
} // namespace cm
