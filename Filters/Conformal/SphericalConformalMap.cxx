#include "SphericalConformalMap.h"

#include "CotanOperators.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <limits>

namespace cm
{

namespace
{

using Complex = std::complex<double>;

double Since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Discrete harmonic map to the plane with the vertices `fixed` at `positions`: L_II z_I = −L_IB z_B.
bool SolveDirichlet(const MeshTopology& topology, const Eigen::VectorXd& weights, const std::array<int, 3>& fixed,
  const std::array<Complex, 3>& positions, std::vector<Complex>& z, double& factorMs, std::string& error)
{
  const int n = topology.NumberOfVertices();
  std::vector<int> unknown(n, -1);
  int m = 0;
  for (int v = 0; v < n; ++v)
  {
    if (topology.IsVertexUsed(v) && v != fixed[0] && v != fixed[1] && v != fixed[2])
    {
      unknown[v] = m++;
    }
  }
  z.assign(n, Complex(0.0, 0.0));
  for (int k = 0; k < 3; ++k)
  {
    z[fixed[k]] = positions[k];
  }
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, 2);
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    const auto& ev = topology.EdgeVertices(e);
    for (int side = 0; side < 2; ++side)
    {
      const int u = ev[side], v = ev[1 - side];
      if (unknown[u] >= 0 && unknown[v] < 0)
      {
        rhs(unknown[u], 0) += weights[e] * z[v].real();
        rhs(unknown[u], 1) += weights[e] * z[v].imag();
      }
    }
  }
  const auto start = std::chrono::steady_clock::now();
  const Eigen::SparseMatrix<double> A = ReducedCotanLaplacian(topology, weights, unknown, m);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  factorMs += Since(start);
  if (solver.info() != Eigen::Success)
  {
    error = "the cotan Laplacian of the punctured surface could not be factored";
    return false;
  }
  const Eigen::MatrixXd x = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !x.allFinite())
  {
    error = "the planar harmonic map could not be solved (non-finite solution)";
    return false;
  }
  for (int v = 0; v < n; ++v)
  {
    if (unknown[v] >= 0)
    {
      z[v] = Complex(x(unknown[v], 0), x(unknown[v], 1));
    }
  }
  return true;
}

// Angenent–Haker: the discrete harmonic map to the plane with a pole at the centroid of `face`,
// L z = b with b_i = (∂_u − i ∂_v) φ_i on that face (the weak form of Δz = (∂_u − i ∂_v) δ_p), so that z ≈ 1/(w − p)
// near the pole and is discrete harmonic (conformal) at every vertex. L is singular with b ⟂ constants: one vertex
// off the face is pinned to 0.
bool SolveDipole(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::VectorXd& weights, int face,
  std::vector<Complex>& z, double& factorMs, std::string& error)
{
  const int n = topology.NumberOfVertices();
  const auto t = Triangle(mesh, face);
  int pinned = -1;
  for (int v = 0; v < n && pinned < 0; ++v)
  {
    if (topology.IsVertexUsed(v) && v != t[0] && v != t[1] && v != t[2])
    {
      pinned = v;
    }
  }
  std::vector<int> unknown(n, -1);
  int m = 0;
  for (int v = 0; v < n; ++v)
  {
    if (topology.IsVertexUsed(v) && v != pinned)
    {
      unknown[v] = m++;
    }
  }
  // ∇φ_i = n × (opposite edge, counterclockwise) / (2A) in the face's frame (u along edge 0→1).
  const auto& P = mesh.Points;
  const Eigen::Vector3d e1 = P[t[1]] - P[t[0]], e2 = P[t[2]] - P[t[0]];
  const Eigen::Vector3d normal = e1.cross(e2);
  const double twiceArea = normal.norm();
  const Eigen::Vector3d u = e1.normalized(), v = normal.cross(e1).normalized();
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, 2);
  for (int k = 0; k < 3; ++k)
  {
    const Eigen::Vector3d opposite = P[t[(k + 2) % 3]] - P[t[(k + 1) % 3]];
    const Eigen::Vector3d gradient = normal.normalized().cross(opposite) / twiceArea;
    rhs(unknown[t[k]], 0) = gradient.dot(u);
    rhs(unknown[t[k]], 1) = -gradient.dot(v);
  }
  const auto start = std::chrono::steady_clock::now();
  const Eigen::SparseMatrix<double> A = ReducedCotanLaplacian(topology, weights, unknown, m);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  factorMs += Since(start);
  if (solver.info() != Eigen::Success)
  {
    error = "the cotan Laplacian with one vertex pinned could not be factored";
    return false;
  }
  const Eigen::MatrixXd x = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !x.allFinite())
  {
    error = "the planar conformal map could not be solved (non-finite solution)";
    return false;
  }
  z.assign(n, Complex(0.0, 0.0));
  for (int w = 0; w < n; ++w)
  {
    if (unknown[w] >= 0)
    {
      z[w] = Complex(x(unknown[w], 0), x(unknown[w], 1));
    }
  }
  return true;
}

double MinAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  auto angle = [](const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r) {
    return std::atan2((q - p).cross(r - p).norm(), (q - p).dot(r - p));
  };
  return std::min({ angle(a, b, c), angle(b, c, a), angle(c, a, b) });
}

// Inverse stereographic projection, orientation preserving for the outward normal (0 ↦ north pole).
Eigen::Vector3d InverseStereographic(Complex q)
{
  const double r2 = std::norm(q);
  if (!std::isfinite(r2))
  {
    return Eigen::Vector3d(0.0, 0.0, -1.0);
  }
  return Eigen::Vector3d(2.0 * q.real(), 2.0 * q.imag(), 1.0 - r2) / (1.0 + r2);
}

// Steps 1 and 2 of the header: Tutte embeddings (for positive weights) into a triangle, re-anchored.
bool MapTwoDirichlet(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::VectorXd& weights,
  int puncture, std::vector<Complex>& q, int& anchor, double& factorMs, std::string& error)
{
  const int numFaces = mesh.NumberOfFaces();
  const auto& P = mesh.Points;
  const auto N = Triangle(mesh, puncture);
  const Eigen::Vector3d e1 = P[N[1]] - P[N[0]], e2 = P[N[2]] - P[N[0]];
  const Eigen::Vector3d u = e1.normalized(), v = e1.cross(e2).cross(e1).normalized();
  const double len = e1.norm();
  const std::array<Complex, 3> corners{ Complex(0.0, 0.0), Complex(1.0, 0.0),
    std::conj(Complex(e2.dot(u), e2.dot(v)) / len) };
  std::vector<Complex> z;
  if (!SolveDirichlet(topology, weights, N, corners, z, factorMs, error))
  {
    return false;
  }
  // 2. The anchor face: centroid deepest inside the triangle (farthest from its three sides).
  double depth = -std::numeric_limits<double>::infinity();
  for (int f = 0; f < numFaces; ++f)
  {
    if (f == puncture)
    {
      continue;
    }
    const auto t = Triangle(mesh, f);
    const Complex centre = (z[t[0]] + z[t[1]] + z[t[2]]) / 3.0;
    double d = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k)
    {
      const Complex side = corners[(k + 1) % 3] - corners[k];
      d = std::min(d, std::abs(std::imag(std::conj(side) * (centre - corners[k]))) / std::abs(side));
    }
    if (d > depth)
    {
      depth = d;
      anchor = f;
    }
  }
  const auto S = Triangle(mesh, anchor);
  const Complex zS = (z[S[0]] + z[S[1]] + z[S[2]]) / 3.0;
  const std::array<Complex, 3> inverted{ 1.0 / (z[S[0]] - zS), 1.0 / (z[S[1]] - zS), 1.0 / (z[S[2]] - zS) };
  return SolveDirichlet(topology, weights, S, inverted, q, factorMs, error);
}

