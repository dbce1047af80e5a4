#include "HexSweep.h"

#include "DomainGeometry.h"
#include "HexExistence.h"
#include "LinkingNumbers.h"
#include "Z2Homology.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/LU>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <complex>
#include <functional>
#include <limits>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

namespace cm
{

namespace
{

double MillisecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The three corners joined to corner c of a VTK hexahedron, ordered so that their edge vectors form a right-handed
// frame for a positively oriented cell.
constexpr int CornerNeighbours[8][3] = { { 1, 3, 4 }, { 2, 0, 5 }, { 3, 1, 6 }, { 0, 2, 7 }, { 7, 5, 0 },
  { 4, 6, 1 }, { 5, 7, 2 }, { 6, 4, 3 } };

std::uint64_t EdgeKey(int a, int b)
{
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
}

// Quad adjacency of a closed quad surface: per undirected edge its (up to two) quads.
struct QuadAdjacency
{
  explicit QuadAdjacency(const SurfaceMesh& quads)
  {
    for (int f = 0; f < quads.NumberOfFaces(); ++f)
    {
      for (int c = 0; c < 4; ++c)
      {
        auto& entry = this->EdgeQuads[EdgeKey(quads.Faces.Vertex(f, c), quads.Faces.Vertex(f, (c + 1) % 4))];
        entry.push_back(f);
      }
    }
  }
  const std::vector<int>* Quads(int a, int b) const
  {
    const auto it = this->EdgeQuads.find(EdgeKey(a, b));
    return it == this->EdgeQuads.end() ? nullptr : &it->second;
  }
  std::unordered_map<std::uint64_t, std::vector<int>> EdgeQuads;
};

// The corner of quad f at vertex v, or −1.
int CornerOf(const SurfaceMesh& quads, int f, int v)
{
  for (int c = 0; c < 4; ++c)
  {
    if (quads.Faces.Vertex(f, c) == v)
    {
      return c;
    }
  }
  return -1;
}

// In a valence-4 quad mesh, the edge leaving v straight on from u → v: the neighbour of v that shares no quad
// with the edge u–v. −1 if there is none.
int StraightOn(const SurfaceMesh& quads, const QuadAdjacency& adjacency, int u, int v)
{
  const std::vector<int>* around = adjacency.Quads(u, v);
  if (!around || around->size() != 2)
  {
    return -1;
  }
  // The two quads at u–v give v's side neighbours; v's quads not containing u give the rest.
  std::vector<int> sides;
  for (int f : *around)
  {
    const int c = CornerOf(quads, f, v);
    const int next = quads.Faces.Vertex(f, (c + 1) % 4), prev = quads.Faces.Vertex(f, (c + 3) % 4);
    sides.push_back(next == u ? prev : next);
  }
  // The straight neighbour w: the quad at v–sides[0] other than around[0] contains w.
  const std::vector<int>* beyond = adjacency.Quads(v, sides[0]);
  if (!beyond || beyond->size() != 2)
  {
    return -1;
  }
  const int f = (*beyond)[0] == (*around)[0] || (*beyond)[0] == (*around)[1] ? (*beyond)[1] : (*beyond)[0];
  const int c = CornerOf(quads, f, v);
  const int next = quads.Faces.Vertex(f, (c + 1) % 4), prev = quads.Faces.Vertex(f, (c + 3) % 4);
  const int w = next == sides[0] ? prev : next;
  return (w == u || w == sides[0] || w == sides[1]) ? -1 : w;
}

// The straight loop through the edge a → b: vertices until it closes (or −1 entries on failure).
std::vector<int> StraightLoop(const SurfaceMesh& quads, const QuadAdjacency& adjacency, int a, int b)
{
  std::vector<int> loop{ a };
  int u = a, v = b;
  const int limit = quads.NumberOfPoints();
  while (v != a)
  {
    if (static_cast<int>(loop.size()) > limit || v < 0)
    {
      return {};
    }
    loop.push_back(v);
    const int w = StraightOn(quads, adjacency, u, v);
    u = v;
    v = w;
  }
  // A straight loop closes properly only if it comes back along its first edge's direction.
  if (StraightOn(quads, adjacency, u, a) != loop[1])
  {
    return {};
  }
  return loop;
}

Polygon OnSurface(const SurfaceMesh& mesh, const std::vector<int>& walk)
{
  Polygon polygon;
  for (int v : walk)
  {
    polygon.push_back(mesh.Points[v]);
  }
  return polygon;
}

// O-grid of the meridian disk: block nodes (x, y), 0 ≤ x, y ≤ k, then rings 1..R of 4k nodes; ring 0 is the
// block's boundary, positions counter-clockwise from the corner (0, 0).
struct OGrid
{
  OGrid(int k, int rings)
    : K(k)
    , R(rings)
  {
  }
  int BlockNodes() const { return (this->K + 1) * (this->K + 1); }
  int Nodes() const { return this->BlockNodes() + this->R * 4 * this->K; }
  int Block(int x, int y) const { return y * (this->K + 1) + x; }
  int Ring(int ring, int p) const
  {
    const int m = 4 * this->K;
    p = ((p % m) + m) % m;
    if (ring > 0)
    {
      return this->BlockNodes() + (ring - 1) * m + p;
    }
    const int side = p / this->K, t = p % this->K;
    switch (side)
    {
      case 0:
        return this->Block(t, 0);
      case 1:
        return this->Block(this->K, t);
      case 2:
        return this->Block(this->K - t, this->K);
      default:
        return this->Block(0, this->K - t);
    }
  }
  bool IsBoundary(int node) const { return node >= this->BlockNodes() + (this->R - 1) * 4 * this->K; }
  int BoundaryPosition(int node) const { return node - (this->BlockNodes() + (this->R - 1) * 4 * this->K); }
  /// The node a quarter turn counter-clockwise from `node`.
  int QuarterTurn(int node) const
  {
    if (node < this->BlockNodes())
    {
      const int x = node % (this->K + 1), y = node / (this->K + 1);
      return this->Block(this->K - y, x);
    }
    const int m = 4 * this->K;
    const int ring = (node - this->BlockNodes()) / m + 1, p = (node - this->BlockNodes()) % m;
    return this->Ring(ring, p + this->K);
  }
  /// Counter-clockwise quads (in the disk's orientation).
  std::vector<std::array<int, 4>> Quads() const
  {
    std::vector<std::array<int, 4>> quads;
    for (int y = 0; y < this->K; ++y)
    {
      for (int x = 0; x < this->K; ++x)
      {
        quads.push_back({ this->Block(x, y), this->Block(x + 1, y), this->Block(x + 1, y + 1),
          this->Block(x, y + 1) });
      }
    }
    for (int ring = 1; ring <= this->R; ++ring)
    {
      for (int p = 0; p < 4 * this->K; ++p)
      {
        quads.push_back({ this->Ring(ring - 1, p), this->Ring(ring, p), this->Ring(ring, p + 1),
          this->Ring(ring - 1, p + 1) });
      }
    }
    return quads;
  }
  int K, R;
};

Eigen::Matrix3d CornerFrame(const HexMesh& mesh, int hex, int corner)
{
  const auto& h = mesh.Hexes[hex];
  const Eigen::Vector3d& p = mesh.Points[h[corner]];
  Eigen::Matrix3d frame;
  for (int i = 0; i < 3; ++i)
  {
    frame.col(i) = mesh.Points[h[CornerNeighbours[corner][i]]] - p;
  }
  return frame;
}

// Quality objective of one corner: the squared shortfall of its scaled Jacobian below `target` (a degenerate corner
// costs a large constant).
double CornerPenalty(const Eigen::Matrix3d& frame, double target)
{
  const double lengths = frame.col(0).norm() * frame.col(1).norm() * frame.col(2).norm();
  if (!(lengths > 0.0))
  {
    return 1e6;
  }
  const double scaled = frame.determinant() / lengths;
  const double shortfall = std::max(0.0, target - scaled);
  return shortfall * shortfall;
}


// The volumetric harmonic map of DESIGN.md §4.7 on a TetGen tetrahedralization of the solid: a circle-valued
// harmonic angle θ (boundary: row j ↦ j/N) and a disk coordinate z (boundary: position p ↦ e^{2πip/M}, the
// conformal U coordinate along the leaf), both cotan-harmonic inside; z is a section of the flat bundle whose
// holonomy around the longitude is the twist ρ = e^{−2πiT/M} (a quarter-turn power). Each hex node (disk node d,
// layer j) is the preimage of (ξ_d, j/N), ξ_d the node's position in the unit-disk O-grid, found by point location
// among the tetrahedra's images and barycentric interpolation.
struct VolumetricStatistics
{
  int Tetrahedra = 0, TetPoints = 0, NotLocated = 0;
  double TetGenMs = 0.0, SolveMs = 0.0, LocateMs = 0.0;
};

bool VolumetricHarmonicPlacement(const SurfaceMesh& quads, const SweepStructure& s, const OGrid& disk,
  const std::function<int(int, int)>& node, int numPoints, const TetrahedralMesh* given, const std::string& switches,
  HexMesh& mesh, std::vector<char>& placed, VolumetricStatistics& stats, std::string& error)
{
  auto clock = std::chrono::steady_clock::now();
  TetrahedralMesh ownTets;
  if (!given)
  {
    try
    {
      ownTets = TetrahedralizeDomain(quads, switches);
    }
    catch (const std::exception& e)
    {
      error = std::string("TetGen could not tetrahedralize the solid: ") + e.what();
      return false;
    }
    stats.TetGenMs = MillisecondsSince(clock);
  }
  const TetrahedralMesh& tets = given ? *given : ownTets;
  if (static_cast<int>(tets.SurfaceVertex.size()) != quads.NumberOfPoints())
  {
    error = "the tetrahedral mesh does not say where each quad vertex is";
    return false;
  }
  clock = std::chrono::steady_clock::now();
  const int numTetPoints = static_cast<int>(tets.Points.size());
  stats.Tetrahedra = static_cast<int>(tets.Tetrahedra.size());
  stats.TetPoints = numTetPoints;
  const int m = s.LeafEdges, rows = s.Rows;

  // Boundary data per tet point: row and position of its quad vertex (−1 for interior points).
  std::vector<int> rowOf(numTetPoints, -1), positionOf(numTetPoints, -1);
  for (int j = 0; j < rows; ++j)
  {
    for (int p = 0; p < m; ++p)
    {
      const int q = tets.SurfaceVertex[s.Vertex(j, p)];
      rowOf[q] = j;
      positionOf[q] = p;
    }
  }

  // Edges and triangles of the tetrahedra.
  std::unordered_map<std::uint64_t, int> edgeId;
  std::vector<std::array<int, 2>> edges;
  auto edgeOf = [&](int a, int b) {
    const auto [it, inserted] = edgeId.emplace(EdgeKey(a, b), static_cast<int>(edges.size()));
    if (inserted)
    {
      edges.push_back({ std::min(a, b), std::max(a, b) });
    }
    return it->second;
  };
  std::map<std::array<int, 3>, int> triangleId;
  std::vector<std::array<int, 3>> triangleEdges; // edges ab, bc, ac of the sorted triangle a < b < c
  std::vector<int> triangleUses;                 // tetrahedra containing the triangle
  for (const auto& t : tets.Tetrahedra)
  {
    for (int i = 0; i < 4; ++i)
    {
      std::array<int, 3> tri{ t[(i + 1) % 4], t[(i + 2) % 4], t[(i + 3) % 4] };
      std::sort(tri.begin(), tri.end());
      const auto [it, inserted] = triangleId.emplace(tri, static_cast<int>(triangleEdges.size()));
      if (inserted)
      {
        triangleEdges.push_back({ edgeOf(tri[0], tri[1]), edgeOf(tri[1], tri[2]), edgeOf(tri[0], tri[2]) });
        triangleUses.push_back(0);
      }
      ++triangleUses[it->second];
    }
  }
  const int numEdges = static_cast<int>(edges.size());

  // The integer jump n(e) (low → high) of θ: on surface edges from the rows (±1 across the seam), 0 on a tree
  // reaching every interior point, the rest by closure around triangles (θ is then d of a circle-valued function).
  const int unknownJump = std::numeric_limits<int>::min();
  std::vector<int> jump(numEdges, unknownJump);
  auto rowValue = [&](int q) { return static_cast<double>(rowOf[q]) / rows; };
  {
    // The boundary triangles (faces of exactly one tetrahedron) must be the quads split in two.
    int boundaryTriangles = 0;
    for (const auto& [tri, id] : triangleId)
    {
      if (triangleUses[id] != 1)
      {
        continue;
      }
      ++boundaryTriangles;
      for (int i = 0; i < 3; ++i)
      {
        if (rowOf[tri[i]] < 0)
        {
          error = "the tetrahedral mesh's boundary has a point that is not a quad vertex (" +
            std::to_string(tets.Points[tri[i]].x()) + ", " + std::to_string(tets.Points[tri[i]].y()) + ", " +
            std::to_string(tets.Points[tri[i]].z()) + ")";
          return false;
        }
      }
      for (int e : triangleEdges[id])
      {
        jump[e] = -static_cast<int>(std::lround(rowValue(edges[e][1]) - rowValue(edges[e][0])));
      }
    }
    if (boundaryTriangles != 2 * quads.NumberOfFaces())
    {
      error = "the tetrahedral mesh's boundary has " + std::to_string(boundaryTriangles) +
        " triangles, not the " + std::to_string(2 * quads.NumberOfFaces()) + " of the quads split in two";
      return false;
    }
  }
  std::vector<std::vector<int>> pointEdges(numTetPoints);
  for (int e = 0; e < numEdges; ++e)
  {
    pointEdges[edges[e][0]].push_back(e);
    pointEdges[edges[e][1]].push_back(e);
  }
  {
    std::vector<char> reached(numTetPoints, 0);
    std::vector<int> queue;
    for (int q = 0; q < numTetPoints; ++q)
    {
      if (rowOf[q] >= 0)
      {
        reached[q] = 1;
        queue.push_back(q);
      }
    }
    for (size_t head = 0; head < queue.size(); ++head)
    {
      const int q = queue[head];
      for (int e : pointEdges[q])
      {
        const int other = edges[e][0] == q ? edges[e][1] : edges[e][0];
        if (!reached[other])
        {
          reached[other] = 1;
          jump[e] = 0;
          queue.push_back(other);
        }
      }
    }
  }
  {
    std::vector<std::vector<int>> edgeTriangles(numEdges);
    for (int t = 0; t < static_cast<int>(triangleEdges.size()); ++t)
    {
      for (int e : triangleEdges[t])
      {
        edgeTriangles[e].push_back(t);
      }
    }
    std::vector<int> queue(triangleEdges.size());
    std::iota(queue.begin(), queue.end(), 0);
    for (size_t head = 0; head < queue.size(); ++head)
    {
      const auto& te = triangleEdges[queue[head]];
      int unknown = -1, known = 0;
      for (int i = 0; i < 3; ++i)
      {
        if (jump[te[i]] == unknownJump)
        {
          unknown = i;
        }
        else
        {
          ++known;
        }
      }
      if (known != 2)
      {
        continue;
      }
      // n_ab + n_bc − n_ac = 0.
      const int e = te[unknown];
      jump[e] = unknown == 2 ? jump[te[0]] + jump[te[1]] : unknown == 0 ? jump[te[2]] - jump[te[1]] : jump[te[2]] - jump[te[0]];
      for (int t : edgeTriangles[e])
      {
        queue.push_back(t);
      }
    }
    for (int e = 0; e < numEdges; ++e)
    {
      if (jump[e] == unknownJump)
      {
        error = "the angle's jumps could not be extended into the solid (edge " + std::to_string(e) + ")";
        return false;
      }
    }
    for (const auto& te : triangleEdges)
    {
      if (jump[te[0]] + jump[te[1]] - jump[te[2]] != 0)
      {
        error = "the boundary angle does not extend into the solid: its leaves are not meridians of this solid";
        return false;
      }
    }
  }

  // Cotan weights of the tetrahedra (edge ab: |cd| cot of the dihedral angle at cd, / 6), floored at a small
  // positive value so that the maximum principle holds.
  std::vector<double> weight(numEdges, 0.0);
  for (const auto& t : tets.Tetrahedra)
  {
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        int others[2], o = 0;
        for (int k = 0; k < 4; ++k)
        {
          if (k != i && k != j)
          {
            others[o++] = t[k];
          }
        }
        const Eigen::Vector3d c = tets.Points[others[0]], d = tets.Points[others[1]];
        const Eigen::Vector3d u = (d - c).normalized();
        Eigen::Vector3d pa = tets.Points[t[i]] - c, pb = tets.Points[t[j]] - c;
        pa -= pa.dot(u) * u;
        pb -= pb.dot(u) * u;
        const double sine = pa.cross(pb).norm();
        if (sine > 0.0)
        {
          weight[edgeOf(t[i], t[j])] += (d - c).norm() * pa.dot(pb) / sine / 6.0;
        }
      }
    }
  }
  double meanWeight = 0.0;
  for (double w : weight)
  {
    meanWeight += std::abs(w);
  }
  meanWeight /= std::max(1, numEdges);
  for (double& w : weight)
  {
    w = std::max(w, 1e-3 * meanWeight);
  }

