#include "HexSweep.h"

#include "HexExistence.h"
#include "HexMeshImprovement.h"
#include "TetComplex.h"
#include "TetPointLocation.h"
#include "Timing.h"
#include "VolumetricHarmonicMap.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>

namespace cm
{

namespace
{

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

// The hex mesh's node of O-grid node d in layer j: boundary nodes are the quad-mesh vertices; the interior nodes of
// layer j follow all the quad-mesh points; layer N is layer 0 turned by the twist.
struct SweepNumbering
{
  SweepNumbering(const SweepStructure& s, const OGrid& disk, int numPoints)
    : S(s)
    , Disk(disk)
    , NumPoints(numPoints)
    , InteriorPerLayer(disk.Nodes() - s.LeafEdges)
    , InteriorIndex(disk.Nodes(), -1)
    , QuarterTurns((s.Twist / disk.K) % 4)
  {
    for (int d = 0, i = 0; d < disk.Nodes(); ++d)
    {
      if (!disk.IsBoundary(d))
      {
        this->InteriorIndex[d] = i++;
      }
    }
  }
  int operator()(int d, int layer) const
  {
    if (layer == this->S.Rows)
    {
      for (int t = 0; t < this->QuarterTurns; ++t)
      {
        d = this->Disk.QuarterTurn(d);
      }
      layer = 0;
    }
    if (this->Disk.IsBoundary(d))
    {
      return this->S.Vertex(layer, this->Disk.BoundaryPosition(d));
    }
    return this->NumPoints + layer * this->InteriorPerLayer + this->InteriorIndex[d];
  }
  const SweepStructure& S;
  const OGrid& Disk;
  int NumPoints, InteriorPerLayer;
  std::vector<int> InteriorIndex;
  int QuarterTurns;
};

// The hexes of the sweep: one layer per quad row, the disk's quads between consecutive layers.
void BuildSweptHexes(const SurfaceMesh& quads, const SweepStructure& s, const OGrid& disk,
  const SweepNumbering& node, HexMesh& mesh)
{
  const auto diskQuads = disk.Quads();
  mesh.Points = quads.Points;
  mesh.Points.resize(static_cast<size_t>(quads.NumberOfPoints()) + s.Rows * node.InteriorPerLayer,
    Eigen::Vector3d::Zero());
  mesh.Hexes.reserve(static_cast<size_t>(s.Rows) * diskQuads.size());
  for (int j = 0; j < s.Rows; ++j)
  {
    for (const auto& q : diskQuads)
    {
      mesh.Hexes.push_back({ node(q[0], j), node(q[1], j), node(q[2], j), node(q[3], j), node(q[0], j + 1),
        node(q[1], j + 1), node(q[2], j + 1), node(q[3], j + 1) });
    }
  }
}

// O-grid reference positions ξ_d in the unit disk: the Tutte map of the disk graph, boundary at e^{2πip/M}.
std::vector<std::complex<double>> DiskReferencePositions(const OGrid& disk, int m)
{
  const int numDisk = disk.Nodes();
  std::vector<std::complex<double>> xi(numDisk, 0.0);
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
  return xi;
}

struct VolumetricStatistics
{
  int Tetrahedra = 0, TetPoints = 0, NotLocated = 0;
  double TetGenMs = 0.0, SolveMs = 0.0, LocateMs = 0.0;
};

// The boundary data of the solid cylinder map on the tetrahedra: each surface point's row j and position p, the
// angle jumps across the seam on the boundary edges. False with `error` when the tetrahedral mesh's boundary is
// not the quads split in two.
bool CylinderBoundaryData(const SurfaceMesh& quads, const SweepStructure& s, const TetrahedralMesh& tets,
  const TetComplex& complex, std::vector<int>& rowOf, std::vector<int>& positionOf, std::vector<int>& jump,
  std::string& error)
{
  const int numTetPoints = static_cast<int>(tets.Points.size());
  rowOf.assign(numTetPoints, -1);
  positionOf.assign(numTetPoints, -1);
  for (int j = 0; j < s.Rows; ++j)
  {
    for (int p = 0; p < s.LeafEdges; ++p)
    {
      const int q = tets.SurfaceVertex[s.Vertex(j, p)];
      rowOf[q] = j;
      positionOf[q] = p;
    }
  }
  // The integer jump n(e) (low → high) of θ on surface edges from the rows: ±1 across the seam.
  jump.assign(complex.NumberOfEdges(), UnknownJump);
  int boundaryTriangles = 0;
  for (int id = 0; id < static_cast<int>(complex.Triangles.size()); ++id)
  {
    if (complex.TriangleTetrahedra[id] != 1)
    {
      continue;
    }
    ++boundaryTriangles;
    for (int q : complex.Triangles[id])
    {
      if (rowOf[q] < 0)
      {
        error = "the tetrahedral mesh's boundary has a point that is not a quad vertex (" +
          std::to_string(tets.Points[q].x()) + ", " + std::to_string(tets.Points[q].y()) + ", " +
          std::to_string(tets.Points[q].z()) + ")";
        return false;
      }
    }
    for (int e : complex.TriangleEdges[id])
    {
      const auto& edge = complex.Edges[e];
      jump[e] = -static_cast<int>(std::lround(static_cast<double>(rowOf[edge[1]]) / s.Rows -
        static_cast<double>(rowOf[edge[0]]) / s.Rows));
    }
  }
  if (boundaryTriangles != 2 * quads.NumberOfFaces())
  {
    error = "the tetrahedral mesh's boundary has " + std::to_string(boundaryTriangles) + " triangles, not the " +
      std::to_string(2 * quads.NumberOfFaces()) + " of the quads split in two";
    return false;
  }
  return true;
}

// The volumetric harmonic map of DESIGN.md §4.7 on a TetGen tetrahedralization of the solid: a circle-valued
// harmonic angle θ (boundary: row j ↦ j/N) and a disk coordinate z (boundary: position p ↦ e^{2πip/M}, the
// conformal U coordinate along the leaf), both cotan-harmonic inside; z is a section of the flat bundle whose
// holonomy around the longitude is the twist ρ = e^{−2πiT/M} (a quarter-turn power). Each hex node (disk node d,
// layer j) is the preimage of (ξ_d, j/N), ξ_d the node's position in the unit-disk O-grid, found by point location
// among the tetrahedra's images and barycentric interpolation.
bool VolumetricHarmonicPlacement(const SurfaceMesh& quads, const SweepStructure& s, const OGrid& disk,
  const SweepNumbering& node, const TetrahedralMesh* given, const std::string& switches, HexMesh& mesh,
  std::vector<char>& placed, VolumetricStatistics& stats, std::string& error)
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