// The linear maps are conformal away from their pole (the face sent to ∞, at the south pole) but not on the few
// rings around it, where the discrete pole is not 1/(w − p), and the discrete pole pollutes the rest at O(h).
// Alternating Schwarz iterations remove both: the southern cap z < δ and the northern cap z > −δ are re-solved in
// turn as Dirichlet problems of the cotan Laplacian in the stereographic chart centred on the cap (w = (x + iy) /
// (1 ∓ z)), the other vertices giving the boundary values. The caps are fixed from the first map and each is
// factored once; the fixpoint is discrete harmonic in both charts, with no pole anywhere.
struct CapSolver
{
  bool South = true;
  std::vector<int> Unknown;
  std::vector<int> Vertices;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> Solver;

  Complex Chart(const Eigen::Vector3d& p) const
  {
    return Complex(p.x(), p.y()) / (this->South ? 1.0 - p.z() : 1.0 + p.z());
  }
  Eigen::Vector3d Inverse(double u, double v) const
  {
    const double r2 = u * u + v * v;
    return Eigen::Vector3d(2.0 * u, 2.0 * v, this->South ? r2 - 1.0 : 1.0 - r2) / (r2 + 1.0);
  }
};

bool FactorCap(const MeshTopology& topology, const Eigen::VectorXd& weights, const std::vector<Eigen::Vector3d>& x,
  bool south, double overlap, CapSolver& cap, double& factorMs)
{
  const int n = topology.NumberOfVertices();
  cap.South = south;
  cap.Unknown.assign(n, -1);
  cap.Vertices.clear();
  for (int v = 0; v < n; ++v)
  {
    if (topology.IsVertexUsed(v) && (south ? x[v].z() < overlap : x[v].z() > -overlap))
    {
      cap.Unknown[v] = static_cast<int>(cap.Vertices.size());
      cap.Vertices.push_back(v);
    }
  }
  // A cap with no vertex outside it (a very coarse mesh, e.g. a tetrahedron) has no boundary values: its
  // Laplacian is singular. Such a cap is left out (empty), the map stays the linear one there.
  bool bounded = false;
  for (int v = 0; v < n && !bounded; ++v)
  {
    bounded = topology.IsVertexUsed(v) && cap.Unknown[v] < 0;
  }
  if (!bounded)
  {
    cap.Unknown.assign(n, -1);
    cap.Vertices.clear();
    return true;
  }
  const auto start = std::chrono::steady_clock::now();
  cap.Solver.compute(
    ReducedCotanLaplacian(topology, weights, cap.Unknown, static_cast<int>(cap.Vertices.size())));
  factorMs += Since(start);
  return cap.Solver.info() == Eigen::Success;
}

bool SolveCap(const MeshTopology& topology, const Eigen::VectorXd& weights, const CapSolver& cap,
  std::vector<Eigen::Vector3d>& x)
{
  const int m = static_cast<int>(cap.Vertices.size());
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, 2);
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    const auto& ev = topology.EdgeVertices(e);
    for (int side = 0; side < 2; ++side)
    {
      const int u = ev[side], v = ev[1 - side];
      if (cap.Unknown[u] >= 0 && cap.Unknown[v] < 0)
      {
        const Complex w = cap.Chart(x[v]);
        rhs(cap.Unknown[u], 0) += weights[e] * w.real();
        rhs(cap.Unknown[u], 1) += weights[e] * w.imag();
      }
    }
  }
  const Eigen::MatrixXd w = cap.Solver.solve(rhs);
  if (cap.Solver.info() != Eigen::Success || !w.allFinite())
  {
    return false;
  }
  for (int k = 0; k < m; ++k)
  {
    x[cap.Vertices[k]] = cap.Inverse(w(k, 0), w(k, 1));
  }
  return true;
}

