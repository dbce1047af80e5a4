#include "QuadMeshAnalysis.h"

#include "HomologyBasis.h"
#include "MeshValidation.h"
#include "EdgeKey.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <sstream>
#include <unordered_map>

namespace cm
{
namespace
{

constexpr double HalfPi = 1.57079632679489661923;

double AngleAt(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d u = a - p, v = b - p;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

std::vector<int> GraphDistances(const MeshTopology& topology, const std::vector<int>& sources)
{
  std::vector<int> distance(topology.NumberOfVertices(), -1);
  std::queue<int> queue;
  for (int s : sources)
  {
    if (distance[s] < 0)
    {
      distance[s] = 0;
      queue.push(s);
    }
  }
  while (!queue.empty())
  {
    const int u = queue.front();
    queue.pop();
    for (int i = 0; i < topology.VertexDegree(u); ++i)
    {
      const auto& ends = topology.EdgeVertices(topology.VertexEdge(u, i));
      const int w = ends[0] == u ? ends[1] : ends[0];
      if (distance[w] < 0)
      {
        distance[w] = distance[u] + 1;
        queue.push(w);
      }
    }
  }
  return distance;
}

// A flat chart of the quad-mesh metric around a vertex: the faces incident to the vertices within ChartRings − 1
// edges, developed in the plane with every quad a unit square (counterclockwise faces → counterclockwise squares).
struct Chart
{
  std::map<int, std::complex<double>> Z; // vertex → coordinate, centre at 0
  std::vector<int> Edges;
};

bool BuildChart(const MeshTopology& topology, const std::vector<int>& incidentQuads,
  const std::vector<char>& onBoundary, const std::vector<std::vector<int>>& vertexFaces, int centre, int rings,
  Chart& chart)
{
  // Inner vertices: within rings − 1 edges; each must be a regular interior vertex (the chart is then flat).
  std::map<int, int> depth{ { centre, 0 } };
  std::vector<int> frontier{ centre };
  for (int r = 1; r < rings; ++r)
  {
    std::vector<int> next;
    for (int u : frontier)
    {
      for (int i = 0; i < topology.VertexDegree(u); ++i)
      {
        const auto& ends = topology.EdgeVertices(topology.VertexEdge(u, i));
        const int w = ends[0] == u ? ends[1] : ends[0];
        if (depth.emplace(w, r).second)
        {
          next.push_back(w);
        }
      }
    }
    frontier = next;
  }
  std::vector<int> faces;
  for (const auto& [v, d] : depth)
  {
    if (onBoundary[v] || topology.VertexDegree(v) != 4 || incidentQuads[v] != 4)
    {
      return false;
    }
    faces.insert(faces.end(), vertexFaces[v].begin(), vertexFaces[v].end());
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  const FaceList& list = topology.GetFaces();
  std::map<int, bool> placed;
  for (int f : faces)
  {
    placed[f] = false;
  }
  // Seed: a face of the centre, its corner at the centre placed at 0 with the next edge along +x.
  const int seed = vertexFaces[centre].front();
  int c0 = 0;
  while (list.Vertex(seed, c0) != centre)
  {
    ++c0;
  }
  const std::complex<double> square[4] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  for (int i = 0; i < 4; ++i)
  {
    chart.Z[list.Vertex(seed, (c0 + i) % 4)] = square[i];
  }
  placed[seed] = true;
  std::queue<int> queue;
  queue.push(seed);
  const std::complex<double> I(0.0, 1.0);
  while (!queue.empty())
  {
    const int f = queue.front();
    queue.pop();
    for (int c = 0; c < 4; ++c)
    {
      const int e = topology.FaceEdge(f, c);
      for (int s = 0; s < topology.NumberOfEdgeSides(e); ++s)
      {
        const EdgeSide& side = topology.GetEdgeSide(e, s);
        auto it = placed.find(side.Face);
        if (side.Face == f || it == placed.end() || it->second)
        {
          continue;
        }
        // Face g traverses the edge from p to q (its corners k, k+1); the square continues to the left of p→q.
        const int g = side.Face, k = side.Corner;
        const int p = list.Vertex(g, k), q = list.Vertex(g, (k + 1) % 4);
        const std::complex<double> zp = chart.Z.at(p), zq = chart.Z.at(q);
        const std::complex<double> step = I * (zq - zp);
        const int r = list.Vertex(g, (k + 2) % 4), t = list.Vertex(g, (k + 3) % 4);
        const std::complex<double> zr = zq + step, zt = zp + step;
        for (auto [v, z] : { std::make_pair(r, zr), std::make_pair(t, zt) })
        {
          auto known = chart.Z.find(v);
          if (known == chart.Z.end())
          {
            chart.Z[v] = z;
          }
          else if (std::abs(known->second - z) > 1e-9)
          {
            return false; // not a flat simply connected patch
          }
        }
        it->second = true;
        queue.push(g);
      }
    }
  }
  for (int f : faces)
  {
    if (!placed[f])
    {
      return false;
    }
    for (int c = 0; c < 4; ++c)
    {
      chart.Edges.push_back(topology.FaceEdge(f, c));
    }
  }
  std::sort(chart.Edges.begin(), chart.Edges.end());
  chart.Edges.erase(std::unique(chart.Edges.begin(), chart.Edges.end()), chart.Edges.end());
  return true;
}

// Least-squares fit of polynomials f(z) = Σ_j c_j z^j (degree `degree`) to edge integrals ∫_e f dz of the
// columns of `cochains` (E × n complex) over the chart's edges; returns (degree+1) × n coefficients.
Eigen::MatrixXcd FitPolynomials(
  const MeshTopology& topology, const Chart& chart, const Eigen::MatrixXcd& cochains, int degree)
{
  const int rows = static_cast<int>(chart.Edges.size());
  Eigen::MatrixXcd M(rows, degree + 1);
  Eigen::MatrixXcd rhs(rows, cochains.cols());
  for (int r = 0; r < rows; ++r)
  {
    const int e = chart.Edges[r];
    const auto& ends = topology.EdgeVertices(e);
    const std::complex<double> za = chart.Z.at(ends[0]), zb = chart.Z.at(ends[1]);
    std::complex<double> pa = za, pb = zb;
    for (int j = 0; j <= degree; ++j)
    {
      M(r, j) = (pb - pa) / static_cast<double>(j + 1);
      pa *= za;
      pb *= zb;
    }
    rhs.row(r) = cochains.row(e);
  }
  return M.colPivHouseholderQr().solve(rhs);
}

std::vector<std::complex<double>> PolynomialRoots(const Eigen::VectorXcd& c)
{
  int degree = static_cast<int>(c.size()) - 1;
  const double scale = c.cwiseAbs().maxCoeff();
  while (degree > 0 && std::abs(c(degree)) <= 1e-12 * scale)
  {
    --degree;
  }
  std::vector<std::complex<double>> roots;
  if (degree < 1)
  {
    return roots;
  }
  Eigen::MatrixXcd companion = Eigen::MatrixXcd::Zero(degree, degree);
  for (int i = 1; i < degree; ++i)
  {
    companion(i, i - 1) = 1.0;
  }
  for (int i = 0; i < degree; ++i)
  {
    companion(i, degree - 1) = -c(i) / c(degree);
  }
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(companion, false);
  for (int i = 0; i < degree; ++i)
  {
    roots.push_back(solver.eigenvalues()(i));
  }
  return roots;
}

// Zeros of a holomorphic 1-form φ (edge cochain) by the argument principle on the medial cells: one cell around
// every vertex and one inside every quad, bounded by the segments joining the midpoints of consecutive sides.
// In a quad's chart dz is d·i^c on its side c, so f = φ/dz is known at the side midpoints up to the constant d;
// the winding of f around a cell, Σ arg(f_next / f) over its corners, counts the zeros of φ inside. Around a
// vertex of valence k the quad charts turn by i^k in total and dz ∝ w^(k/4 − 1) dw in the uniformizer w, so the
// order there is winding + k/4 − 1. Unlike sign changes of Re φ this has no ties on symmetric meshes. Returns
// false when a cell has negative order (φ too inaccurate there) or the orders do not add up to 2g − 2 = −χ.
// A zero inside a quad is reported at the quad's first vertex (the chart fit then finds it).
bool ZerosByArgumentPrinciple(const MeshTopology& topology, const FaceList& faces,
  const std::vector<std::vector<int>>& vertexFaces, const std::vector<int>& valence, const Eigen::VectorXcd& phi,
  std::vector<Zero>& zeros)
{
  constexpr double TwoPi = 6.28318530717958647692;
  const std::complex<double> I(0.0, 1.0);
  // φ along side c of quad f, in the quad's counterclockwise direction.
  auto side = [&](int f, int c) { return double(topology.FaceEdgeSign(f, c)) * phi(topology.FaceEdge(f, c)); };
  zeros.clear();
  int total = 0;
  for (int v = 0; v < topology.NumberOfVertices(); ++v)
  {
    if (!topology.IsVertexUsed(v))
    {
      continue;
    }
    double turning = 0.0;
    for (int f : vertexFaces[v])
    {
      int c = 0;
      while (faces.Vertex(f, c) != v)
      {
        ++c;
      }
      // From side c (v → corner c+1) to the reversed side c−1 (v → corner c−1), a quarter turn counterclockwise.
      const std::complex<double> out = side(f, c), next = -side(f, (c + 3) % 4);
      turning += std::arg(next / (I * out));
    }
    const double order = turning / TwoPi + valence[v] / 4.0 - 1.0;
    const int rounded = static_cast<int>(std::lround(order));
    if (rounded < 0)
    {
      return false;
    }
    if (rounded > 0)
    {
      zeros.push_back({ v, rounded });
      total += rounded;
    }
  }
  for (int f = 0; f < faces.Size(); ++f)
  {
    double turning = 0.0;
    for (int c = 0; c < 4; ++c)
    {
      turning += std::arg(side(f, (c + 1) % 4) / (I * side(f, c)));
    }
    const int rounded = static_cast<int>(std::lround(turning / TwoPi));
    if (rounded < 0)
    {
      return false;
    }
    if (rounded > 0)
    {
      zeros.push_back({ faces.Vertex(f, 0), rounded });
      total += rounded;
    }
  }
  return total == -topology.EulerCharacteristic();
}

std::string FormLabel(int i)
{
  return "zeta" + std::to_string(i + 1);
}

} // namespace

namespace
{

// The lattice Z^g + Ω Z^g ⊂ C^g with the flat metric ‖z‖² = Re zᵀ Y⁻¹ Re z + Im zᵀ Y⁻¹ Im z (Y = Im Ω), as a
// Euclidean lattice in R^2g: a basis LLL-reduced (δ = 0.99), kept both as Euclidean vectors (Euclid, columns)
// and as the corresponding complex lattice vectors (Complex, columns), plus the map z ↦ R^2g.
struct ReducedLattice
{
  Eigen::MatrixXd Euclid;
  Eigen::MatrixXcd Complex;
  Eigen::MatrixXd Embed; // 2g × 2g: x = Embed · (Re z, Im z)
  Eigen::MatrixXd R;     // upper triangular factor of Euclid = Q R
  Eigen::MatrixXd QT;

  Eigen::VectorXd ToEuclid(const Eigen::VectorXcd& z) const
  {
    Eigen::VectorXd x(2 * z.size());
    x << z.real(), z.imag();
    return this->Embed * x;
  }
};

ReducedLattice ReduceLattice(const Eigen::MatrixXcd& omega)
{
  const int g = static_cast<int>(omega.rows());
  const int n = 2 * g;
  const Eigen::MatrixXd Y = 0.5 * (omega.imag() + omega.imag().transpose());
  // ‖z‖² = xᵀ diag(Y⁻¹, Y⁻¹) x; with Y⁻¹ = L Lᵀ (Cholesky of Y⁻¹) the Euclidean image is Lᵀ applied blockwise.
  const Eigen::MatrixXd Yinv = Y.inverse();
  const Eigen::MatrixXd Lt = Eigen::LLT<Eigen::MatrixXd>(0.5 * (Yinv + Yinv.transpose())).matrixU();
  ReducedLattice lattice;
  lattice.Embed = Eigen::MatrixXd::Zero(n, n);
  lattice.Embed.topLeftCorner(g, g) = Lt;
  lattice.Embed.bottomRightCorner(g, g) = Lt;
  lattice.Complex.resize(g, n);
  lattice.Complex.leftCols(g) = Eigen::MatrixXcd::Identity(g, g);
  lattice.Complex.rightCols(g) = omega;
  lattice.Euclid.resize(n, n);
  for (int i = 0; i < n; ++i)
  {
    lattice.Euclid.col(i) = lattice.ToEuclid(lattice.Complex.col(i));
  }
  Eigen::MatrixXd& B = lattice.Euclid;
  Eigen::MatrixXcd& C = lattice.Complex;
  Eigen::MatrixXd mu(n, n);
  Eigen::VectorXd normStar(n);
  auto gramSchmidt = [&]()
  {
    Eigen::MatrixXd star = B;
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; j < i; ++j)
      {
        mu(i, j) = B.col(i).dot(star.col(j)) / normStar(j);
        star.col(i) -= mu(i, j) * star.col(j);
      }
      normStar(i) = star.col(i).squaredNorm();
    }
  };
  gramSchmidt();
  int k = 1;
  for (int iteration = 0; k < n && iteration < 100000; ++iteration)
  {
    for (int j = k - 1; j >= 0; --j)
    {
      const double q = std::round(mu(k, j));
      if (q != 0.0)
      {
        B.col(k) -= q * B.col(j);
        C.col(k) -= q * C.col(j);
        gramSchmidt();
      }
    }
    if (normStar(k) >= (0.99 - mu(k, k - 1) * mu(k, k - 1)) * normStar(k - 1))
    {
      ++k;
    }
    else
    {
      B.col(k).swap(B.col(k - 1));
      C.col(k).swap(C.col(k - 1));
      gramSchmidt();
      k = std::max(k - 1, 1);
    }
  }
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(B);
  lattice.R = qr.matrixQR().triangularView<Eigen::Upper>();
  lattice.QT = qr.householderQ().transpose();
  // Make the diagonal of R positive (flip rows of R and Qᵀ together).
  for (int i = 0; i < n; ++i)
  {
    if (lattice.R(i, i) < 0.0)
    {
      lattice.R.row(i) *= -1.0;
      lattice.QT.row(i) *= -1.0;
    }
  }
  return lattice;
}

// Integer coefficients c minimising ‖y − R c‖ (R upper triangular, y = Qᵀ x) by depth-first enumeration of the
// coordinates from the last one, each level visited outward from its centre (Schnorr–Euchner), pruned by the best
// squared distance found so far (`bound`, which must be finite). With `excludeZero` c = 0 is not a solution.
void Enumerate(const Eigen::MatrixXd& R, const Eigen::VectorXd& y, bool excludeZero, double& bound,
  Eigen::VectorXd& best)
{
  const int n = static_cast<int>(R.rows());
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
  std::vector<double> partial(n + 1, 0.0);
  std::function<void(int)> level = [&](int k)
  {
    if (k < 0)
    {
      if (excludeZero && c.cwiseAbs().maxCoeff() == 0.0)
      {
        return;
      }
      if (partial[0] < bound)
      {
        bound = partial[0];
        best = c;
      }
      return;
    }
    double rest = y(k);
    for (int j = k + 1; j < n; ++j)
    {
      rest -= R(k, j) * c(j);
    }
    const double centre = rest / R(k, k);
    const double nearest = std::round(centre);
    const double sign = centre >= nearest ? 1.0 : -1.0;
    // nearest, nearest ± 1, nearest ∓ 1, nearest ± 2, ...: non-decreasing distance to the centre, so the first
    // value beyond the bound ends this level (the bound only shrinks).
    for (int i = 0;; ++i)
    {
      const double value = nearest + sign * ((i % 2 == 1) ? (i + 1) / 2 : -(i / 2));
      const double d = R(k, k) * (value - centre);
      const double total = partial[k + 1] + d * d;
      if (!(total < bound))
      {
        break;
      }
      c(k) = value;
      partial[k] = total;
      level(k - 1);
    }
    c(k) = 0.0;
  };
  level(n - 1);
}

} // namespace

double LatticeDistance(const Eigen::MatrixXcd& omega, const Eigen::VectorXcd& mu, Eigen::VectorXcd* reduced)
{
  const ReducedLattice lattice = ReduceLattice(omega);
  const Eigen::VectorXd y = lattice.QT * lattice.ToEuclid(mu);
  const int n = static_cast<int>(y.size());
  // Babai's nearest plane gives a first candidate and a finite bound; the enumeration then finds the closest.
  Eigen::VectorXd c(n);
  for (int k = n - 1; k >= 0; --k)
  {
    double rest = y(k);
    for (int j = k + 1; j < n; ++j)
    {
      rest -= lattice.R(k, j) * c(j);
    }
    c(k) = std::round(rest / lattice.R(k, k));
  }
  double bound = (y - lattice.R * c).squaredNorm() * (1.0 + 1e-12) + 1e-300;
  Eigen::VectorXd best = c;
  Enumerate(lattice.R, y, false, bound, best);
  const Eigen::VectorXcd r = mu - lattice.Complex * best.cast<std::complex<double>>();
  if (reduced)
  {
    *reduced = r;
  }
  return lattice.ToEuclid(r).norm();
}

double ShortestLatticeVector(const Eigen::MatrixXcd& omega)
{
  const ReducedLattice lattice = ReduceLattice(omega);
  const int n = static_cast<int>(lattice.R.rows());
  double bound = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i)
  {
    bound = std::min(bound, lattice.Euclid.col(i).squaredNorm());
  }
  bound *= 1.0 + 1e-9;
  Eigen::VectorXd best = Eigen::VectorXd::Zero(n);
  Enumerate(lattice.R, Eigen::VectorXd::Zero(n), true, bound, best);
  return std::sqrt(bound);
}

