// Internal steps of the boundary-aligned quads (BoundaryQuads.cxx, BoundaryQuadsPolygon.cxx): mixed boundary-value
// solves, point location in the image triangles and the lattice builder. Not installed.
#pragma once

#include "BoundaryQuads.h"
#include "DoubleCover.h"
#include "QuadExtraction.h"
#include "SparseCholesky.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <tuple>
#include <string>
#include <vector>

namespace cm
{
namespace boundaryquads
{

/// L x = b at the free vertices with x = values at the fixed ones, L restricted to the free vertices factored once
/// for any number of (values, b).
class DirichletSolver
{
public:
  DirichletSolver(const Eigen::SparseMatrix<double>& laplacian, const std::vector<char>& fixed);
  ~DirichletSolver();
  bool ok() const;
  /// x with x = values at the fixed vertices; `source` (per vertex, optional) is b.
  Eigen::VectorXd Solve(const Eigen::VectorXd& values, const Eigen::VectorXd* source = nullptr) const;

private:
  std::vector<int> Index; // per vertex: its free index or −1
  int Free = 0;
  std::vector<std::tuple<int, int, double>> Coupling; // (free row, fixed vertex, L entry)
  std::unique_ptr<SparseCholesky> Cholesky;
};

/// Solves L x = b at the free vertices with x = values at the fixed ones (one factorization). x^T L x is the
/// Dirichlet energy of the result.
bool SolveFixed(const Eigen::SparseMatrix<double>& laplacian, const std::vector<char>& fixed,
  const Eigen::VectorXd& values, const Eigen::VectorXd* source, Eigen::VectorXd& x, std::string& error);

/// Controls of the density-equalizing flow.
struct DensityFlowOptions
{
  int CoarsestCells = 16; // cells of the first density grid along the rectangle's longer side
  int GridCells = 64;     // of the last one; each pass doubles them
  int MaxSteps = 200;     // time steps per pass
  double PeriodY = 0.0;   // > 0: y is periodic with this period, on [0, PeriodY) (the annulus's flat cylinder)
};

/// Area balancing of a rectangle map by the density-equalizing flow of Gastner and Newman (BoundaryQuadsDensity.cxx):
/// a diffeomorphism Φ of the rectangle that moves each face's mass (surface area^β · map area^(1−β)) to where the
/// density is even, i.e. Φ(image of a face) has an area proportional to its mass. The density diffuses with no flux
/// through the sides and points move with its flux velocity −∇ρ/ρ, tangent to the sides and zero at the corners.
/// The lattice is pulled back through Φ (Pullback) and located in the conformal map, which stays as it is: no
/// triangle is deformed, so none can fold.
class DensityEqualizingWarp
{
public:
  DensityEqualizingWarp();
  ~DensityEqualizingWarp();
  /// Φ for `map` (rectangle coordinates; its bounding box is the rectangle), coordinate c held at the vertices with
  /// fixed[c] set. False with `error` when the map or the surface is degenerate.
  bool Build(const FaceList& faces, const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector2d>& map,
    const std::array<std::vector<char>, 2>& fixed, double balance, const DensityFlowOptions& options,
    std::string& error);
  /// x ← Φ⁻¹(x), integrated backwards through every pass; held[i][c] keeps coordinate c of x[i] (points on a side).
  void Pullback(std::vector<Eigen::Vector2d>& x, const std::vector<std::array<bool, 2>>& held) const;
  /// The time steps of all passes.
  int NumberOfSteps() const;

private:
  struct Pass;
  std::vector<std::unique_ptr<Pass>> Passes;
};

inline double Cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

struct ImageTriangle
{
  std::array<Eigen::Vector2d, 3> P;
  int Face;
};

/// Point location in the image triangles over the unit square: a uniform bucket grid, about one triangle per cell.
class ImageLocator
{
public:
  explicit ImageLocator(std::vector<ImageTriangle> triangles)
    : Triangles(std::move(triangles))
  {
    this->N = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(this->Triangles.size()))));
    std::vector<std::vector<int>> cells(this->N * this->N);
    for (int t = 0; t < static_cast<int>(this->Triangles.size()); ++t)
    {
      Eigen::Vector2d lo = this->Triangles[t].P[0], hi = lo;
      for (const auto& p : this->Triangles[t].P)
      {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      const int x0 = this->Cell(lo.x()), x1 = this->Cell(hi.x()), y0 = this->Cell(lo.y()), y1 = this->Cell(hi.y());
      for (int y = y0; y <= y1; ++y)
      {
        for (int x = x0; x <= x1; ++x)
        {
          cells[y * this->N + x].push_back(t);
        }
      }
    }
    this->Start.assign(1, 0);
    for (const auto& c : cells)
    {
      this->Items.insert(this->Items.end(), c.begin(), c.end());
      this->Start.push_back(static_cast<int>(this->Items.size()));
    }
  }