bool RepairPole(const MeshTopology& topology, const Eigen::VectorXd& weights, std::vector<Eigen::Vector3d>& x,
  int iterations, double& factorMs, std::string& error)
{
  if (iterations <= 0)
  {
    return true;
  }
  const double overlap = 0.25;
  CapSolver south, north;
  if (!FactorCap(topology, weights, x, true, overlap, south, factorMs) ||
    !FactorCap(topology, weights, x, false, overlap, north, factorMs))
  {
    error = "the cotan Laplacian of a hemisphere could not be factored";
    return false;
  }
  // On a very coarse mesh a cap's boundary vertex can sit at the pole of the cap's chart (a tetrahedron): the
  // sweeps are then left out and the linear map kept (its bijectivity is checked like any other's).
  const std::vector<Eigen::Vector3d> linear = x;
  for (int k = 0; k < iterations; ++k)
  {
    if ((!south.Vertices.empty() && !SolveCap(topology, weights, south, x)) ||
      (!north.Vertices.empty() && !SolveCap(topology, weights, north, x)))
    {
      x = linear;
      return true;
    }
  }
  return true;
}

// Chord triangles of slivers can flip although the map is bijective in its conformal chart (three nearly
// collinear points on an image circle; stereographic projection bends lines). Each pass moves the vertices of the
// flipped faces to the normalized mean of their neighbours; more passes widen the moved set by one ring.
int UntangleOnSphere(const SurfaceMesh& mesh, const MeshTopology& topology, std::vector<Eigen::Vector3d>& x)
{
  const int numFaces = mesh.NumberOfFaces();
  auto flipped = [&](int f) {
    const auto t = Triangle(mesh, f);
    return !(x[t[0]].dot(x[t[1]].cross(x[t[2]])) > 0.0);
  };
  std::vector<char> moving(topology.NumberOfVertices(), 0);
  int count = 0;
  for (int pass = 0; pass < 30; ++pass)
  {
    count = 0;
    for (int f = 0; f < numFaces; ++f)
    {
      if (flipped(f))
      {
        ++count;
        for (int v : Triangle(mesh, f))
        {
          moving[v] = 1;
        }
      }
    }
    if (count == 0)
    {
      break;
    }
    for (int sweep = 0; sweep < 5; ++sweep)
    {
      for (int v = 0; v < topology.NumberOfVertices(); ++v)
      {
        if (!moving[v])
        {
          continue;
        }
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (int i = 0; i < topology.VertexDegree(v); ++i)
        {
          const auto& ev = topology.EdgeVertices(topology.VertexEdge(v, i));
          sum += x[ev[0] == v ? ev[1] : ev[0]];
        }
        x[v] = sum.normalized();
      }
    }
    if (pass % 3 == 2) // widen by one ring
    {
      std::vector<char> wider = moving;
      for (int e = 0; e < topology.NumberOfEdges(); ++e)
      {
        const auto& ev = topology.EdgeVertices(e);
        if (moving[ev[0]] || moving[ev[1]])
        {
          wider[ev[0]] = wider[ev[1]] = 1;
        }
      }
      moving.swap(wider);
    }
  }
  return count;
}