  // θ and z: interior unknowns, boundary fixed. z_j seen from i is ρ^{n(i→j)} z_j.
  std::vector<int> unknownIndex(numTetPoints, -1);
  int numUnknowns = 0;
  for (int q = 0; q < numTetPoints; ++q)
  {
    if (rowOf[q] < 0)
    {
      unknownIndex[q] = numUnknowns++;
    }
  }
  const int quarterTurns = ((s.Twist / (m / 4)) % 4 + 4) % 4;
  const std::complex<double> rho = std::pow(std::complex<double>(0.0, -1.0), quarterTurns);
  auto rhoPower = [&](int n) {
    std::complex<double> r(1.0, 0.0);
    const std::complex<double> base = n >= 0 ? rho : std::conj(rho);
    for (int k = 0; k < std::abs(n); ++k)
    {
      r *= base;
    }
    return r;
  };
  std::vector<double> theta(numTetPoints, 0.0);
  std::vector<std::complex<double>> z(numTetPoints, 0.0);
  for (int q = 0; q < numTetPoints; ++q)
  {
    if (rowOf[q] >= 0)
    {
      theta[q] = rowValue(q);
      z[q] = std::polar(1.0, 2.0 * M_PI * positionOf[q] / m);
    }
  }
  if (numUnknowns > 0)
  {
    std::vector<Eigen::Triplet<double>> realTriplets;
    std::vector<Eigen::Triplet<std::complex<double>>> complexTriplets;
    Eigen::VectorXd thetaRhs = Eigen::VectorXd::Zero(numUnknowns);
    Eigen::VectorXcd zRhs = Eigen::VectorXcd::Zero(numUnknowns);
    for (int e = 0; e < numEdges; ++e)
    {
      const int a = edges[e][0], b = edges[e][1];
      const double w = weight[e];
      // From a to b the jump is n, from b to a −n.
      for (int side = 0; side < 2; ++side)
      {
        const int i = side == 0 ? a : b, j = side == 0 ? b : a;
        const int n = side == 0 ? jump[e] : -jump[e];
        if (unknownIndex[i] < 0)
        {
          continue;
        }
        const int row = unknownIndex[i];
        realTriplets.emplace_back(row, row, w);
        complexTriplets.emplace_back(row, row, w);
        thetaRhs[row] += w * n;
        if (unknownIndex[j] >= 0)
        {
          realTriplets.emplace_back(row, unknownIndex[j], -w);
          complexTriplets.emplace_back(row, unknownIndex[j], -w * rhoPower(n));
        }
        else
        {
          thetaRhs[row] += w * theta[j];
          zRhs[row] += w * rhoPower(n) * z[j];
        }
      }
    }
    Eigen::SparseMatrix<double> A(numUnknowns, numUnknowns);
    A.setFromTriplets(realTriplets.begin(), realTriplets.end());
    Eigen::SparseMatrix<std::complex<double>> B(numUnknowns, numUnknowns);
    B.setFromTriplets(complexTriplets.begin(), complexTriplets.end());
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> realSolver;
    realSolver.setTolerance(1e-10);
    realSolver.compute(A);
    const Eigen::VectorXd thetaInterior = realSolver.solve(thetaRhs);
    Eigen::ConjugateGradient<Eigen::SparseMatrix<std::complex<double>>, Eigen::Lower | Eigen::Upper> complexSolver;
    complexSolver.setTolerance(1e-10);
    complexSolver.compute(B);
    const Eigen::VectorXcd zInterior = complexSolver.solve(zRhs);
    if (realSolver.info() != Eigen::Success || complexSolver.info() != Eigen::Success)
    {
      error = "the volumetric harmonic map did not converge";
      return false;
    }
    for (int q = 0; q < numTetPoints; ++q)
    {
      if (unknownIndex[q] >= 0)
      {
        theta[q] = thetaInterior[unknownIndex[q]];
        z[q] = zInterior[unknownIndex[q]];
      }
    }
  }
  stats.SolveMs = MillisecondsSince(clock);
  clock = std::chrono::steady_clock::now();