  /// The triangle whose smallest barycentric coordinate of q is largest (≥ 0 when q is inside), searched in q's
  /// cell and, when q is in none of its triangles, in the two rings around it.
  double Locate(const Eigen::Vector2d& q, int& best, Eigen::Vector3d& bary) const
  {
    best = -1;
    double score = -std::numeric_limits<double>::infinity();
    const int cx = this->Cell(q.x()), cy = this->Cell(q.y());
    for (int ring = 0; ring <= 2 && score < -1e-9; ++ring)
    {
      for (int y = std::max(0, cy - ring); y <= std::min(this->N - 1, cy + ring); ++y)
      {
        for (int x = std::max(0, cx - ring); x <= std::min(this->N - 1, cx + ring); ++x)
        {
          if (std::max(std::abs(x - cx), std::abs(y - cy)) != ring)
          {
            continue;
          }
          for (int k = this->Start[y * this->N + x]; k < this->Start[y * this->N + x + 1]; ++k)
          {
            Eigen::Vector3d b;
            const double s = this->Barycentric(this->Items[k], q, b);
            if (s > score)
            {
              score = s;
              best = this->Items[k];
              bary = b;
            }
          }
        }
      }
    }
    return score;
  }

  const ImageTriangle& Triangle(int t) const { return this->Triangles[t]; }

private:
  int Cell(double s) const { return std::clamp(static_cast<int>(std::floor(s * this->N)), 0, this->N - 1); }

  double Barycentric(int t, const Eigen::Vector2d& q, Eigen::Vector3d& b) const
  {
    const auto& p = this->Triangles[t].P;
    const Eigen::Vector2d d1 = p[1] - p[0], d2 = p[2] - p[0], r = q - p[0];
    const double det = Cross2(d1, d2);
    if (!(std::abs(det) > 1e-300))
    {
      return -std::numeric_limits<double>::infinity();
    }
    b[1] = Cross2(r, d2) / det;
    b[2] = Cross2(d1, r) / det;
    b[0] = 1.0 - b[1] - b[2];
    // A flipped image triangle overlaps the fold around it: used only where no positive triangle holds q.
    return det > 0.0 ? b.minCoeff() : b.minCoeff() - 10.0;
  }

  std::vector<ImageTriangle> Triangles;
  int N = 1;
  std::vector<int> Start, Items;
};

/// h along the oriented vertex pair a → b (edges are oriented low → high).
double Along(const MeshTopology& topology, const Eigen::VectorXd& h, int a, int b);

int BoundaryFace(const MeshTopology& topology, int a, int b);

double SegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// The lattice builder's state: the points as they are added.
struct PointAdder
{
  const SurfaceMesh& Mesh;
  BoundaryQuadMesh& Result;

  void Add(const Eigen::Vector3d& p, int i, int j, int face, int loop)
  {
    this->Result.Points.push_back(p);
    this->Result.Lattice.push_back({ i, j });
    this->Result.PointFace.push_back(face);
    this->Result.PointLoop.push_back(loop);
  }