// Inverse stereographic projection of the planar map q, the pole repair, then the Möbius centring.
bool ProjectAndCentre(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::VectorXd& weights,
  const std::vector<Complex>& q,
  const std::vector<double>& vertexArea, const SphericalMapOptions& options, int puncture, int anchor,
  SphericalMap& result, std::string& error)
{
  // 3. Scale to a unit area-weighted geometric mean radius (a Möbius map; it only speeds up the centring),
  // project, centre.
  double logSum = 0.0, areaSum = 0.0;
  for (int i = 0; i < mesh.NumberOfPoints(); ++i)
  {
    if (vertexArea[i] > 0.0 && std::abs(q[i]) > 0.0)
    {
      logSum += vertexArea[i] * std::log(std::abs(q[i]));
      areaSum += vertexArea[i];
    }
  }
  const double scale = areaSum > 0.0 ? std::exp(-logSum / areaSum) : 1.0;
  result.Sphere.assign(mesh.NumberOfPoints(), Eigen::Vector3d::Zero());
  for (int i = 0; i < mesh.NumberOfPoints(); ++i)
  {
    if (topology.IsVertexUsed(i))
    {
      result.Sphere[i] = InverseStereographic(scale * q[i]);
    }
  }
  result.PunctureFace = puncture;
  result.AnchorFace = anchor;
  if (!RepairPole(topology, weights, result.Sphere, options.SchwarzIterations, result.FactorizationMs, error))
  {
    return false;
  }

  result.UntangledFaces = 0;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const auto t = Triangle(mesh, f);
    const auto& X = result.Sphere;
    result.UntangledFaces += X[t[0]].dot(X[t[1]].cross(X[t[2]])) > 0.0 ? 0 : 1;
  }
  if (result.UntangledFaces > 0)
  {
    UntangleOnSphere(mesh, topology, result.Sphere);
  }

  // Möbius centring by Newton's method: moving by c changes the centroid by −2 J c to first order,
  // J = Σ w (I − x xᵀ).
  result.CentringIterations = 0;
  for (int iteration = 0;; ++iteration)
  {
    Eigen::Vector3d mu = Eigen::Vector3d::Zero();
    Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
    for (int i = 0; i < mesh.NumberOfPoints(); ++i)
    {
      const Eigen::Vector3d& x = result.Sphere[i];
      mu += vertexArea[i] * x;
      J += vertexArea[i] * (Eigen::Matrix3d::Identity() - x * x.transpose());
    }
    mu /= areaSum;
    J /= areaSum;
    result.CentroidNorm = mu.norm();
    if (result.CentroidNorm < options.CentringTolerance || iteration == options.MaxCentringIterations)
    {
      break;
    }
    Eigen::Vector3d c = 0.5 * J.ldlt().solve(mu);
    if (!c.allFinite())
    {
      error = "the Möbius centring diverged";
      return false;
    }
    if (c.norm() > 0.5)
    {
      c *= 0.5 / c.norm(); // damped far from the centre
    }
    for (auto& x : result.Sphere)
    {
      if (x.squaredNorm() > 0.0)
      {
        x = CentringMobius(c, x).normalized();
      }
    }
    result.CentringIterations = iteration + 1;
  }
  return true;
}

// Steps 1–3 of the header with the given edge weights; fills Sphere, PunctureFace, AnchorFace and the centring.
bool MapWithWeights(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::VectorXd& weights,
  bool dipole, const std::vector<double>& vertexArea, const SphericalMapOptions& options, SphericalMap& result,
  std::string& error)
{
  const int numFaces = mesh.NumberOfFaces();
  const auto& P = mesh.Points;
  // 1. Puncture the most regular face (largest smallest angle; lowest id on ties) and map the disk into a
  // triangle similar to it, clockwise so that the disk (whose boundary runs c → b → a) is counterclockwise.
  int puncture = 0;
  double best = -1.0;
  for (int f = 0; f < numFaces; ++f)
  {
    const auto t = Triangle(mesh, f);
    const double q = MinAngle(P[t[0]], P[t[1]], P[t[2]]);
    if (q > best)
    {
      best = q;
      puncture = f;
    }
  }
  std::vector<Complex> q;
  int anchor = -1;
  if (dipole)
  {
    if (!SolveDipole(mesh, topology, weights, puncture, q, result.FactorizationMs, error))
    {
      return false;
    }
    // The sign of the pole is a convention: make the planar image counterclockwise.
    double signedArea = 0.0;
    for (int f = 0; f < numFaces; ++f)
    {
      const auto t = Triangle(mesh, f);
      signedArea += f == puncture ? 0.0 : std::imag(std::conj(q[t[1]] - q[t[0]]) * (q[t[2]] - q[t[0]]));
    }
    if (signedArea < 0.0)
    {
      for (auto& w : q)
      {
        w = std::conj(w);
      }
    }
  }
  else if (!MapTwoDirichlet(mesh, topology, weights, puncture, q, anchor, result.FactorizationMs, error))
  {
    return false;
  }
  return ProjectAndCentre(mesh, topology, weights, q, vertexArea, options, puncture, anchor, result, error);
}