  // O-grid reference positions ξ_d in the unit disk: the Tutte map of the disk graph, boundary at e^{2πip/M}.
  const int numDisk = disk.Nodes();
  std::vector<std::complex<double>> xi(numDisk, 0.0);
  {
    std::vector<std::vector<int>> adjacent(numDisk);
    for (const auto& q : disk.Quads())
    {
      for (int i = 0; i < 4; ++i)
      {
        adjacent[q[i]].push_back(q[(i + 1) % 4]);
        adjacent[q[(i + 1) % 4]].push_back(q[i]);
      }
    }
    std::vector<int> index(numDisk, -1);
    int free = 0;
    for (int d = 0; d < numDisk; ++d)
    {
      if (disk.IsBoundary(d))
      {
        xi[d] = std::polar(1.0, 2.0 * M_PI * disk.BoundaryPosition(d) / m);
      }
      else
      {
        index[d] = free++;
      }
    }
    std::vector<Eigen::Triplet<double>> triplets;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(free, 2);
    for (int d = 0; d < numDisk; ++d)
    {
      if (index[d] < 0)
      {
        continue;
      }
      std::sort(adjacent[d].begin(), adjacent[d].end());
      adjacent[d].erase(std::unique(adjacent[d].begin(), adjacent[d].end()), adjacent[d].end());
      triplets.emplace_back(index[d], index[d], static_cast<double>(adjacent[d].size()));
      for (int w : adjacent[d])
      {
        if (index[w] >= 0)
        {
          triplets.emplace_back(index[d], index[w], -1.0);
        }
        else
        {
          rhs(index[d], 0) += xi[w].real();
          rhs(index[d], 1) += xi[w].imag();
        }
      }
    }
    Eigen::SparseMatrix<double> L(free, free);
    L.setFromTriplets(triplets.begin(), triplets.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(L);
    const Eigen::MatrixXd x = solver.solve(rhs);
    for (int d = 0; d < numDisk; ++d)
    {
      if (index[d] >= 0)
      {
        xi[d] = { x(index[d], 0), x(index[d], 1) };
      }
    }
  }

  // Images of the tetrahedra in (Re z, Im z, θ), lifted to the frame of their first vertex, binned in a grid.
  struct Image
  {
    Eigen::Matrix3d Inverse; // barycentric λ1..λ3 of (p − p0)
    Eigen::Vector3d Origin, Low, High;
  };
  const int numTets = static_cast<int>(tets.Tetrahedra.size());
  std::vector<Image> images(numTets);
  const int cellsPerAxis = std::max(4, static_cast<int>(std::cbrt(static_cast<double>(numTets) / 4.0)));
  const Eigen::Vector3d gridLow(-1.05, -1.05, -0.5), gridHigh(1.05, 1.05, 1.5);
  const Eigen::Vector3d cellSize = (gridHigh - gridLow) / cellsPerAxis;
  std::vector<std::vector<int>> buckets(static_cast<size_t>(cellsPerAxis) * cellsPerAxis * cellsPerAxis);
  auto cellOf = [&](const Eigen::Vector3d& p, int axis) {
    return std::clamp(static_cast<int>(std::floor((p[axis] - gridLow[axis]) / cellSize[axis])), 0, cellsPerAxis - 1);
  };
  for (int t = 0; t < numTets; ++t)
  {
    const auto& tet = tets.Tetrahedra[t];
    Eigen::Vector3d corner[4];
    for (int k = 0; k < 4; ++k)
    {
      int n = 0;
      if (k > 0)
      {
        const int e = edgeId.at(EdgeKey(tet[0], tet[k]));
        n = edges[e][0] == tet[0] ? jump[e] : -jump[e];
      }
      const std::complex<double> zk = rhoPower(n) * z[tet[k]];
      corner[k] = Eigen::Vector3d(zk.real(), zk.imag(), theta[tet[k]] + n);
    }
    Image& image = images[t];
    image.Origin = corner[0];
    Eigen::Matrix3d frame;
    for (int k = 1; k < 4; ++k)
    {
      frame.col(k - 1) = corner[k] - corner[0];
    }
    image.Inverse = frame.inverse();
    image.Low = image.High = corner[0];
    for (int k = 1; k < 4; ++k)
    {
      image.Low = image.Low.cwiseMin(corner[k]);
      image.High = image.High.cwiseMax(corner[k]);
    }
    if (!image.Inverse.allFinite())
    {
      continue;
    }
    for (int a = cellOf(image.Low, 0); a <= cellOf(image.High, 0); ++a)
    {
      for (int b = cellOf(image.Low, 1); b <= cellOf(image.High, 1); ++b)
      {
        for (int c = cellOf(image.Low, 2); c <= cellOf(image.High, 2); ++c)
        {
          buckets[(static_cast<size_t>(c) * cellsPerAxis + b) * cellsPerAxis + a].push_back(t);
        }
      }
    }
  }
  // Preimage of (ξ, θ): the tetrahedron whose image contains it (or comes closest), barycentric interpolation.
  auto locate = [&](std::complex<double> target, double level, Eigen::Vector3d& position) {
    double best = -std::numeric_limits<double>::infinity();
    for (int lift = -1; lift <= 1; ++lift)
    {
      const std::complex<double> zt = rhoPower(lift) * target;
      const Eigen::Vector3d p(zt.real(), zt.imag(), level + lift);
      if (p[2] < gridLow[2] || p[2] > gridHigh[2])
      {
        continue;
      }
      for (int t : buckets[(static_cast<size_t>(cellOf(p, 2)) * cellsPerAxis + cellOf(p, 1)) * cellsPerAxis +
             cellOf(p, 0)])
      {
        const Image& image = images[t];
        if ((p.array() < image.Low.array() - 1e-12).any() || (p.array() > image.High.array() + 1e-12).any())
        {
          continue;
        }
        const Eigen::Vector3d l = image.Inverse * (p - image.Origin);
        const double smallest = std::min({ 1.0 - l.sum(), l[0], l[1], l[2] });
        if (smallest > best)
        {
          best = smallest;
          const auto& tet = tets.Tetrahedra[t];
          position = (1.0 - l.sum()) * tets.Points[tet[0]] + l[0] * tets.Points[tet[1]] + l[1] * tets.Points[tet[2]] +
            l[2] * tets.Points[tet[3]];
        }
      }
    }
    return best >= -1e-9;
  };
  for (int j = 0; j < rows; ++j)
  {
    for (int d = 0; d < numDisk; ++d)
    {
      const int v = node(d, j);
      if (v < numPoints)
      {
        continue; // boundary: the quad vertex itself
      }
      Eigen::Vector3d position;
      if (!locate(xi[d], static_cast<double>(j) / rows, position))
      {
        ++stats.NotLocated; // placed by the grid-harmonic map of the rest
        continue;
      }
      mesh.Points[v] = position;
      placed[v] = 1;
    }
  }
  stats.LocateMs = MillisecondsSince(clock);
  return true;
}

} // namespace