  const TetComplex complex = BuildTetComplex(tets);
  std::vector<int> rowOf, positionOf, jump;
  if (!CylinderBoundaryData(quads, s, tets, complex, rowOf, positionOf, jump, error))
  {
    return false;
  }
  std::vector<char> boundary(numTetPoints, 0);
  for (int q = 0; q < numTetPoints; ++q)
  {
    boundary[q] = rowOf[q] >= 0;
  }
  if (!ExtendIntegerJumps(complex, boundary, jump, error))
  {
    return false;
  }
  const std::vector<double> weight = TetCotanWeights(tets, complex);

  // θ and z: interior unknowns, boundary fixed. z_j seen from i is ρ^{n(i→j)} z_j.
  const int quarterTurns = ((s.Twist / (m / 4)) % 4 + 4) % 4;
  const std::complex<double> rho = std::pow(std::complex<double>(0.0, -1.0), quarterTurns);
  std::vector<double> theta(numTetPoints, 0.0);
  std::vector<std::complex<double>> z(numTetPoints, 0.0);
  for (int q = 0; q < numTetPoints; ++q)
  {
    if (boundary[q])
    {
      theta[q] = static_cast<double>(rowOf[q]) / rows;
      z[q] = std::polar(1.0, 2.0 * M_PI * positionOf[q] / m);
    }
  }
  if (!SolveCircleValuedHarmonic(complex, weight, boundary, jump, theta, error) ||
    !SolveFlatBundleHarmonic(complex, weight, boundary, jump, rho, z, error))
  {
    return false;
  }
  stats.SolveMs = MillisecondsSince(clock);
  clock = std::chrono::steady_clock::now();