Eigen::VectorXcd TranslationForm(const MeshTopology& topology)
{
  // Develop the quads face by face: face f's side at corner c (from corner c to c+1) is dz = d·i^c for the
  // value d of its corner-0 side (counterclockwise unit square). A neighbour across a side inherits that side's
  // value reversed; any disagreement is a rotation (holonomy ≠ 1). Values are exact (±1, ±i).
  const int nf = topology.NumberOfFaces();
  const int ne = topology.NumberOfEdges();
  Eigen::VectorXcd dz = Eigen::VectorXcd::Zero(ne);
  if (nf == 0)
  {
    return Eigen::VectorXcd();
  }
  const std::complex<double> turns[4] = { { 1, 0 }, { 0, 1 }, { -1, 0 }, { 0, -1 } };
  std::vector<char> known(ne, 0), placed(nf, 0);
  std::vector<int> faceTurn(nf, 0); // side at corner 0 of the face has dz = turns[faceTurn]
  std::queue<int> queue;
  auto place = [&](int f, int turn)
  {
    placed[f] = 1;
    faceTurn[f] = turn;
    for (int c = 0; c < 4; ++c)
    {
      const int e = topology.FaceEdge(f, c);
      const std::complex<double> value = double(topology.FaceEdgeSign(f, c)) * turns[(turn + c) % 4];
      if (!known[e])
      {
        known[e] = 1;
        dz[e] = value;
      }
      else if (dz[e] != value)
      {
        return false;
      }
    }
    queue.push(f);
    return true;
  };
  for (int start = 0; start < nf; ++start)
  {
    if (placed[start])
    {
      continue;
    }
    if (start > 0)
    {
      return Eigen::VectorXcd(); // several components
    }
    place(start, 0);
    while (!queue.empty())
    {
      const int f = queue.front();
      queue.pop();
      for (int c = 0; c < 4; ++c)
      {
        const int e = topology.FaceEdge(f, c);
        for (int s = 0; s < topology.NumberOfEdgeSides(e); ++s)
        {
          const EdgeSide& side = topology.GetEdgeSide(e, s);
          if (placed[side.Face])
          {
            continue;
          }
          // In the neighbour the side is at corner side.Corner with dz = sign · dz[e] = turns[turn + corner].
          const std::complex<double> along = double(topology.FaceEdgeSign(side.Face, side.Corner)) * dz[e];
          int turn = 0;
          while (turns[turn] != along)
          {
            ++turn;
          }
          if (!place(side.Face, (turn - side.Corner + 4) % 4))
          {
            return Eigen::VectorXcd();
          }
        }
      }
    }
  }
  // Every face must see its own turn on every side (faces placed early could disagree with later ones).
  for (int f = 0; f < nf; ++f)
  {
    for (int c = 0; c < 4; ++c)
    {
      const int e = topology.FaceEdge(f, c);
      if (double(topology.FaceEdgeSign(f, c)) * dz[e] != turns[(faceTurn[f] + c) % 4])
      {
        return Eigen::VectorXcd();
      }
    }
  }
  return dz;
}