  /// The point where the coordinate t (given per vertex of `path`, a chain of boundary vertices) reaches
  /// `target` (mod 1 when periodic): the first path edge that brackets it, interpolated linearly along that edge.
  bool AddOnPath(const MeshTopology& topology, const std::vector<int>& path, const std::vector<double>& t,
    double target, bool periodic, int i, int j, int loop)
  {
    for (size_t k = 0; k + 1 < path.size(); ++k)
    {
      const double a = t[k], b = t[k + 1];
      double lambda = -1.0;
      if (periodic)
      {
        const double forward = target - a - std::floor(target - a), backward = a - target - std::floor(a - target);
        if (b > a && forward <= b - a)
        {
          lambda = forward / (b - a);
        }
        else if (b < a && backward <= a - b)
        {
          lambda = backward / (a - b);
        }
      }
      else if (a != b && (a - target) * (b - target) <= 0.0)
      {
        lambda = (target - a) / (b - a);
      }
      if (lambda >= 0.0 && lambda <= 1.0)
      {
        const Eigen::Vector3d& pa = this->Mesh.Points[path[k]];
        const Eigen::Vector3d& pb = this->Mesh.Points[path[k + 1]];
        const Eigen::Vector3d p = lambda == 1.0 ? pb : (1.0 - lambda) * pa + lambda * pb;
        this->Result.MaxBoundaryDistance = std::max(this->Result.MaxBoundaryDistance, SegmentDistance(p, pa, pb));
        this->Add(p, i, j, BoundaryFace(topology, path[k], path[k + 1]), loop);
        return true;
      }
    }
    return false;
  }

  void AddInterior(const ImageLocator& locator, const Eigen::Vector2d& q, int i, int j)
  {
    int t = -1;
    Eigen::Vector3d b;
    if (locator.Locate(q, t, b) < -1e-9)
    {
      ++this->Result.LocationFallbacks;
    }
    const int f = locator.Triangle(t).Face;
    const int* v = this->Mesh.Faces.Begin(f);
    this->Add(b[0] * this->Mesh.Points[v[0]] + b[1] * this->Mesh.Points[v[1]] + b[2] * this->Mesh.Points[v[2]], i,
      j, f, -1);
  }
};

double PathLength(const SurfaceMesh& mesh, const std::vector<int>& path);

/// Arc length along a closed loop: arc[k] from loop[0] to loop[k], k = 0..n (arc[n] the loop's length).
std::vector<double> LoopArc(const SurfaceMesh& mesh, const std::vector<int>& loop);

/// One grid step: the quads' edge length for the target count (or the given counts) over the surface's area.
double GridStep(const SurfaceMesh& mesh, const BoundaryQuadOptions& options);

/// Loop vertices from position `from` to position `to` (inclusive), cyclically.
std::vector<int> LoopPath(const std::vector<int>& loop, int from, int to);

/// Image triangles (u, v) of the faces, v lifted per face along h when `h` is given (the annulus), with copies
/// shifted by ±1 in v where they overlap the unit square; counts the flipped ones.
std::vector<ImageTriangle> ImageTriangles(const MeshTopology& topology, const std::vector<Eigen::Vector2d>& map,
  const Eigen::VectorXd* h, int& flipped);

void MarkUnused(const MeshTopology& topology, std::vector<char>& fixed);

/// A corner of a rectilinear boundary polygon: its position in the boundary loop and the quads that meet there
/// (1 at a convex right angle, 3 at a reflex one). A chosen corner on a smooth stretch lies between loop vertices:
/// Spread ∈ (−½, ½] is its signed distance (in edges) from Position towards the next (> 0) or the previous vertex,
/// over which the flat metric spreads its turn, so that moving it turns the hole continuously.
struct PolygonCorner
{
  int Position = 0;
  int Valence = 1;
  double Spread = 0.0;
};

/// Whether the boundary loops make rectilinear polygons (LoopPolygons in BoundaryQuadsPolygon.h): an outer loop whose
/// right-angle turns (±π/2 within `tolerance`) have #convex − #reflex = 4, or with 3 or more loops a smooth one that
/// turns convexly; every other loop −4 or smooth; a reflex corner when there is one loop. `reason` says why not.
bool HasRectilinearLoops(
  const SurfaceMesh& mesh, const MeshTopology& topology, double tolerance, std::string* reason = nullptr);