double HexCornerScaledJacobian(const HexMesh& mesh, int hex, int corner)
{
  const Eigen::Matrix3d frame = CornerFrame(mesh, hex, corner);
  const double lengths = frame.col(0).norm() * frame.col(1).norm() * frame.col(2).norm();
  return lengths > 0.0 ? frame.determinant() / lengths : -1.0;
}

double HexMinCornerScaledJacobian(const HexMesh& mesh, int hex)
{
  double smallest = 1.0;
  for (int c = 0; c < 8; ++c)
  {
    smallest = std::min(smallest, HexCornerScaledJacobian(mesh, hex, c));
  }
  return smallest;
}

double HexVolume(const HexMesh& mesh, int hex)
{
  // det of the trilinear map's Jacobian has degree ≤ 2 in each parameter: 2-point Gauss is exact.
  const auto& h = mesh.Hexes[hex];
  const double g = 0.5 / std::sqrt(3.0);
  const double nodes[2] = { 0.5 - g, 0.5 + g };
  // Parameter corners (ξ, η, ζ) of the VTK vertex order.
  constexpr int corner[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 },
    { 1, 1, 1 }, { 0, 1, 1 } };
  double volume = 0.0;
  for (double xi : nodes)
  {
    for (double eta : nodes)
    {
      for (double zeta : nodes)
      {
        const double t[3] = { xi, eta, zeta };
        Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();
        for (int c = 0; c < 8; ++c)
        {
          double w[3], dw[3];
          for (int a = 0; a < 3; ++a)
          {
            w[a] = corner[c][a] ? t[a] : 1.0 - t[a];
            dw[a] = corner[c][a] ? 1.0 : -1.0;
          }
          const Eigen::Vector3d& p = mesh.Points[h[c]];
          jacobian.col(0) += dw[0] * w[1] * w[2] * p;
          jacobian.col(1) += w[0] * dw[1] * w[2] * p;
          jacobian.col(2) += w[0] * w[1] * dw[2] * p;
        }
        volume += jacobian.determinant() / 8.0;
      }
    }
  }
  return volume;
}