// Flips, degree and distortion of the current result.Sphere.
void Measure(const SurfaceMesh& mesh, SphericalMap& result)
{
  const int numFaces = mesh.NumberOfFaces();
  const auto& P = mesh.Points;
  const auto& X = result.Sphere;
  result.Distortion.assign(numFaces, 0.0);
  result.AreaRatio.assign(numFaces, 0.0);
  result.FlippedFaces = 0;
  double solidAngle = 0.0, surfaceArea = 0.0, imageArea = 0.0;
  std::vector<double> area(numFaces), image(numFaces);
  for (int f = 0; f < numFaces; ++f)
  {
    const auto t = Triangle(mesh, f);
    const Eigen::Vector3d &a = X[t[0]], &b = X[t[1]], &c = X[t[2]];
    const double det = a.dot(b.cross(c));
    result.FlippedFaces += det > 0.0 ? 0 : 1;
    solidAngle += 2.0 * std::atan2(det, 1.0 + a.dot(b) + b.dot(c) + c.dot(a));
    area[f] = 0.5 * (P[t[1]] - P[t[0]]).cross(P[t[2]] - P[t[0]]).norm();
    image[f] = 0.5 * (b - a).cross(c - a).norm();
    surfaceArea += area[f];
    imageArea += image[f];
    result.Distortion[f] = TriangleConformalDistortion(P[t[0]], P[t[1]], P[t[2]], a, b, c);
  }
  result.Degree = solidAngle / (4.0 * M_PI);
  result.Bijective = result.FlippedFaces == 0 && std::abs(result.Degree - 1.0) < 1e-6;
  double weighted = 0.0;
  result.MaxDistortion = 0.0;
  result.MinAreaRatio = std::numeric_limits<double>::infinity();
  result.MaxAreaRatio = 0.0;
  for (int f = 0; f < numFaces; ++f)
  {
    weighted += area[f] * result.Distortion[f];
    result.MaxDistortion = std::max(result.MaxDistortion, result.Distortion[f]);
    result.AreaRatio[f] = (image[f] / imageArea) / (area[f] / surfaceArea);
    result.MinAreaRatio = std::min(result.MinAreaRatio, result.AreaRatio[f]);
    result.MaxAreaRatio = std::max(result.MaxAreaRatio, result.AreaRatio[f]);
  }
  result.MeanDistortion = weighted / surfaceArea;
}

} // namespace

Eigen::Vector3d CentringMobius(const Eigen::Vector3d& c, const Eigen::Vector3d& x)
{
  const Eigen::Vector3d d = x - c;
  const double d2 = d.squaredNorm();
  return ((1.0 - c.squaredNorm()) * d - d2 * c) / d2;
}

std::vector<double> VertexAreas(const SurfaceMesh& mesh)
{
  std::vector<double> area(mesh.NumberOfPoints(), 0.0);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const auto t = Triangle(mesh, f);
    const double a =
      0.5 * (mesh.Points[t[1]] - mesh.Points[t[0]]).cross(mesh.Points[t[2]] - mesh.Points[t[0]]).norm() / 3.0;
    for (int v : t)
    {
      area[v] += a;
    }
  }
  return area;
}

double TriangleConformalDistortion(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
  const Eigen::Vector3d& A, const Eigen::Vector3d& B, const Eigen::Vector3d& C)
{
  // Edge vectors in an orthonormal frame of each triangle's own plane.
  auto frame = [](const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r) {
    const Eigen::Vector3d e1 = q - p, e2 = r - p;
    const Eigen::Vector3d u = e1.normalized(), v = e1.cross(e2).cross(e1).normalized();
    Eigen::Matrix2d m;
    m << e1.norm(), e2.dot(u), 0.0, e2.dot(v);
    return m;
  };
  const Eigen::Matrix2d source = frame(a, b, c), target = frame(A, B, C);
  if (!(std::abs(source.determinant()) > 0.0) || !(std::abs(target.determinant()) > 0.0))
  {
    return std::numeric_limits<double>::infinity();
  }
  const Eigen::Matrix2d M = target * source.inverse();
  const double s = M.squaredNorm(), d = std::abs(M.determinant());
  const double root = std::sqrt(std::max(0.0, s * s - 4.0 * d * d));
  const double s1 = std::sqrt(0.5 * (s + root)), s2 = std::sqrt(std::max(0.0, 0.5 * (s - root)));
  return s2 > 0.0 ? s1 / s2 : std::numeric_limits<double>::infinity();
}