/// The quads of such a surface (BoundaryQuadsPolygon.cxx): fills `result`'s map, lattice, points, quads and
/// corners; false with `error` set when the polygons cannot be built.
bool PolygonQuads(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::VectorXd& weights,
  const Eigen::SparseMatrix<double>& laplacian, const BoundaryQuadOptions& options, BoundaryQuadMesh& result,
  std::string& error);

/// The quads of any other surface with boundary (genus ≥ 1, or a planar domain without a convex or rectilinear
/// outer loop; BoundaryQuadsSymmetric.cxx): the symmetric part of an integer grid map of a symmetric form of the
/// double, its first sheet. Fills `result`'s points, point faces and loops, quads and FormsGenus, SymmetricForm,
/// FormZeros, BoundarySnap; false with `error` set when no candidate form gives a valid quad mesh.
bool SymmetricFormQuads(const SurfaceMesh& mesh, const MeshTopology& topology, const BoundaryQuadOptions& options,
  BoundaryQuadMesh& result, std::string& error);

/// Quads with a corner whose normal opposes the normal of the input triangle its point lies in (BoundaryQuads.cxx).
int CountFoldedQuads(const SurfaceMesh& mesh, const BoundaryQuadMesh& quads);

/// The quads a boundary turn asks for at its vertex: 1 within `tolerance` of a convex right angle (turning π/2),
/// 3 of a reflex one (−π/2), else 2 (a regular boundary vertex).
inline int CornerQuadsOfTurn(double turning, double tolerance)
{
  constexpr double halfPi = 1.57079632679489661923;
  return std::abs(turning - halfPi) <= tolerance ? 1 : std::abs(turning + halfPi) <= tolerance ? 3 : 2;
}

/// Whether a fixed-point triangle chart (IntegerGridMap::One units) is positively oriented, exactly.
inline bool PositiveChart(const std::array<std::array<std::int64_t, 2>, 3>& c)
{
  return static_cast<__int128>(c[1][0] - c[0][0]) * (c[2][1] - c[0][1]) -
    static_cast<__int128>(c[1][1] - c[0][1]) * (c[2][0] - c[0][0]) > 0;
}

/// The first sheet's quads of a closed quad mesh of the double (those whose centre lies on it), with their boundary
/// points moved onto the nearest input boundary edge (BoundaryQuadsSymmetric.cxx): fills `result`'s points, point
/// faces (input faces) and loops, quads, BoundarySnap and MaxBoundaryDistance.
void FirstSheetQuads(const SurfaceMesh& mesh, const MeshTopology& topology, const DoubleCover& cover,
  const QuadMesh& quads, BoundaryQuadMesh& result);

/// The symmetric part S_F = A_F + R^{k_F} ρ A_{σF} of a grid atlas A of the double (σ its involution; the gauge k
/// and its global rotation solved so that S is seamless and every boundary edge lies on an integer iso-line), with
/// every vertex that is not singular moved one fixed-point unit off the integer lines (BoundaryQuadsConeDouble.cxx).
bool SymmetrizeConeAtlas(const MeshTopology& topology, const std::vector<int>& involution, const GridAtlas& atlas,
  GridAtlas& result, std::string& error);

/// Corner quads of a surface with boundary (BoundaryQuadsConeDouble.cxx): cones of valence 2k on the double at the
/// sharp boundary turns of k quads (convex 1, reflex 3), when they alone satisfy Gauss–Bonnet there; the cone grid
/// map of the double, its symmetric part, the first sheet's quads. False with `error` (the reason) otherwise.
bool CornerConeQuads(const SurfaceMesh& mesh, const MeshTopology& topology, const BoundaryQuadOptions& options,
  BoundaryQuadMesh& result, std::string& error);

} // namespace boundaryquads
} // namespace cm