namespace
{

// The surface M_Q triangulated for solving the holomorphic forms (QuadAnalysisOptions::Subdivision, GradeCones):
// every quad the unit square of its own frame (corners 0, 1, 1+i, i), split n × n, each small square cut along a
// diagonal into two right isosceles triangles whose hypotenuse is their refinement edge, then newest-vertex
// bisection (which keeps every triangle right isosceles and the mesh conforming) of the triangles near the
// cones. The cotan weights are those of the exact flat cone metric. The quad vertices keep their ids.
struct SolverMesh
{
  SurfaceMesh Triangles;
  Eigen::VectorXd Weights;
  /// Per quad edge (MeshTopology numbering): the solver vertices along it, from EdgeVertices(e)[0] to [1].
  std::vector<std::vector<int>> EdgePaths;
};

SolverMesh BuildSolverMesh(const SurfaceMesh& quads, const MeshTopology& topology,
  const std::vector<std::vector<int>>& vertexFaces, const QuadAnalysisOptions& options)
{
  const FaceList& faces = quads.Faces;
  const int nf = faces.Size();
  const int n = std::max(1, options.Subdivision);
  const std::complex<double> I(0.0, 1.0);
  const std::complex<double> square[4] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  SolverMesh solver;
  std::vector<Eigen::Vector3d>& points = solver.Triangles.Points;
  points = quads.Points;

  // Uniform subdivision: n − 1 points inside every edge (from EdgeVertices[0] to [1]), (n − 1)² inside every quad.
  std::vector<int> edgeFirst(topology.NumberOfEdges());
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    edgeFirst[e] = static_cast<int>(points.size());
    const auto& ends = topology.EdgeVertices(e);
    for (int j = 1; j < n; ++j)
    {
      const double t = double(j) / n;
      points.push_back((1.0 - t) * quads.Points[ends[0]] + t * quads.Points[ends[1]]);
    }
  }
  struct Triangle
  {
    int V[3];                     // V[0] is the newest vertex, V[1]–V[2] the refinement edge
    std::complex<double> Z[3];    // positions in the quad's frame (quad edge = 1)
    int Face;
  };
  std::vector<Triangle> triangles;
  std::vector<int> grid((n + 1) * (n + 1));
  for (int f = 0; f < nf; ++f)
  {
    const Eigen::Vector3d p[4] = { quads.Points[faces.Vertex(f, 0)], quads.Points[faces.Vertex(f, 1)],
      quads.Points[faces.Vertex(f, 2)], quads.Points[faces.Vertex(f, 3)] };
    auto id = [&](int i, int j) -> int& { return grid[j * (n + 1) + i]; };
    for (int c = 0; c < 4; ++c)
    {
      // Side c runs from corner c to c+1; position k = 0..n along it in grid coordinates.
      const int e = topology.FaceEdge(f, c);
      const bool forward = topology.FaceEdgeSign(f, c) > 0;
      for (int k = 0; k <= n; ++k)
      {
        int vertex;
        if (k == 0)
        {
          vertex = faces.Vertex(f, c);
        }
        else if (k == n)
        {
          vertex = faces.Vertex(f, (c + 1) % 4);
        }
        else
        {
          vertex = edgeFirst[e] + (forward ? k : n - k) - 1;
        }
        const int i = c == 0 ? k : (c == 1 ? n : (c == 2 ? n - k : 0));
        const int j = c == 0 ? 0 : (c == 1 ? k : (c == 2 ? n : n - k));
        id(i, j) = vertex;
      }
    }
    for (int j = 1; j < n; ++j)
    {
      for (int i = 1; i < n; ++i)
      {
        const double u = double(i) / n, v = double(j) / n;
        id(i, j) = static_cast<int>(points.size());
        points.push_back((1 - u) * (1 - v) * p[0] + u * (1 - v) * p[1] + u * v * p[2] + (1 - u) * v * p[3]);
      }
    }
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const std::complex<double> za = (double(i) + I * double(j)) / double(n);
        const std::complex<double> zb = za + 1.0 / n, zc = za + (1.0 + I) / double(n), zd = za + I / double(n);
        const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
        triangles.push_back({ { b, c, a }, { zb, zc, za }, f });
        triangles.push_back({ { d, a, c }, { zd, za, zc }, f });
      }
    }
  }

  // Cones (interior vertices of valence k > 4, angle kπ/2 > 2π): positions in the frames of the quads within
  // GradingRadius, by developing the quads outward from the cone.
  struct ConeInFrame
  {
    std::complex<double> Position;
    double Exponent;
  };
  std::vector<std::vector<ConeInFrame>> faceCones(nf);
  std::unordered_map<std::uint64_t, int> midpoints;
  if (options.GradeCones)
  {
    std::vector<int> seen(nf, -1);
    std::vector<std::array<std::complex<double>, 4>> developed(nf);
    for (int v = 0; v < quads.NumberOfPoints(); ++v)
    {
      const int k = topology.VertexDegree(v);
      if (k <= 4 || vertexFaces[v].size() != static_cast<size_t>(k))
      {
        continue;
      }
      const double exponent = 1.0 - 0.8 * 4.0 / k;
      std::queue<int> queue;
      for (int f : vertexFaces[v])
      {
        int c0 = 0;
        while (faces.Vertex(f, c0) != v)
        {
          ++c0;
        }
        seen[f] = v;
        for (int c = 0; c < 4; ++c)
        {
          developed[f][(c0 + c) % 4] = square[c];
        }
        queue.push(f);
      }
      while (!queue.empty())
      {
        const int f = queue.front();
        queue.pop();
        // The isometry taking the developed corners onto the frame's unit square maps the cone (0) to its
        // position in the frame.
        const std::complex<double> rotation = (square[1] - square[0]) / (developed[f][1] - developed[f][0]);
        faceCones[f].push_back({ square[0] - rotation * developed[f][0], exponent });
        for (int c = 0; c < 4; ++c)
        {
          const int e = topology.FaceEdge(f, c);
          for (int s = 0; s < topology.NumberOfEdgeSides(e); ++s)
          {
            const EdgeSide& side = topology.GetEdgeSide(e, s);
            const int g = side.Face;
            if (seen[g] == v)
            {
              continue;
            }
            const int kc = side.Corner;
            const int p = faces.Vertex(g, kc), q = faces.Vertex(g, (kc + 1) % 4);
            std::complex<double> zp, zq;
            for (int i = 0; i < 4; ++i)
            {
              zp = faces.Vertex(f, i) == p ? developed[f][i] : zp;
              zq = faces.Vertex(f, i) == q ? developed[f][i] : zq;
            }
            const std::complex<double> step = I * (zq - zp);
            std::array<std::complex<double>, 4> z;
            z[kc] = zp;
            z[(kc + 1) % 4] = zq;
            z[(kc + 2) % 4] = zq + step;
            z[(kc + 3) % 4] = zp + step;
            double nearest = std::numeric_limits<double>::infinity();
            for (const auto& corner : z)
            {
              nearest = std::min(nearest, std::abs(corner));
            }
            if (nearest > options.GradingRadius)
            {
              continue;
            }
            seen[g] = v;
            developed[g] = z;
            queue.push(g);
          }
        }
      }
    }

    // Newest-vertex bisection. Every edge has two triangles (closed surface).
    std::unordered_map<std::uint64_t, std::array<int, 2>> edgeTriangles;
    std::vector<char> alive(triangles.size(), 1);
    auto link = [&](int t)
    {
      for (int c = 0; c < 3; ++c)
      {
        const std::uint64_t key = EdgeKey(triangles[t].V[c], triangles[t].V[(c + 1) % 3]);
        auto& pair = edgeTriangles.try_emplace(key, std::array<int, 2>{ -1, -1 }).first->second;
        (pair[0] < 0 ? pair[0] : pair[1]) = t;
      }
    };
    auto unlink = [&](int t)
    {
      for (int c = 0; c < 3; ++c)
      {
        auto& pair = edgeTriangles.at(EdgeKey(triangles[t].V[c], triangles[t].V[(c + 1) % 3]));
        (pair[0] == t ? pair[0] : pair[1]) = -1;
        if (pair[0] < 0)
        {
          std::swap(pair[0], pair[1]);
        }
      }
    };
    for (int t = 0; t < static_cast<int>(triangles.size()); ++t)
    {
      link(t);
    }
    std::vector<int> children;
    auto bisect = [&](int t)
    {
      const Triangle parent = triangles[t];
      const std::uint64_t key = EdgeKey(parent.V[1], parent.V[2]);
      auto [it, inserted] = midpoints.try_emplace(key, static_cast<int>(points.size()));
      if (inserted)
      {
        points.push_back(0.5 * (points[parent.V[1]] + points[parent.V[2]]));
      }
      const int m = it->second;
      const std::complex<double> zm = 0.5 * (parent.Z[1] + parent.Z[2]);
      unlink(t);
      alive[t] = 0;
      for (const Triangle& child : { Triangle{ { m, parent.V[0], parent.V[1] }, { zm, parent.Z[0], parent.Z[1] },
                                       parent.Face },
             Triangle{ { m, parent.V[2], parent.V[0] }, { zm, parent.Z[2], parent.Z[0] }, parent.Face } })
      {
        triangles.push_back(child);
        alive.push_back(1);
        link(static_cast<int>(triangles.size()) - 1);
        children.push_back(static_cast<int>(triangles.size()) - 1);
      }
    };
    std::function<void(int)> refine = [&](int t)
    {
      const std::uint64_t key = EdgeKey(triangles[t].V[1], triangles[t].V[2]);
      auto neighbour = [&]()
      {
        const auto& pair = edgeTriangles.at(key);
        return pair[0] == t ? pair[1] : pair[0];
      };
      int other = neighbour();
      if (other >= 0 && EdgeKey(triangles[other].V[1], triangles[other].V[2]) != key)
      {
        refine(other); // its refinement edge is not ours: bisect it first, then a child shares our edge
        other = neighbour();
      }
      bisect(t);
      if (other >= 0)
      {
        bisect(other);
      }
    };
    std::vector<int> candidates;
    for (int t = 0; t < static_cast<int>(triangles.size()); ++t)
    {
      if (!faceCones[triangles[t].Face].empty())
      {
        candidates.push_back(t);
      }
    }
    const double uniform = std::sqrt(2.0) / n; // hypotenuse of the uniform triangles
    while (!candidates.empty())
    {
      children.clear();
      for (int t : candidates)
      {
        if (!alive[t])
        {
          continue;
        }
        const Triangle& tri = triangles[t];
        const double hypotenuse = std::abs(tri.Z[1] - tri.Z[2]);
        double target = std::numeric_limits<double>::infinity();
        for (const ConeInFrame& cone : faceCones[tri.Face])
        {
          double r = std::numeric_limits<double>::infinity();
          for (int c = 0; c < 3; ++c)
          {
            r = std::min(r, std::abs(tri.Z[c] - cone.Position));
          }
          const double size = uniform * std::pow(r / options.GradingRadius, cone.Exponent);
          target = std::min(target, std::max(options.GradingMinimumSize, size));
        }
        if (hypotenuse > target * (1.0 + 1e-9))
        {
          refine(t);
        }
      }
      candidates.clear();
      for (int t : children)
      {
        if (alive[t] && !faceCones[triangles[t].Face].empty())
        {
          candidates.push_back(t);
        }
      }
    }
    std::vector<Triangle> kept;
    for (size_t t = 0; t < triangles.size(); ++t)
    {
      if (alive[t])
      {
        kept.push_back(triangles[t]);
      }
    }
    triangles.swap(kept);
  }

  for (const Triangle& t : triangles)
  {
    solver.Triangles.Faces.Add({ t.V[0], t.V[1], t.V[2] });
  }
  const MeshTopology fine(static_cast<int>(points.size()), solver.Triangles.Faces);
  solver.Weights = Eigen::VectorXd::Zero(fine.NumberOfEdges());
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      // cot of the angle at corner c, added (halved) to the opposite side (corner c+1 → c+2).
      const std::complex<double> u = triangles[t].Z[(c + 1) % 3] - triangles[t].Z[c];
      const std::complex<double> w = triangles[t].Z[(c + 2) % 3] - triangles[t].Z[c];
      const std::complex<double> product = std::conj(u) * w;
      solver.Weights[fine.FaceEdge(t, (c + 1) % 3)] += 0.5 * product.real() / product.imag();
    }
  }
  solver.EdgePaths.resize(topology.NumberOfEdges());
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    std::vector<int> path{ topology.EdgeVertices(e)[0] };
    for (int j = 1; j < n; ++j)
    {
      path.push_back(edgeFirst[e] + j - 1);
    }
    path.push_back(topology.EdgeVertices(e)[1]);
    for (bool split = true; split;)
    {
      split = false;
      std::vector<int> longer{ path.front() };
      for (size_t i = 1; i < path.size(); ++i)
      {
        auto it = midpoints.find(EdgeKey(path[i - 1], path[i]));
        if (it != midpoints.end())
        {
          longer.push_back(it->second);
          split = true;
        }
        longer.push_back(path[i]);
      }
      path.swap(longer);
    }
    solver.EdgePaths[e] = std::move(path);
  }
  return solver;
}

} // namespace