double EnclosedVolume(const SurfaceMesh& mesh)
{
  double volume = 0.0;
  const double g = 0.5 / std::sqrt(3.0);
  const double nodes[2] = { 0.5 - g, 0.5 + g };
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    if (mesh.Faces.Degree(f) == 4)
    {
      // Bilinear patch x(u, v): the flux of x/3 through it, ∫∫ x · (x_u × x_v) / 3, has degree ≤ 2 in u and in v
      // (2-point Gauss is exact), so hexes sharing these faces have exactly this total volume.
      const Eigen::Vector3d& a = mesh.Points[mesh.Faces.Vertex(f, 0)];
      const Eigen::Vector3d& b = mesh.Points[mesh.Faces.Vertex(f, 1)];
      const Eigen::Vector3d& c = mesh.Points[mesh.Faces.Vertex(f, 2)];
      const Eigen::Vector3d& d = mesh.Points[mesh.Faces.Vertex(f, 3)];
      for (double u : nodes)
      {
        for (double v : nodes)
        {
          const Eigen::Vector3d x = (1 - u) * (1 - v) * a + u * (1 - v) * b + u * v * c + (1 - u) * v * d;
          const Eigen::Vector3d xu = (1 - v) * (b - a) + v * (c - d);
          const Eigen::Vector3d xv = (1 - u) * (d - a) + u * (c - b);
          volume += 2.0 * x.dot(xu.cross(xv)) / 4.0; // × 2 for the 1/6 below
        }
      }
      continue;
    }
    const Eigen::Vector3d& p0 = mesh.Points[mesh.Faces.Vertex(f, 0)];
    for (int c = 1; c + 1 < mesh.Faces.Degree(f); ++c)
    {
      volume += p0.dot(mesh.Points[mesh.Faces.Vertex(f, c)].cross(mesh.Points[mesh.Faces.Vertex(f, c + 1)]));
    }
  }
  return volume / 6.0;
}

bool BoundaryEqualsQuads(const HexMesh& mesh, const SurfaceMesh& quads)
{
  constexpr int faces[6][4] = { { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 1, 2, 6, 5 }, { 2, 3, 7, 6 },
    { 3, 0, 4, 7 } };
  std::map<std::array<int, 4>, int> count;
  for (const auto& h : mesh.Hexes)
  {
    for (const auto& face : faces)
    {
      std::array<int, 4> key{ h[face[0]], h[face[1]], h[face[2]], h[face[3]] };
      std::sort(key.begin(), key.end());
      ++count[key];
    }
  }
  std::map<std::array<int, 4>, int> boundary;
  for (const auto& [key, n] : count)
  {
    if (n > 2)
    {
      return false;
    }
    if (n == 1)
    {
      boundary[key] = 0;
    }
  }
  if (static_cast<int>(boundary.size()) != quads.NumberOfFaces())
  {
    return false;
  }
  for (int f = 0; f < quads.NumberOfFaces(); ++f)
  {
    std::array<int, 4> key{ quads.Faces.Vertex(f, 0), quads.Faces.Vertex(f, 1), quads.Faces.Vertex(f, 2),
      quads.Faces.Vertex(f, 3) };
    std::sort(key.begin(), key.end());
    auto it = boundary.find(key);
    if (it == boundary.end() || it->second++ != 0)
    {
      return false;
    }
  }
  return true;
}

bool ReadSweepStructure(
  const SurfaceMesh& quads, double pushOffFraction, SweepStructure& structure, std::string& error)
{
  structure = SweepStructure();
  const int n = quads.NumberOfPoints(), numQuads = quads.NumberOfFaces();
  for (int f = 0; f < numQuads; ++f)
  {
    if (quads.Faces.Degree(f) != 4)
    {
      error = "cell " + std::to_string(f) + " is not a quad";
      return false;
    }
  }
  const QuadAdjacency adjacency(quads);
  std::vector<int> valence(n, 0);
  for (const auto& [key, around] : adjacency.EdgeQuads)
  {
    ++valence[static_cast<int>(key >> 32)];
    ++valence[static_cast<int>(key & 0xffffffffu)];
  }
  const int numEdges = static_cast<int>(adjacency.EdgeQuads.size());
  const int euler = n - numEdges + numQuads;
  if (euler != 0)
  {
    error = "the quad surface has genus " + std::to_string((2 - euler) / 2) +
      "; sweeping needs a solid torus (genus 1)";
    return false;
  }
  for (int v = 0; v < n; ++v)
  {
    if (valence[v] != 4)
    {
      error = "vertex " + std::to_string(v) + " has valence " + std::to_string(valence[v]) +
        "; a sweepable torus grid has valence 4 everywhere";
      return false;
    }
  }

  // The two families of straight loops through quad 0's corner 0: along its edges 0→1 and 0→3.
  const int v0 = quads.Faces.Vertex(0, 0);
  const std::vector<int> first = StraightLoop(quads, adjacency, v0, quads.Faces.Vertex(0, 1));
  const std::vector<int> second = StraightLoop(quads, adjacency, v0, quads.Faces.Vertex(0, 3));
  if (first.empty() || second.empty())
  {
    error = "the quad edges do not form straight loops (not a torus grid)";
    return false;
  }
  // Meridian: bounds in the solid, so it does not link the other loop pushed outward, while the other one goes
  // around the solid (possibly several times, when the rows twist) and links the meridian's outward push-off.
  int lkFirstSecond = 0, lkSecondFirst = 0;
  try
  {
    SurfacePushOff pushOff(quads, pushOffFraction);
    lkFirstSecond = LinkingNumber(OnSurface(quads, first), pushOff.Push(second, +1));
    lkSecondFirst = LinkingNumber(OnSurface(quads, second), pushOff.Push(first, +1));
  }
  catch (const std::exception& e)
  {
    error = std::string("could not decide which loops are meridians: ") + e.what();
    return false;
  }
  const std::vector<int>* meridian = nullptr;
  if (lkFirstSecond == 0 && lkSecondFirst != 0)
  {
    meridian = &first;
  }
  else if (lkSecondFirst == 0 && lkFirstSecond != 0)
  {
    meridian = &second;
  }
  else
  {
    error = "neither family of quad-edge loops is made of meridians (linking numbers " +
      std::to_string(lkFirstSecond) + ", " + std::to_string(lkSecondFirst) +
      "): make the quads from a Strebel differential with the Meridians class";
    return false;
  }
  const int m = static_cast<int>(meridian->size());
  structure.LeafEdges = m;
  if (m % 4 != 0)
  {
    error = "the meridian loops have " + std::to_string(m) +
      " edges, not a multiple of 4: make the quads with the sweepable option (vtkQuadFromFoliation::Sweepable)";
    return false;
  }

  // Rows: row 0 is the meridian loop; row 1 across the quads on one side, then straight on.
  std::vector<std::vector<int>> rows{ *meridian };
  std::vector<int> rowOf(n, -1);
  for (int v : *meridian)
  {
    if (rowOf[v] >= 0)
    {
      error = "the meridian loop through vertex " + std::to_string(v) + " is not simple";
      return false;
    }
    rowOf[v] = 0;
  }
  const std::vector<int> row0 = rows[0];
  const std::vector<int>* start = adjacency.Quads(row0[0], row0[1]);
  if (!start || start->size() != 2)
  {
    error = "the quad surface is not closed";
    return false;
  }
  {
    const int f = (*start)[0];
    const int c = CornerOf(quads, f, row0[0]);
    const int next = quads.Faces.Vertex(f, (c + 1) % 4), prev = quads.Faces.Vertex(f, (c + 3) % 4);
    std::vector<int> row1(m, -1);
    row1[0] = next == row0[1] ? prev : next;
    for (int p = 0; p + 1 < m; ++p)
    {
      // The quad on the same side of edge p → p + 1: the one containing row1[p].
      const std::vector<int>* around = adjacency.Quads(row0[p], row0[p + 1]);
      int fourth = -1;
      for (int g : *around)
      {
        if (CornerOf(quads, g, row1[p]) >= 0)
        {
          for (int c2 = 0; c2 < 4; ++c2)
          {
            const int w = quads.Faces.Vertex(g, c2);
            if (w != row0[p] && w != row0[p + 1] && w != row1[p])
            {
              fourth = w;
            }
          }
        }
      }
      if (fourth < 0)
      {
        error = "the quads along the meridian loop through vertex " + std::to_string(row0[0]) +
          " do not form a row (not a torus grid)";
        return false;
      }
      row1[p + 1] = fourth;
    }
    rows.push_back(row1);
  }
  while (true)
  {
    const std::vector<int>& current = rows.back();
    if (rowOf[current[0]] == 0)
    {
      break;
    }
    const int j = static_cast<int>(rows.size()) - 1;
    for (int v : current)
    {
      if (rowOf[v] >= 0)
      {
        error = "vertex " + std::to_string(v) + " lies on two rows (not a torus grid)";
        return false;
      }
      rowOf[v] = j;
    }
    const std::vector<int>& previous = rows[j - 1];
    std::vector<int> next(m);
    for (int p = 0; p < m; ++p)
    {
      next[p] = StraightOn(quads, adjacency, previous[p], current[p]);
      if (next[p] < 0)
      {
        error = "no straight transverse edge at vertex " + std::to_string(current[p]);
        return false;
      }
    }
    rows.push_back(next);
    if (static_cast<int>(rows.size()) > n / m + 1)
    {
      error = "the transverse loops do not close (not a torus grid)";
      return false;
    }
  }
  const int numRows = static_cast<int>(rows.size()) - 1;
  const std::vector<int>& back = rows.back();
  const int twist = static_cast<int>(std::find(row0.begin(), row0.end(), back[0]) - row0.begin());
  for (int p = 0; p < m; ++p)
  {
    if (back[p] != row0[(p + twist) % m])
    {
      error = "the rows do not close up with a constant twist (not a torus grid)";
      return false;
    }
  }
  if (numRows * m != n)
  {
    error = "the rows cover " + std::to_string(numRows * m) + " of " + std::to_string(n) + " vertices";
    return false;
  }
  const int k = m / 4;
  if (twist % k != 0)
  {
    error = "the quad rows twist by " + std::to_string(twist) + " edges once around the longitude, not a multiple " +
      "of a quarter of the meridian (" + std::to_string(k) + " edges): make the quads with the sweepable option";
    return false;
  }
  structure.Rows = numRows;
  structure.Twist = twist;
  structure.GridVertex.resize(static_cast<size_t>(numRows) * m);
  for (int j = 0; j < numRows; ++j)
  {
    std::copy(rows[j].begin(), rows[j].end(), structure.GridVertex.begin() + static_cast<size_t>(j) * m);
  }
  return true;
}