  const std::vector<std::complex<double>> xi = DiskReferencePositions(disk, m);
  // Images of the tetrahedra in (Re z, Im z, θ), lifted to the frame of their first vertex.
  const int numTets = static_cast<int>(tets.Tetrahedra.size());
  std::vector<std::array<Eigen::Vector3d, 4>> images(numTets);
  for (int t = 0; t < numTets; ++t)
  {
    const auto& tet = tets.Tetrahedra[t];
    for (int k = 0; k < 4; ++k)
    {
      int n = 0;
      if (k > 0)
      {
        const int e = complex.Edge(tet[0], tet[k]);
        n = complex.Edges[e][0] == tet[0] ? jump[e] : -jump[e];
      }
      const std::complex<double> zk = HolonomyPower(rho, n) * z[tet[k]];
      images[t][k] = Eigen::Vector3d(zk.real(), zk.imag(), theta[tet[k]] + n);
    }
  }
  const MappedTetLocator locator(tets, images, Eigen::Vector3d(-1.05, -1.05, -0.5), Eigen::Vector3d(1.05, 1.05, 1.5));
  // Preimage of (ξ, θ): the tetrahedron whose image contains it (or comes closest) over the lifts θ − 1, θ, θ + 1.
  auto locate = [&](std::complex<double> target, double level, Eigen::Vector3d& position) {
    double best = -std::numeric_limits<double>::infinity();
    for (int lift = -1; lift <= 1; ++lift)
    {
      const std::complex<double> zt = HolonomyPower(rho, lift) * target;
      const Eigen::Vector3d p(zt.real(), zt.imag(), level + lift);
      if (p[2] < locator.Low()[2] || p[2] > locator.High()[2])
      {
        continue;
      }
      Eigen::Vector3d candidate;
      const double score = locator.Locate(p, candidate);
      if (score > best)
      {
        best = score;
        position = candidate;
      }
    }
    return best >= -1e-9;
  };
  for (int j = 0; j < rows; ++j)
  {
    for (int d = 0; d < disk.Nodes(); ++d)
    {
      const int v = node(d, j);
      if (v < quads.NumberOfPoints())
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

// The input checks of SweepHexMesh and the sweep structure; on a structure that cannot be swept, whether any hex
// mesh has this boundary at all (Erickson 2014): then only the quads' structure is the problem.
HexSweepStatus CheckSweepInput(
  const SurfaceMesh& quads, const HexSweepOptions& options, HexSweepResult& result, std::string& error)
{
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
  if (ReadSweepStructure(quads, options.PushOffFraction, result.Structure, error))
  {
    return HexSweepStatus::Ok;
  }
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

// Interior vertex positions: the volumetric map first (DESIGN.md §4.7); the grid-harmonic map places whatever it
// did not, starting from each layer's interior at the mean of its boundary loop (a cheap, good first guess).
// Then the cells are oriented positively.
bool PlaceInteriorVertices(const SurfaceMesh& quads, const HexSweepOptions& options, const OGrid& disk,
  const SweepNumbering& node, const std::vector<std::vector<int>>& neighbours, HexSweepResult& result,
  std::string& error)
{
  const SweepStructure& s = result.Structure;
  HexMesh& mesh = result.Mesh;
  const int numPoints = quads.NumberOfPoints();
  std::vector<char> placed(mesh.Points.size(), 0);
  std::fill(placed.begin(), placed.begin() + numPoints, 1);
  if (options.Placement == HexSweepPlacement::VolumetricHarmonic)
  {
    VolumetricStatistics stats;
    if (!VolumetricHarmonicPlacement(
          quads, s, disk, node, options.Tetrahedra, options.TetGenSwitches, mesh, placed, stats, error))
    {
      return false;
    }
    result.Tetrahedra = stats.Tetrahedra;
    result.TetPoints = stats.TetPoints;
    result.NotLocated = stats.NotLocated;
    result.TetGenMs = stats.TetGenMs;
    result.HarmonicMapMs = stats.SolveMs;
    result.LocateMs = stats.LocateMs;
  }
  for (int j = 0; j < s.Rows; ++j)
  {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int p = 0; p < s.LeafEdges; ++p)
    {
      centre += quads.Points[s.Vertex(j, p)];
    }
    centre /= static_cast<double>(s.LeafEdges);
    for (int i = 0; i < node.InteriorPerLayer; ++i)
    {
      const int v = numPoints + j * node.InteriorPerLayer + i;
      if (!placed[v])
      {
        mesh.Points[v] = centre;
      }
    }
  }
  if (!PlaceByGraphHarmonicMap(mesh, neighbours, placed, error))
  {
    return false;
  }
  // The disk's counter-clockwise order times the row direction may describe negative cells.
  OrientHexesPositively(mesh);
  return true;
}

} // namespace

HexSweepStatus SweepHexMesh(
  const SurfaceMesh& quads, const HexSweepOptions& options, HexSweepResult& result, std::string& error)
{
  result = HexSweepResult();
  auto start = std::chrono::steady_clock::now();
  const HexSweepStatus inputStatus = CheckSweepInput(quads, options, result, error);
  if (inputStatus != HexSweepStatus::Ok)
  {
    return inputStatus;
  }
  const SweepStructure& s = result.Structure;
  result.StructureMs = MillisecondsSince(start);

  // The O-grid disk swept through the rows.
  start = std::chrono::steady_clock::now();
  const int k = s.LeafEdges / 4;
  const int rings = options.Rings > 0 ? options.Rings : std::max(1, static_cast<int>(std::lround(0.45 * k)));
  const OGrid disk(k, rings);
  result.BlockSize = k;
  result.Rings = rings;
  result.DiskQuads = static_cast<int>(disk.Quads().size());
  result.DiskVertices = disk.Nodes();
  const SweepNumbering node(s, disk, quads.NumberOfPoints());
  HexMesh& mesh = result.Mesh;
  BuildSweptHexes(quads, s, disk, node, mesh);
  const std::vector<std::vector<int>> neighbours = HexEdgeNeighbours(mesh);
  if (!PlaceInteriorVertices(quads, options, disk, node, neighbours, result, error))
  {
    return HexSweepStatus::Failed;
  }
  result.PlacementMs = MillisecondsSince(start);

  start = std::chrono::steady_clock::now();
  HexQualityCensus(mesh, result.InvertedBeforeUntangling, result.MinCornerScaledJacobianBeforeUntangling);
  HexImprovementOptions improvement;
  improvement.Sweeps = options.UntangleSweeps;
  improvement.SmoothingIterations = options.SmoothingIterations;
  improvement.Target = options.UntangleTarget;
  HexImprovementStatistics statistics;
  ImproveHexMesh(mesh, quads.NumberOfPoints(), neighbours, improvement, statistics);
  result.UntangleSweeps = statistics.Sweeps;
  result.UntangledVertices = statistics.ImprovedVertices;
  result.GlobalUntangling = statistics.Global;
  HexQualityCensus(mesh, result.Inverted, result.MinCornerScaledJacobian);
  result.UntangleMs = MillisecondsSince(start);

  result.Volume = HexMeshVolume(mesh);
  result.BoundaryMatchesInput = BoundaryEqualsQuads(mesh, quads);
  result.SingularEdges = CountSingularEdges(mesh);
  if (!result.BoundaryMatchesInput)
  {
    error = "internal error: the hex mesh's boundary is not the input quad mesh";
    return HexSweepStatus::Failed;
  }
  return HexSweepStatus::Ok;
}

} // namespace cm