SurfaceMesh RefineQuads(const SurfaceMesh& quads)
{
  const MeshTopology topology(quads.NumberOfPoints(), quads.Faces);
  SurfaceMesh fine;
  fine.Points = quads.Points;
  const int n = quads.NumberOfPoints();
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    const auto& ends = topology.EdgeVertices(e);
    fine.Points.push_back(0.5 * (quads.Points[ends[0]] + quads.Points[ends[1]]));
  }
  for (int f = 0; f < quads.NumberOfFaces(); ++f)
  {
    const int degree = quads.Faces.Degree(f);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int c = 0; c < degree; ++c)
    {
      centre += quads.Points[quads.Faces.Vertex(f, c)];
    }
    const int centreId = static_cast<int>(fine.Points.size());
    fine.Points.push_back(centre / degree);
    for (int c = 0; c < degree; ++c)
    {
      const int v = quads.Faces.Vertex(f, c);
      const int next = n + topology.FaceEdge(f, c);
      const int prev = n + topology.FaceEdge(f, (c + degree - 1) % degree);
      fine.Faces.Add({ v, next, centreId, prev });
    }
  }
  return fine;
}

std::vector<std::vector<int>> RefineWalks(const SurfaceMesh& quads, const std::vector<std::vector<int>>& walks)
{
  const MeshTopology topology(quads.NumberOfPoints(), quads.Faces);
  std::vector<std::vector<int>> refined;
  for (const std::vector<int>& walk : walks)
  {
    std::vector<int> longer;
    for (size_t i = 0; i < walk.size(); ++i)
    {
      const int e = topology.FindEdge(walk[i], walk[(i + 1) % walk.size()]);
      longer.push_back(walk[i]);
      if (e >= 0)
      {
        longer.push_back(quads.NumberOfPoints() + e);
      }
    }
    refined.push_back(std::move(longer));
  }
  return refined;
}