bool ComputeSphericalConformalMap(const SurfaceMesh& mesh, const MeshTopology& topology,
  const SphericalMapOptions& options, SphericalMap& result, std::string& error)
{
  const auto start = std::chrono::steady_clock::now();
  result = SphericalMap();
  if (topology.NumberOfFaces() < 4 || topology.NumberOfComponents() != 1 || !topology.BoundaryLoops().empty() ||
    topology.Genus() != 0)
  {
    error = "the spherical map needs a closed connected genus-0 surface (this one has genus " +
      std::to_string(topology.Genus()) + ", " + std::to_string(topology.BoundaryLoops().size()) +
      " boundary loops and " + std::to_string(topology.NumberOfComponents()) + " components)";
    return false;
  }
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    if (mesh.Faces.Degree(f) != 3)
    {
      error = "the spherical map needs a triangle surface (face " + std::to_string(f) + " has " +
        std::to_string(mesh.Faces.Degree(f)) + " vertices)";
      return false;
    }
  }
  const std::vector<double> vertexArea = VertexAreas(mesh);
  const Eigen::VectorXd cotan = CotanWeights(topology, mesh.Points);
  // Attempts in order of conformality: the cotan map; with the weights clamped to dimensionless floors (cotan
  // weights are (cot α + cot β)/2, about 0.58 on equilateral triangles); last the two Tutte embeddings, bijective
  // in the plane for positive weights.
  // The very last attempts skip the Schwarz sweeps (whose caps have non-convex boundaries): the second
  // Tutte embedding is then the map, bijective in the plane, at the price of distortion around its anchor face.
  struct Attempt
  {
    bool Dipole;
    double Floor;
    bool Schwarz;
  };
  std::vector<Attempt> attempts{ { true, 0.0, true } };
  if (options.ClampWeightsOnFlips)
  {
    for (bool dipole : { true, false })
    {
      for (double floor : { 1e-3, 1e-2, 1e-1 })
      {
        attempts.push_back({ dipole, floor, true });
      }
    }
    for (double floor : { 1e-3, 1e-2, 1e-1 })
    {
      attempts.push_back({ false, floor, false });
    }
  }
  double factorMs = 0.0;
  bool first = true;
  for (const Attempt& attempt : attempts)
  {
    SphericalMap map;
    map.NegativeWeights = static_cast<int>((cotan.array() < 0.0).count());
    const Eigen::VectorXd weights = attempt.Floor > 0.0 ? Eigen::VectorXd(cotan.cwiseMax(attempt.Floor)) : cotan;
    SphericalMapOptions attemptOptions = options;
    attemptOptions.SchwarzIterations = attempt.Schwarz ? options.SchwarzIterations : 0;
    if (!MapWithWeights(mesh, topology, weights, attempt.Dipole, vertexArea, attemptOptions, map, error))
    {
      return false;
    }
    factorMs += map.FactorizationMs;
    map.WeightFloor = attempt.Floor;
    map.Method = std::string(attempt.Dipole ? "dipole" : "tutte") + (attempt.Schwarz ? "+schwarz" : "");
    Measure(mesh, map);
    if (first || map.FlippedFaces < result.FlippedFaces)
    {
      result = std::move(map);
      first = false;
    }
    if (result.Bijective)
    {
      break;
    }
  }
  result.FactorizationMs = factorMs;
  result.TotalMs = Since(start);
  return true;
}

} // namespace cm