HexSweepStatus SweepHexMesh(
  const SurfaceMesh& quads, const HexSweepOptions& options, HexSweepResult& result, std::string& error)
{
  result = HexSweepResult();
  auto start = std::chrono::steady_clock::now();
  result.QuadSurfaceVolume = EnclosedVolume(quads);
  if (!(result.QuadSurfaceVolume > 0.0))
  {
    error = "the quad surface encloses a non-positive volume (" + std::to_string(result.QuadSurfaceVolume) +
      "): it must be closed and oriented outward";
    return HexSweepStatus::InvalidInput;
  }
  try
  {
    ValidateQuadSurface(quads);
  }
  catch (const HexInputError& e)
  {
    error = e.what();
    return HexSweepStatus::InvalidInput;
  }
  if (options.Placement == HexSweepPlacement::VolumetricHarmonic && !options.Tetrahedra &&
    (options.TetGenSwitches.find('p') == std::string::npos || options.TetGenSwitches.find('Y') == std::string::npos))
  {
    error = "the TetGen switches '" + options.TetGenSwitches +
      "' must contain p (a piecewise linear complex) and Y (keep the boundary quads' triangles)";
    return HexSweepStatus::InvalidInput;
  }
  if (!ReadSweepStructure(quads, options.PushOffFraction, result.Structure, error))
  {
    // Say whether any hex mesh exists at all (Erickson 2014): then only the quads' structure is the problem.
    try
    {
      const HexCheckResult verdict = CheckHexExistence(quads);
      result.AdmitsHexMesh = verdict.AdmitsHexMesh ? 1 : 0;
      if (!verdict.AdmitsHexMesh)
      {
        error += "; moreover no hex mesh has this boundary: " + verdict.Reason;
        if (verdict.Witness >= 0)
        {
          error += " (an odd cycle of " + std::to_string(verdict.HandleCycles[verdict.Witness].Edges) +
            " edges bounds inside the solid)";
        }
      }
    }
    catch (const std::exception&)
    {
      result.AdmitsHexMesh = -1;
    }
    return HexSweepStatus::InvalidInput;
  }
  const SweepStructure& s = result.Structure;
  result.StructureMs = MillisecondsSince(start);

  // The O-grid disk and the node numbering: boundary nodes are the quad-mesh vertices, interior nodes of layer j
  // follow all the quad-mesh points.
  start = std::chrono::steady_clock::now();
  const int k = s.LeafEdges / 4;
  const int rings = options.Rings > 0 ? options.Rings : std::max(1, static_cast<int>(std::lround(0.45 * k)));
  const OGrid disk(k, rings);
  const auto diskQuads = disk.Quads();
  result.BlockSize = k;
  result.Rings = rings;
  result.DiskQuads = static_cast<int>(diskQuads.size());
  result.DiskVertices = disk.Nodes();
  const int numPoints = quads.NumberOfPoints();
  const int interiorPerLayer = disk.Nodes() - s.LeafEdges;
  std::vector<int> interiorIndex(disk.Nodes(), -1);
  for (int d = 0, i = 0; d < disk.Nodes(); ++d)
  {
    if (!disk.IsBoundary(d))
    {
      interiorIndex[d] = i++;
    }
  }
  const int quarterTurns = (s.Twist / k) % 4;
  auto node = [&](int d, int layer) {
    if (layer == s.Rows)
    {
      for (int t = 0; t < quarterTurns; ++t)
      {
        d = disk.QuarterTurn(d);
      }
      layer = 0;
    }
    if (disk.IsBoundary(d))
    {
      return s.Vertex(layer, disk.BoundaryPosition(d));
    }
    return numPoints + layer * interiorPerLayer + interiorIndex[d];
  };
  HexMesh& mesh = result.Mesh;
  const int numInterior = s.Rows * interiorPerLayer;
  mesh.Points = quads.Points;
  mesh.Points.resize(static_cast<size_t>(numPoints) + numInterior, Eigen::Vector3d::Zero());
  mesh.Hexes.reserve(static_cast<size_t>(s.Rows) * diskQuads.size());
  for (int j = 0; j < s.Rows; ++j)
  {
    for (const auto& q : diskQuads)
    {
      mesh.Hexes.push_back({ node(q[0], j), node(q[1], j), node(q[2], j), node(q[3], j), node(q[0], j + 1),
        node(q[1], j + 1), node(q[2], j + 1), node(q[3], j + 1) });
    }
  }

  // Harmonic placement: the graph Laplacian of the hex edges with the boundary fixed.
  std::vector<std::vector<int>> neighbours(mesh.Points.size());
  {
    constexpr int edges[12][2] = { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 3, 0 }, { 4, 5 }, { 5, 6 }, { 6, 7 },
      { 7, 4 }, { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } };
    for (const auto& h : mesh.Hexes)
    {
      for (const auto& e : edges)
      {
        neighbours[h[e[0]]].push_back(h[e[1]]);
        neighbours[h[e[1]]].push_back(h[e[0]]);
      }
    }
    for (auto& list : neighbours)
    {
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
    }
  }
  // The volumetric map first (DESIGN.md §4.7); the grid-harmonic map places whatever it did not.
  std::vector<char> placed(mesh.Points.size(), 0);
  std::fill(placed.begin(), placed.begin() + numPoints, 1);
  if (options.Placement == HexSweepPlacement::VolumetricHarmonic)
  {
    VolumetricStatistics stats;
    if (!VolumetricHarmonicPlacement(quads, s, disk, node, numPoints, options.Tetrahedra, options.TetGenSwitches, mesh,
          placed, stats,
          error))
    {
      return HexSweepStatus::Failed;
    }
    result.Tetrahedra = stats.Tetrahedra;
    result.TetPoints = stats.TetPoints;
    result.NotLocated = stats.NotLocated;
    result.TetGenMs = stats.TetGenMs;
    result.HarmonicMapMs = stats.SolveMs;
    result.LocateMs = stats.LocateMs;
  }
  std::vector<int> freeIndex(mesh.Points.size(), -1), freeVertices;
  for (size_t v = numPoints; v < mesh.Points.size(); ++v)
  {
    if (!placed[v])
    {
      freeIndex[v] = static_cast<int>(freeVertices.size());
      freeVertices.push_back(static_cast<int>(v));
    }
  }
  const int numFree = static_cast<int>(freeVertices.size());
  if (numFree > 0)
  {
    std::vector<Eigen::Triplet<double>> triplets;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(numFree, 3);
    for (int i = 0; i < numFree; ++i)
    {
      const int v = freeVertices[i];
      triplets.emplace_back(i, i, static_cast<double>(neighbours[v].size()));
      for (int w : neighbours[v])
      {
        if (freeIndex[w] >= 0)
        {
          triplets.emplace_back(i, freeIndex[w], -1.0);
        }
        else
        {
          rhs.row(i) += mesh.Points[w].transpose();
        }
      }
    }
    Eigen::SparseMatrix<double> laplacian(numFree, numFree);
    laplacian.setFromTriplets(triplets.begin(), triplets.end());
    // Conjugate gradients with an incomplete Cholesky preconditioner: a direct factorization of this periodic 3D
    // grid Laplacian fills in badly (tens of seconds at 100k vertices), while CG needs a few hundred cheap steps.
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
      Eigen::IncompleteCholesky<double>>
      solver;
    solver.setTolerance(1e-10);
    solver.setMaxIterations(10000);
    solver.compute(laplacian);
    if (solver.info() != Eigen::Success)
    {
      error = "the harmonic placement's Laplacian could not be preconditioned";
      return HexSweepStatus::Failed;
    }
    // Start from each interior vertex's layer at the mean of its boundary loop (a cheap, good first guess).
    Eigen::MatrixXd x(numFree, 3);
    for (int j = 0; j < s.Rows; ++j)
    {
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (int p = 0; p < s.LeafEdges; ++p)
      {
        centre += quads.Points[s.Vertex(j, p)];
      }
      centre /= static_cast<double>(s.LeafEdges);
      for (int i = 0; i < interiorPerLayer; ++i)
      {
        const int v = numPoints + j * interiorPerLayer + i;
        if (freeIndex[v] >= 0)
        {
          x.row(freeIndex[v]) = centre.transpose();
        }
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      const Eigen::VectorXd column = solver.solveWithGuess(rhs.col(c), x.col(c));
      if (solver.info() != Eigen::Success)
      {
        error = "the harmonic placement did not converge";
        return HexSweepStatus::Failed;
      }
      x.col(c) = column;
    }
    for (int i = 0; i < numFree; ++i)
    {
      mesh.Points[freeVertices[i]] = x.row(i).transpose();
    }
  }
  // Orientation: the disk's counter-clockwise order times the row direction may describe negative cells.
  double signedVolume = 0.0;
  for (int h = 0; h < static_cast<int>(mesh.Hexes.size()); ++h)
  {
    signedVolume += HexVolume(mesh, h);
  }
  if (signedVolume < 0.0)
  {
    for (auto& h : mesh.Hexes)
    {
      std::swap(h[1], h[3]);
      std::swap(h[5], h[7]);
    }
  }
  result.PlacementMs = MillisecondsSince(start);

  // Quality after placement.
  start = std::chrono::steady_clock::now();
  auto census = [&](int& inverted, double& smallest) {
    inverted = 0;
    smallest = 1.0;
    for (int h = 0; h < static_cast<int>(mesh.Hexes.size()); ++h)
    {
      const double q = HexMinCornerScaledJacobian(mesh, h);
      smallest = std::min(smallest, q);
      inverted += q <= 0.0;
    }
  };
  census(result.InvertedBeforeUntangling, result.MinCornerScaledJacobianBeforeUntangling);

  // Untangling: coordinate-wise descent on the corner penalties of the hexes around each interior vertex whose
  // hexes are below the target, with a step that shrinks until the local objective decreases.
  std::vector<std::vector<std::pair<int, int>>> corners(mesh.Points.size()); // (hex, corner) at each vertex
  for (int h = 0; h < static_cast<int>(mesh.Hexes.size()); ++h)
  {
    for (int c = 0; c < 8; ++c)
    {
      corners[mesh.Hexes[h][c]].push_back({ h, c });
    }
  }
  // The hexes at any of `vertices`, sorted, once each: the only ones whose quality a move of them changes.
  auto HexesAround = [&](const std::vector<int>& vertices) {
    std::vector<int> hexes;
    for (int v : vertices)
    {
      for (const auto& hc : corners[v])
      {
        hexes.push_back(hc.first);
      }
    }
    std::sort(hexes.begin(), hexes.end());
    hexes.erase(std::unique(hexes.begin(), hexes.end()), hexes.end());
    return hexes;
  };
  // Reference edge length per vertex, from the harmonic placement: steps and thresholds are measured against it,
  // not against the moving neighbourhood (which would let a vertex run away).
  std::vector<double> reference(mesh.Points.size(), 0.0);
  for (size_t v = numPoints; v < mesh.Points.size(); ++v)
  {
    for (int w : neighbours[v])
    {
      reference[v] += (mesh.Points[w] - mesh.Points[v]).norm();
    }
    reference[v] /= static_cast<double>(std::max<size_t>(1, neighbours[v].size()));
  }
  // The smallest corner scaled Jacobian of the hexes at v.
  auto localMinimum = [&](int v) {
    double smallest = 1.0;
    for (const auto& hc : corners[v])
    {
      smallest = std::min(smallest, HexMinCornerScaledJacobian(mesh, hc.first));
    }
    return smallest;
  };

  // Phase 1, untangling (Knupp): minimise Σ max(0, β − α_c)² over the corner determinants α_c at each interior
  // vertex of an inverted hex, β = 0.05 × (the vertex's mean edge length)³, with the analytic gradient
  // ∂α/∂(neighbour i) = e_j × e_k (cyclic) and ∂α/∂(corner) = −Σ of those, and a backtracking step.
  auto untangleObjective = [&](int v, double beta, Eigen::Vector3d* gradient) {
    double total = 0.0;
    if (gradient)
    {
      gradient->setZero();
    }
    for (const auto& [h, c] : corners[v])
    {
      for (int cc = 0; cc < 8; ++cc)
      {
        const auto& hex = mesh.Hexes[h];
        const int corner = hex[cc];
        const int n[3] = { hex[CornerNeighbours[cc][0]], hex[CornerNeighbours[cc][1]], hex[CornerNeighbours[cc][2]] };
        if (corner != v && n[0] != v && n[1] != v && n[2] != v)
        {
          continue;
        }
        const Eigen::Vector3d e[3] = { mesh.Points[n[0]] - mesh.Points[corner], mesh.Points[n[1]] - mesh.Points[corner],
          mesh.Points[n[2]] - mesh.Points[corner] };
        const double alpha = e[0].dot(e[1].cross(e[2]));
        const double shortfall = beta - alpha;
        if (shortfall <= 0.0)
        {
          continue;
        }
        total += shortfall * shortfall;
        if (gradient)
        {
          Eigen::Vector3d dAlpha = Eigen::Vector3d::Zero();
          for (int i = 0; i < 3; ++i)
          {
            const Eigen::Vector3d d = e[(i + 1) % 3].cross(e[(i + 2) % 3]);
            if (n[i] == v)
            {
              dAlpha += d;
            }
            if (corner == v)
            {
              dAlpha -= d;
            }
          }
          *gradient -= 2.0 * shortfall * dAlpha;
        }
      }
    }
    return total;
  };
  // Only the hexes around the vertices moved in the last sweep can change: recheck just those.
  std::vector<int> candidates(mesh.Hexes.size());
  std::iota(candidates.begin(), candidates.end(), 0);
  for (int sweep = 0; sweep < 10 * options.UntangleSweeps && !candidates.empty(); ++sweep)
  {
    std::vector<int> active;
    for (int h : candidates)
    {
      if (HexMinCornerScaledJacobian(mesh, h) <= 0.0)
      {
        for (int v : mesh.Hexes[h])
        {
          if (v >= numPoints)
          {
            active.push_back(v);
            for (int w : neighbours[v])
            {
              if (w >= numPoints)
              {
                active.push_back(w);
              }
            }
          }
        }
      }
    }
    std::sort(active.begin(), active.end());
    active.erase(std::unique(active.begin(), active.end()), active.end());
    candidates = HexesAround(active);
    ++result.UntangleSweeps;
    bool moved = false;
    for (int v : active)
    {
      const double length = reference[v];
      const double beta = 0.05 * length * length * length;
      Eigen::Vector3d gradient;
      const double before = untangleObjective(v, beta, &gradient);
      const double norm = gradient.norm();
      if (before <= 0.0 || !(norm > 0.0))
      {
        continue;
      }
      const Eigen::Vector3d origin = mesh.Points[v];
      // Gauss–Newton-like first step (objective / |gradient|), capped at half an edge length.
      double step = std::min(0.5 * length, 2.0 * before / norm);
      for (int attempt = 0; attempt < 20; ++attempt, step *= 0.5)
      {
        mesh.Points[v] = origin - step * gradient / norm;
        if (untangleObjective(v, beta, nullptr) < (1.0 - 1e-9) * before)
        {
          moved = true;
          break;
        }
        mesh.Points[v] = origin;
      }
    }
    if (!moved)
    {
      break;
    }
  }

  auto localObjective = [&](int v) {
    double total = 0.0;
    for (const auto& [h, c] : corners[v])
    {
      // Every corner of every hex at v depends on v's position only if v is that corner or its neighbour.
      for (int cc = 0; cc < 8; ++cc)
      {
        total += CornerPenalty(CornerFrame(mesh, h, cc), options.UntangleTarget);
      }
    }
    return total;
  };
  // Smart Laplacian smoothing: move each interior vertex halfway to the mean of its grid neighbours when that
  // does not lower the worst scaled Jacobian of its hexes (the grid-harmonic placement is the fixed point; the
  // guard keeps the volumetric placement's good behaviour in concave cross-sections).
  for (int iteration = 0; iteration < options.SmoothingIterations; ++iteration)
  {
    int accepted = 0;
    for (size_t v = numPoints; v < mesh.Points.size(); ++v)
    {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (int w : neighbours[v])
      {
        mean += mesh.Points[w];
      }
      mean /= static_cast<double>(neighbours[v].size());
      const Eigen::Vector3d origin = mesh.Points[v];
      const double before = localMinimum(static_cast<int>(v));
      mesh.Points[v] = 0.5 * (origin + mean);
      if (localMinimum(static_cast<int>(v)) >= before)
      {
        ++accepted;
      }
      else
      {
        mesh.Points[v] = origin;
      }
    }
    if (accepted == 0)
    {
      break;
    }
  }

  // Phase 2, quality: the same descent on the scaled-Jacobian shortfall below the target (numerical gradient).
  std::vector<char> touched(mesh.Points.size(), 0);
  candidates.resize(mesh.Hexes.size());
  std::iota(candidates.begin(), candidates.end(), 0);
  for (int sweep = 0; sweep < options.UntangleSweeps && !candidates.empty(); ++sweep)
  {
    std::vector<int> active;
    for (int h : candidates)
    {
      if (HexMinCornerScaledJacobian(mesh, h) < options.UntangleTarget)
      {
        for (int v : mesh.Hexes[h])
        {
          if (v >= numPoints)
          {
            active.push_back(v);
          }
        }
      }
    }
    std::sort(active.begin(), active.end());
    active.erase(std::unique(active.begin(), active.end()), active.end());
    if (active.empty())
    {
      break;
    }
    candidates = HexesAround(active);
    ++result.UntangleSweeps;
    bool moved = false;
    for (int v : active)
    {
      const double before = localObjective(v);
      if (before <= 0.0)
      {
        continue;
      }
      // Numerical gradient (the objective is cheap and local).
      const Eigen::Vector3d origin = mesh.Points[v];
      const double scale = reference[v];
      const double worstBefore = localMinimum(v);
      const double hstep = 1e-4 * scale;
      Eigen::Vector3d gradient;
      for (int a = 0; a < 3; ++a)
      {
        mesh.Points[v][a] = origin[a] + hstep;
        const double plus = localObjective(v);
        mesh.Points[v][a] = origin[a] - hstep;
        const double minus = localObjective(v);
        mesh.Points[v][a] = origin[a];
        gradient[a] = (plus - minus) / (2.0 * hstep);
      }
      const double norm = gradient.norm();
      if (!(norm > 0.0))
      {
        continue;
      }
      double step = 0.25 * scale;
      for (int attempt = 0; attempt < 12; ++attempt, step *= 0.5)
      {
        mesh.Points[v] = origin - step * gradient / norm;
        // Accept only moves that lower the penalty without making the worst hex at v worse.
        if (localObjective(v) < before && localMinimum(v) >= std::min(worstBefore, options.UntangleTarget))
        {
          moved = true;
          if (!touched[v])
          {
            touched[v] = 1;
            ++result.UntangledVertices;
          }
          break;
        }
        mesh.Points[v] = origin;
      }
    }
    if (!moved)
    {
      break;
    }
  }
  census(result.Inverted, result.MinCornerScaledJacobian);
  result.UntangleMs = MillisecondsSince(start);

  result.Volume = 0.0;
  for (int h = 0; h < static_cast<int>(mesh.Hexes.size()); ++h)
  {
    result.Volume += HexVolume(mesh, h);
  }
  result.BoundaryMatchesInput = BoundaryEqualsQuads(mesh, quads);
  if (!result.BoundaryMatchesInput)
  {
    error = "internal error: the hex mesh's boundary is not the input quad mesh";
    return HexSweepStatus::Failed;
  }
  return HexSweepStatus::Ok;
}

} // namespace cm
