#include "HexSweep.h"

#include "DomainGeometry.h"
#include "HexExistence.h"
#include "LinkingNumbers.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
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

// Untangling objective of one corner: a smooth penalty on corner scaled Jacobians below `target`, plus a weak
// pull of the edge lengths towards their mean (keeps the optimisation from collapsing the corner).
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
  const std::vector<int>* longitude = nullptr;
  if (lkFirstSecond == 0 && lkSecondFirst != 0)
  {
    meridian = &first;
    longitude = &second;
  }
  else if (lkSecondFirst == 0 && lkFirstSecond != 0)
  {
    meridian = &second;
    longitude = &first;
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
  (void)longitude;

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
  {
    std::vector<Eigen::Triplet<double>> triplets;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(numInterior, 3);
    for (int i = 0; i < numInterior; ++i)
    {
      const int v = numPoints + i;
      triplets.emplace_back(i, i, static_cast<double>(neighbours[v].size()));
      for (int w : neighbours[v])
      {
        if (w >= numPoints)
        {
          triplets.emplace_back(i, w - numPoints, -1.0);
        }
        else
        {
          rhs.row(i) += mesh.Points[w].transpose();
        }
      }
    }
    Eigen::SparseMatrix<double> laplacian(numInterior, numInterior);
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
    Eigen::MatrixXd x(numInterior, 3);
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
        x.row(j * interiorPerLayer + i) = centre.transpose();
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
    for (int i = 0; i < numInterior; ++i)
    {
      mesh.Points[numPoints + i] = x.row(i).transpose();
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
    candidates.clear();
    for (int v : active)
    {
      for (const auto& hc : corners[v])
      {
        candidates.push_back(hc.first);
      }
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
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
    candidates.clear();
    for (int v : active)
    {
      for (const auto& hc : corners[v])
      {
        candidates.push_back(hc.first);
      }
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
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