bool AnalyzeQuadMesh(const SurfaceMesh& mesh, const QuadAnalysisOptions& options, QuadMeshAnalysisResult& result,
  std::string& error)
{
  result = QuadMeshAnalysisResult();
  ValidationOptions validation;
  validation.Faces = RequiredFaces::Quads;
  validation.RequireClosed = false;
  validation.RequireSingleComponent = false;
  const ValidationReport report = ValidateSurface(mesh, validation);
  if (report.HasErrors() || !report.Topology)
  {
    error = report.ErrorMessage();
    if (error.empty())
    {
      error = "invalid quad mesh";
    }
    return false;
  }
  const MeshTopology& topology = *report.Topology;
  const FaceList& faces = mesh.Faces;
  const int nv = mesh.NumberOfPoints();
  result.Vertices = topology.NumberOfUsedVertices();
  result.Edges = topology.NumberOfEdges();
  result.Faces = topology.NumberOfFaces();
  result.EulerCharacteristic = topology.EulerCharacteristic();
  result.BoundaryLoops = static_cast<int>(topology.BoundaryLoops().size());
  result.Components = topology.NumberOfComponents();
  result.Genus = report.Summary.Genus();
  result.Closed = result.BoundaryLoops == 0;

  result.Valence.assign(nv, 0);
  result.IncidentQuads.assign(nv, 0);
  result.OnBoundary.assign(nv, 0);
  result.Curvature.assign(nv, 0.0);
  result.Index.assign(nv, 0);
  result.CornerType.assign(nv, -1);
  result.CornerAngle.assign(nv, 0.0);
  std::vector<std::vector<int>> vertexFaces(nv);
  std::vector<int> vertexComponent(nv, -1);
  for (int f = 0; f < faces.Size(); ++f)
  {
    for (int c = 0; c < 4; ++c)
    {
      const int v = faces.Vertex(f, c);
      ++result.IncidentQuads[v];
      vertexFaces[v].push_back(f);
      vertexComponent[v] = topology.FaceComponent(f);
    }
  }
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    if (topology.IsBoundaryEdge(e))
    {
      result.OnBoundary[topology.EdgeVertices(e)[0]] = 1;
      result.OnBoundary[topology.EdgeVertices(e)[1]] = 1;
    }
  }
  for (int f = 0; f < faces.Size(); ++f)
  {
    for (int c = 0; c < 4; ++c)
    {
      const int v = faces.Vertex(f, c);
      if (result.OnBoundary[v])
      {
        result.CornerAngle[v] += AngleAt(mesh.Points[v], mesh.Points[faces.Vertex(f, (c + 1) % 4)],
          mesh.Points[faces.Vertex(f, (c + 3) % 4)]);
      }
    }
  }

  // Per component: χ and boundary loops, for the IMR 2017 formula.
  const int nc = topology.NumberOfComponents();
  std::vector<int> compV(nc, 0), compE(nc, 0), compF(nc, 0), compLoops(nc, 0);
  std::vector<BoundaryRegionResult> regions(nc);
  for (int f = 0; f < faces.Size(); ++f)
  {
    ++compF[topology.FaceComponent(f)];
  }
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    ++compE[topology.FaceComponent(topology.GetEdgeSide(e, 0).Face)];
  }
  for (const auto& loop : topology.BoundaryLoops())
  {
    if (!loop.empty())
    {
      ++compLoops[vertexComponent[loop.front()]];
    }
  }

  int gaussBonnet = 0;
  result.Colorable = true;
  for (int v = 0; v < nv; ++v)
  {
    if (!topology.IsVertexUsed(v))
    {
      continue;
    }
    const int k = topology.VertexDegree(v);
    const int q = result.IncidentQuads[v];
    const int comp = vertexComponent[v];
    result.Valence[v] = k;
    ++result.ValenceHistogram[k];
    ++compV[comp];
    if (result.OnBoundary[v])
    {
      const int type = static_cast<int>(std::lround(result.CornerAngle[v] / HalfPi));
      result.CornerType[v] = type;
      result.Curvature[v] = HalfPi * (2 - q);
      result.Index[v] = q - type;
      gaussBonnet += 2 - q;
      regions[comp].Predicted += 2 - type;
      regions[comp].BoundaryIndexSum += q - type;
      regions[comp].Corners += type != 2 ? 1 : 0;
      regions[comp].MismatchedCorners += q != type ? 1 : 0;
    }
    else
    {
      result.Curvature[v] = HalfPi * (4 - k);
      result.Index[v] = k - 4;
      gaussBonnet += 4 - k;
      regions[comp].Found += k - 4;
      result.Colorable = result.Colorable && k % 2 == 0;
    }
  }
  result.GaussBonnetResidual = gaussBonnet - 4 * result.EulerCharacteristic;
  for (int c = 0; c < nc; ++c)
  {
    if (compLoops[c] == 0)
    {
      continue;
    }
    BoundaryRegionResult region = regions[c];
    region.Component = c;
    region.EulerCharacteristic = compV[c] - compE[c] + compF[c];
    region.BoundaryLoops = compLoops[c];
    region.Predicted += -4 * region.EulerCharacteristic;
    result.BoundaryRegions.push_back(region);
  }

  // Bipartite: BFS 2-colouring of the vertex graph.
  result.Bipartite = true;
  result.VertexColor.assign(nv, -1);
  for (int s = 0; s < nv; ++s)
  {
    if (!topology.IsVertexUsed(s) || result.VertexColor[s] >= 0)
    {
      continue;
    }
    result.VertexColor[s] = 0;
    std::queue<int> queue;
    queue.push(s);
    while (!queue.empty())
    {
      const int u = queue.front();
      queue.pop();
      for (int i = 0; i < topology.VertexDegree(u); ++i)
      {
        const auto& ends = topology.EdgeVertices(topology.VertexEdge(u, i));
        const int w = ends[0] == u ? ends[1] : ends[0];
        if (result.VertexColor[w] < 0)
        {
          result.VertexColor[w] = 1 - result.VertexColor[u];
          queue.push(w);
        }
        else if (result.VertexColor[w] == result.VertexColor[u])
        {
          result.Bipartite = false;
        }
      }
    }
  }

  // Abel–Jacobi residual on the quad-mesh metric.
  AbelJacobiResult& aj = result.AbelJacobi;
  aj.Genus = result.Genus;
  if (!options.ComputeAbelJacobi)
  {
    aj.Reason = "not requested";
    return true;
  }
  if (!result.Closed || result.Components != 1 || result.Genus < 1)
  {
    aj.Reason = !result.Closed ? "the mesh has boundary"
                               : (result.Components != 1 ? "the mesh has several components" : "genus 0");
    return true;
  }
  aj.TranslationSurface = TranslationForm(topology).size() != 0;
  std::vector<std::vector<int>> cycles = options.CanonicalCycles;
  if (cycles.empty())
  {
    const HomologyGenerators generators = TreeCotreeGenerators(topology, mesh.Points);
    const Eigen::MatrixXd theta = DualCohomologyBasis(topology, generators);
    const Eigen::MatrixXi basis = SymplecticBasis(IntersectionMatrixFromWedge(WedgeMatrix(topology, theta)));
    for (int i = 0; i < basis.rows(); ++i)
    {
      cycles.push_back(CombinedClosedWalk(topology, generators, basis.row(i).transpose()));
    }
  }
  HolomorphicFormsOptions formOptions;
  formOptions.HodgeStar = options.HodgeStar;
  HolomorphicForms forms;
  std::string formError;
  Eigen::MatrixXcd zeta; // E × g on the quad edges
  const std::complex<double> I(0.0, 1.0);
  QuadAnalysisOptions solverOptions = options;
  while (solverOptions.Subdivision > 1 &&
    static_cast<double>(result.Faces) * solverOptions.Subdivision * solverOptions.Subdivision >
      static_cast<double>(options.MaximumSolverQuads))
  {
    --solverOptions.Subdivision;
  }
  aj.Subdivision = std::max(1, solverOptions.Subdivision);
  if (!(solverOptions.GradingRadius > 0.0))
  {
    solverOptions.GradingRadius = std::max(4.0, 0.075 * std::sqrt(static_cast<double>(result.Faces)));
  }
  aj.GradingRadius = solverOptions.GradingRadius;
  if (solverOptions.Subdivision <= 1 && !solverOptions.GradeCones)
  {
    // The quad graph itself, unit weights (the unit squares cut along either diagonal, which gets weight 0).
    formOptions.EdgeWeights = Eigen::VectorXd::Ones(topology.NumberOfEdges());
    formOptions.CanonicalCycles = cycles;
    if (!ComputeHolomorphicForms(mesh, topology, formOptions, forms, formError))
    {
      aj.Reason = "holomorphic forms failed: " + formError;
      return true;
    }
    zeta =
      forms.HolomorphicReal.cast<std::complex<double>>() + I * forms.HolomorphicImag.cast<std::complex<double>>();
    aj.SolverVertices = result.Vertices;
    aj.SolverTriangles = 2 * result.Faces;
  }
  else
  {
    const SolverMesh solver = BuildSolverMesh(mesh, topology, vertexFaces, solverOptions);
    const MeshTopology fine(solver.Triangles.NumberOfPoints(), solver.Triangles.Faces);
    formOptions.EdgeWeights = solver.Weights;
    // The canonical basis of the quad mesh (as the plain quad-graph solve would choose it), walked through the
    // solver mesh.
    for (const std::vector<int>& walk : cycles)
    {
      std::vector<int> path;
      for (size_t i = 0; i < walk.size(); ++i)
      {
        const int e = topology.FindEdge(walk[i], walk[(i + 1) % walk.size()]);
        if (e < 0)
        {
          aj.Reason = "canonical cycle: vertices " + std::to_string(walk[i]) + " and " +
            std::to_string(walk[(i + 1) % walk.size()]) + " are not joined by an edge";
          return true;
        }
        std::vector<int> piece = solver.EdgePaths[e];
        if (piece.front() != walk[i])
        {
          std::reverse(piece.begin(), piece.end());
        }
        path.insert(path.end(), piece.begin(), piece.end() - 1);
      }
      formOptions.CanonicalCycles.push_back(std::move(path));
    }
    if (!ComputeHolomorphicForms(solver.Triangles, fine, formOptions, forms, formError))
    {
      aj.Reason = "holomorphic forms failed: " + formError;
      return true;
    }
    aj.SolverVertices = fine.NumberOfUsedVertices();
    aj.SolverTriangles = fine.NumberOfFaces();
    // ∫ ζ along each quad edge: the sum over its pieces in the solver mesh (the forms are closed).
    zeta = Eigen::MatrixXcd::Zero(topology.NumberOfEdges(), forms.Genus);
    for (int e = 0; e < topology.NumberOfEdges(); ++e)
    {
      const std::vector<int>& path = solver.EdgePaths[e];
      for (size_t i = 1; i < path.size(); ++i)
      {
        const int piece = fine.FindEdge(path[i - 1], path[i]);
        const double sign = fine.EdgeVertices(piece)[0] == path[i - 1] ? 1.0 : -1.0;
        zeta.row(e) += sign *
          (forms.HolomorphicReal.row(piece).cast<std::complex<double>>() +
            I * forms.HolomorphicImag.row(piece).cast<std::complex<double>>());
      }
    }
  }
  const int g = forms.Genus;
  aj.Cycles = cycles;
  aj.Omega = forms.PeriodsB;
  aj.SymmetryError = forms.SymmetryError;

  // μ(v) = ∫_{root}^{v} ζ along a BFS tree.
  std::vector<int> parentEdge(nv, -1);
  Eigen::MatrixXcd mu = Eigen::MatrixXcd::Zero(nv, g);
  {
    int root = 0;
    while (!topology.IsVertexUsed(root))
    {
      ++root;
    }
    std::vector<char> seen(nv, 0);
    seen[root] = 1;
    std::queue<int> queue;
    queue.push(root);
    while (!queue.empty())
    {
      const int u = queue.front();
      queue.pop();
      for (int i = 0; i < topology.VertexDegree(u); ++i)
      {
        const int e = topology.VertexEdge(u, i);
        const auto& ends = topology.EdgeVertices(e);
        const int w = ends[0] == u ? ends[1] : ends[0];
        if (!seen[w])
        {
          seen[w] = 1;
          mu.row(w) = mu.row(u) + (ends[0] == u ? 1.0 : -1.0) * zeta.row(e);
          queue.push(w);
        }
      }
    }
  }
  std::vector<int> singular;
  Eigen::VectorXcd quadDivisor = Eigen::VectorXcd::Zero(g);
  if (options.Divisor.empty())
  {
    for (int v = 0; v < nv; ++v)
    {
      if (topology.IsVertexUsed(v) && result.Valence[v] != 4)
      {
        singular.push_back(v);
        quadDivisor += static_cast<double>(result.Valence[v] - 4) * mu.row(v).transpose();
      }
    }
  }
  else
  {
    int degree = 0;
    for (const auto& [v, multiplicity] : options.Divisor)
    {
      if (v < 0 || v >= nv || !topology.IsVertexUsed(v))
      {
        aj.Reason = "divisor point " + std::to_string(v) + " is not a vertex of the mesh";
        return true;
      }
      degree += multiplicity;
      quadDivisor += static_cast<double>(multiplicity) * mu.row(v).transpose();
    }
    if (degree != 4 * (2 * g - 2))
    {
      aj.Reason = "the divisor has degree " + std::to_string(degree) + ", expected 4(2g - 2) = " +
        std::to_string(4 * (2 * g - 2));
      return true;
    }
    for (int v = 0; v < nv; ++v)
    {
      if (topology.IsVertexUsed(v) && result.Valence[v] != 4)
      {
        singular.push_back(v); // zeros of φ are still kept away from the mesh's own singularities
      }
    }
  }
  const std::vector<int> distanceToSingular =
    singular.empty() ? std::vector<int>(nv, std::numeric_limits<int>::max()) : GraphDistances(topology, singular);
  aj.ShortestLatticeVector = ShortestLatticeVector(aj.Omega);

  // Candidate forms.
  std::vector<Eigen::VectorXcd> candidates;
  for (int i = 0; i < g; ++i)
  {
    candidates.push_back(Eigen::VectorXcd::Unit(g, i));
    aj.CandidateNames.push_back(FormLabel(i));
  }
  for (int i = 0; i < g; ++i)
  {
    for (int j = i + 1; j < g; ++j)
    {
      const std::complex<double> factors[4] = { 1.0, -1.0, I, -I };
      const char* names[4] = { "+", "-", "+i*", "-i*" };
      for (int s = 0; s < 4; ++s)
      {
        Eigen::VectorXcd c = Eigen::VectorXcd::Unit(g, i);
        c(j) = factors[s];
        candidates.push_back(c);
        aj.CandidateNames.push_back(FormLabel(i) + names[s] + FormLabel(j));
      }
    }
  }
  if (options.Form >= static_cast<int>(candidates.size()))
  {
    aj.Reason = "form " + std::to_string(options.Form) + " out of range (0.." +
      std::to_string(candidates.size() - 1) + ")";
    return true;
  }

  struct Evaluation
  {
    std::vector<ZeroLocation> Zeros;
    Eigen::VectorXcd Mu, VertexMu;
    double Score = -1.0;
    bool Valid = false;
  };
  auto evaluate = [&](const Eigen::VectorXcd& coefficients)
  {
    Evaluation ev;
    const Eigen::VectorXcd phi = zeta * coefficients;
    std::vector<Zero> zeros;
    if (!ZerosByArgumentPrinciple(topology, faces, vertexFaces, result.Valence, phi, zeros))
    {
      return ev;
    }
    const double phiScale = phi.cwiseAbs().maxCoeff();
    Eigen::MatrixXcd fitColumns(topology.NumberOfEdges(), g + 1);
    fitColumns.col(0) = phi;
    fitColumns.rightCols(g) = zeta;
    Eigen::VectorXcd zeroSum = Eigen::VectorXcd::Zero(g), vertexSum = Eigen::VectorXcd::Zero(g);
    for (const Zero& z : zeros)
    {
      vertexSum += static_cast<double>(z.Order) * mu.row(z.Vertex).transpose();
    }
    // Zeros within ChartRings edges of each other are located together, in one chart: the m roots of the fitted
    // f nearest to the cluster, whose μ sum is well conditioned even when they nearly coincide.
    const int nz = static_cast<int>(zeros.size());
    std::vector<int> cluster(nz);
    for (int a = 0; a < nz; ++a)
    {
      cluster[a] = a;
    }
    std::function<int(int)> root = [&](int a) { return cluster[a] == a ? a : cluster[a] = root(cluster[a]); };
    std::vector<std::vector<int>> zeroDistance(nz);
    for (int a = 0; a < nz; ++a)
    {
      zeroDistance[a] = GraphDistances(topology, { zeros[a].Vertex });
      for (int b = 0; b < a; ++b)
      {
        if (zeroDistance[a][zeros[b].Vertex] <= options.ChartRings)
        {
          cluster[root(a)] = root(b);
        }
      }
    }
    bool allRefined = true;
    double worstConditioning = 0.0;
    int minDistance = std::numeric_limits<int>::max();
    for (int a = 0; a < nz; ++a)
    {
      if (root(a) != a)
      {
        continue;
      }
      std::vector<int> members;
      int order = 0, radius = 0;
      for (int b = 0; b < nz; ++b)
      {
        if (root(b) == a)
        {
          members.push_back(b);
          order += zeros[b].Order;
          radius = std::max(radius, zeroDistance[a][zeros[b].Vertex]);
        }
      }
      const int rings = options.ChartRings + radius;
      int centre = zeros[a].Vertex;
      bool refined = false;
      std::vector<ZeroLocation> located;
      Eigen::VectorXcd contribution = Eigen::VectorXcd::Zero(g);
      double conditioning = std::numeric_limits<double>::infinity();
      for (int attempt = 0; options.RefineZeros && attempt < 4; ++attempt)
      {
        Chart chart;
        if (!BuildChart(topology, result.IncidentQuads, result.OnBoundary, vertexFaces, centre, rings, chart))
        {
          break;
        }
        const int degree = std::max(options.FitDegree, order + 2);
        const Eigen::MatrixXcd fits = FitPolynomials(topology, chart, fitColumns, degree);
        std::vector<std::complex<double>> roots = PolynomialRoots(fits.col(0));
        std::sort(roots.begin(), roots.end(),
          [](std::complex<double> x, std::complex<double> y) { return std::abs(x) < std::abs(y); });
        const double reach = rings - 0.5;
        if (static_cast<int>(roots.size()) < order || std::abs(roots[order - 1]) > reach)
        {
          break;
        }
        roots.resize(order);
        std::complex<double> mean = 0.0;
        for (const auto& r : roots)
        {
          mean += r / static_cast<double>(order);
        }
        int nearest = centre;
        double nearestDistance = std::abs(mean);
        for (const auto& [v, zv] : chart.Z)
        {
          if (std::abs(mean - zv) < nearestDistance - 1e-9)
          {
            nearest = v;
            nearestDistance = std::abs(mean - zv);
          }
        }
        if (nearest != centre && attempt < 3)
        {
          centre = nearest;
          continue;
        }
        contribution = static_cast<double>(order) * mu.row(centre).transpose();
        for (const auto& z0 : roots)
        {
          std::complex<double> power = z0;
          for (int j = 0; j <= degree; ++j)
          {
            contribution += fits.row(j).rightCols(g).transpose() * (power / static_cast<double>(j + 1));
            power *= z0;
          }
          ZeroLocation location;
          location.Vertex = centre;
          location.Order = 1;
          location.Refined = true;
          location.Offset = z0;
          location.GraphDistanceToSingular = distanceToSingular[centre];
          located.push_back(location);
        }
        // Conditioning: max |f| over the mesh against max |f| on the unit circle around the cluster (|f'(z0)|
        // for a simple zero): a zero where φ is small compared with its size elsewhere moves a lot under small
        // errors of φ.
        double ring = 0.0;
        for (int k = 0; k < 16; ++k)
        {
          const std::complex<double> z = mean + std::polar(1.0, k * 6.28318530717958647692 / 16);
          std::complex<double> value = 0.0, power = 1.0;
          for (int j = 0; j <= degree; ++j)
          {
            value += fits(j, 0) * power;
            power *= z;
          }
          ring = std::max(ring, std::abs(value));
        }
        conditioning = ring > 0.0 ? phiScale / ring : std::numeric_limits<double>::infinity();
        refined = true;
        break;
      }
      if (!refined)
      {
        contribution.setZero();
        located.clear();
        for (int b : members)
        {
          contribution += static_cast<double>(zeros[b].Order) * mu.row(zeros[b].Vertex).transpose();
          ZeroLocation location;
          location.Vertex = zeros[b].Vertex;
          location.Order = zeros[b].Order;
          location.GraphDistanceToSingular = distanceToSingular[zeros[b].Vertex];
          located.push_back(location);
        }
      }
      for (ZeroLocation& location : located)
      {
        location.Cluster = a;
        location.Conditioning = conditioning;
        minDistance = std::min(minDistance, location.GraphDistanceToSingular);
        ev.Zeros.push_back(location);
      }
      allRefined = allRefined && refined;
      worstConditioning = std::max(worstConditioning, conditioning);
      zeroSum += contribution;
    }
    ev.Mu = quadDivisor - 4.0 * zeroSum;
    ev.VertexMu = quadDivisor - 4.0 * vertexSum;
    ev.Valid = true;
    // Preference: every zero located; then zeros far from the cones (where the forms are least accurate) and
    // well conditioned. Distance counts up to 2 · GradingRadius + 2 quads.
    const double reach = std::min<double>(minDistance, 2.0 * solverOptions.GradingRadius + 2.0);
    ev.Score = (allRefined ? 1e6 : 0.0) + reach / std::max(1.0, worstConditioning);
    return ev;
  };

  int chosen = options.Form;
  std::vector<Evaluation> evaluations;
  for (const Eigen::VectorXcd& c : candidates)
  {
    evaluations.push_back(evaluate(c));
    const Evaluation& ev = evaluations.back();
    aj.CandidateResiduals.push_back(
      ev.Valid ? LatticeDistance(aj.Omega, ev.Mu, nullptr) / aj.ShortestLatticeVector
               : std::numeric_limits<double>::quiet_NaN());
  }
  if (chosen < 0)
  {
    double best = -2.0;
    for (size_t i = 0; i < evaluations.size(); ++i)
    {
      if (evaluations[i].Valid && evaluations[i].Score > best)
      {
        best = evaluations[i].Score;
        chosen = static_cast<int>(i);
      }
    }
  }
  if (chosen < 0 || !evaluations[chosen].Valid)
  {
    aj.Reason = "the zeros of the holomorphic forms do not add up to 2g - 2";
    return true;
  }
  const Evaluation& ev = evaluations[chosen];
  aj.FormIndex = chosen;
  aj.FormName = aj.CandidateNames[chosen];
  aj.FormCoefficients = candidates[chosen];
  aj.Zeros = ev.Zeros;
  aj.Mu = ev.Mu;
  aj.Distance = LatticeDistance(aj.Omega, ev.Mu, &aj.Reduced);
  aj.Residual = aj.Distance / aj.ShortestLatticeVector;
  aj.VertexResidual = LatticeDistance(aj.Omega, ev.VertexMu, nullptr) / aj.ShortestLatticeVector;
  aj.Computed = true;
  return true;
}

} // namespace cm
