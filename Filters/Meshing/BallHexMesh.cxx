#include "BallHexMesh.h"

#include "TetComplex.h"
#include "TetPointLocation.h"
#include "Tetrahedralization.h"
#include "Timing.h"
#include "VolumetricHarmonicMap.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace cm
{

namespace
{

// x with t[floor x] ≤ angle ≤ t[floor x + 1], linear in between: the inverse of i ↦ t_i on [−π/4, π/4].
double InverseGridAngle(const std::vector<double>& t, double angle)
{
  const int n = static_cast<int>(t.size()) - 1;
  const int i = std::clamp(static_cast<int>(std::upper_bound(t.begin(), t.end(), angle) - t.begin()) - 1, 0, n - 1);
  const double step = t[i + 1] - t[i];
  return std::clamp(i + (step > 0.0 ? (angle - t[i]) / step : 0.0), 0.0, static_cast<double>(n));
}

// The lattice of the hex mesh: (n_x + 1)(n_y + 1)(n_z + 1) nodes (i, j, k), each a hex-mesh vertex id and a
// position in the parameter box B.
struct BallLattice
{
  std::array<int, 3> N;
  std::vector<int> Vertex;
  std::vector<Eigen::Vector3d> Parameter;
  size_t Index(int i, int j, int k) const { return (static_cast<size_t>(i) * (N[1] + 1) + j) * (N[2] + 1) + k; }
  int operator()(int i, int j, int k) const { return this->Vertex[this->Index(i, j, k)]; }
};

// Numbers the lattice nodes and builds the hexes. Without padding the nodes on ∂B are the quad points; with it
// every node is new and sits in the shrunk box [δ, n − δ], and each quad is joined to its copy on that box.
BallLattice BuildLatticeHexes(const CubeMapQuadMesh& quads, bool padding, double delta, HexMesh& mesh,
  int& paddingHexes)
{
  BallLattice lattice;
  const auto& n = quads.Counts;
  lattice.N = n;
  const size_t nodes = static_cast<size_t>(n[0] + 1) * (n[1] + 1) * (n[2] + 1);
  lattice.Vertex.assign(nodes, -1);
  lattice.Parameter.resize(nodes);
  const int numQuadPoints = static_cast<int>(quads.Points.size());
  if (!padding)
  {
    for (int p = 0; p < numQuadPoints; ++p)
    {
      const auto& l = quads.Lattice[p];
      lattice.Vertex[lattice.Index(l[0], l[1], l[2])] = p;
    }
  }
  mesh.Points = quads.Points;
  for (int i = 0; i <= n[0]; ++i)
  {
    for (int j = 0; j <= n[1]; ++j)
    {
      for (int k = 0; k <= n[2]; ++k)
      {
        const size_t index = lattice.Index(i, j, k);
        const Eigen::Vector3d ijk(i, j, k);
        // The shrunk box: x ↦ δ + x (n − 2δ)/n per axis.
        lattice.Parameter[index] = padding
          ? Eigen::Vector3d(delta + ijk[0] * (n[0] - 2.0 * delta) / n[0],
              delta + ijk[1] * (n[1] - 2.0 * delta) / n[1], delta + ijk[2] * (n[2] - 2.0 * delta) / n[2])
          : ijk;
        if (lattice.Vertex[index] < 0)
        {
          lattice.Vertex[index] = static_cast<int>(mesh.Points.size());
          mesh.Points.push_back(Eigen::Vector3d::Zero());
        }
      }
    }
  }
  // VTK order, positive in lattice coordinates: the bottom face counter-clockwise about +k, the top above it.
  mesh.Hexes.clear();
  mesh.Hexes.reserve(static_cast<size_t>(n[0]) * n[1] * n[2] + (padding ? quads.Quads.size() : 0));
  for (int i = 0; i < n[0]; ++i)
  {
    for (int j = 0; j < n[1]; ++j)
    {
      for (int k = 0; k < n[2]; ++k)
      {
        mesh.Hexes.push_back({ lattice(i, j, k), lattice(i + 1, j, k), lattice(i + 1, j + 1, k),
          lattice(i, j + 1, k), lattice(i, j, k + 1), lattice(i + 1, j, k + 1), lattice(i + 1, j + 1, k + 1),
          lattice(i, j + 1, k + 1) });
      }
    }
  }
  paddingHexes = 0;
  if (padding)
  {
    // The quads are outward: their inner copy (same order, normal pointing out towards the quad) is the bottom.
    for (const auto& q : quads.Quads)
    {
      std::array<int, 8> hex;
      for (int c = 0; c < 4; ++c)
      {
        const auto& l = quads.Lattice[q[c]];
        hex[c] = lattice(l[0], l[1], l[2]);
        hex[c + 4] = q[c];
      }
      mesh.Hexes.push_back(hex);
      ++paddingHexes;
    }
  }
  return lattice;
}

// Steps 1–2 of BallHexMesh.h: the harmonic map u: Ω → B of the tetrahedralized solid with the cube map as
// boundary values, as each tetrahedron's corner images.
bool HarmonicMapToBox(const SurfaceMesh& surface, const std::vector<Eigen::Vector3d>& sphere,
  const CubeMapQuadMesh& quads, const std::string& switches, TetrahedralMesh& tets,
  std::vector<std::array<Eigen::Vector3d, 4>>& images, BallHexResult& result, std::string& error)
{
  auto clock = std::chrono::steady_clock::now();
  tets = TetrahedralizeDomain(surface, switches); // throws on input TetGen refuses
  result.TetGenMs = MillisecondsSince(clock);
  clock = std::chrono::steady_clock::now();
  const int numTetPoints = static_cast<int>(tets.Points.size());
  result.Tetrahedra = static_cast<int>(tets.Tetrahedra.size());
  result.TetPoints = numTetPoints;
  std::vector<char> fixed(numTetPoints, 0);
  std::array<std::vector<double>, 3> u;
  for (auto& coordinate : u)
  {
    coordinate.assign(numTetPoints, 0.0);
  }
  for (int v = 0; v < surface.NumberOfPoints(); ++v)
  {
    const int q = tets.SurfaceVertex[v];
    if (q < 0)
    {
      continue;
    }
    const Eigen::Vector3d c = CubeBoundaryCoordinate(quads, sphere[v]);
    fixed[q] = 1;
    for (int axis = 0; axis < 3; ++axis)
    {
      u[axis][q] = c[axis];
    }
  }
  const TetComplex complex = BuildTetComplex(tets);
  const std::vector<double> weight = TetCotanWeights(tets, complex);
  for (auto& coordinate : u)
  {
    if (!SolveCircleValuedHarmonic(complex, weight, fixed, {}, coordinate, error))
    {
      return false;
    }
  }
  images.resize(tets.Tetrahedra.size());
  for (size_t t = 0; t < tets.Tetrahedra.size(); ++t)
  {
    for (int k = 0; k < 4; ++k)
    {
      const int q = tets.Tetrahedra[t][k];
      images[t][k] = Eigen::Vector3d(u[0][q], u[1][q], u[2][q]);
    }
  }
  result.HarmonicMapMs = MillisecondsSince(clock);
  return true;
}

// Step 3: the lattice nodes that are not quad points, pulled back through u; the ones no image contains are
// left to the graph-harmonic map, starting from the solid's centroid.
void PlaceLatticeNodes(const SurfaceMesh& surface, const TetrahedralMesh& tets,
  const std::vector<std::array<Eigen::Vector3d, 4>>& images, const BallLattice& lattice, int numQuadPoints,
  HexMesh& mesh, std::vector<char>& placed, BallHexResult& result)
{
  const auto clock = std::chrono::steady_clock::now();
  const Eigen::Vector3d n(lattice.N[0], lattice.N[1], lattice.N[2]);
  const MappedTetLocator locator(tets, images, -0.05 * n, 1.05 * n);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : surface.Points)
  {
    centroid += p;
  }
  centroid /= std::max(1, surface.NumberOfPoints());
  placed.assign(mesh.Points.size(), 0);
  std::fill(placed.begin(), placed.begin() + numQuadPoints, 1);
  for (size_t index = 0; index < lattice.Vertex.size(); ++index)
  {
    const int v = lattice.Vertex[index];
    if (v < numQuadPoints)
    {
      continue;
    }
    Eigen::Vector3d position;
    if (locator.Locate(lattice.Parameter[index], position) >= -1e-9)
    {
      mesh.Points[v] = position;
      placed[v] = 1;
    }
    else
    {
      mesh.Points[v] = centroid;
      ++result.NotLocated;
    }
  }
  result.LocateMs = MillisecondsSince(clock);
}

bool CheckArguments(const SurfaceMesh& surface, const std::vector<Eigen::Vector3d>& sphere,
  const CubeMapQuadMesh& quads, const BallHexOptions& options, std::string& error)
{
  const auto& n = quads.Counts;
  if (static_cast<int>(sphere.size()) != surface.NumberOfPoints())
  {
    error = "the ball hex mesh needs one sphere point per surface vertex (" + std::to_string(sphere.size()) +
      " for " + std::to_string(surface.NumberOfPoints()) + ")";
    return false;
  }
  if (n[0] < 1 || n[1] < 1 || n[2] < 1 || quads.Lattice.size() != quads.Points.size() || quads.Quads.empty() ||
    quads.GridAngles[0].size() != static_cast<size_t>(n[0] + 1) ||
    quads.GridAngles[1].size() != static_cast<size_t>(n[1] + 1) ||
    quads.GridAngles[2].size() != static_cast<size_t>(n[2] + 1))
  {
    error = "the quads are not a cube-map quad mesh (counts, lattice and grid angles disagree)";
    return false;
  }
  if (!(options.PaddingThickness > 0.0 && options.PaddingThickness <= 2.0))
  {
    error = "PaddingThickness must lie in (0, 2] cells";
    return false;
  }
  if (options.TetGenSwitches.find('p') == std::string::npos || options.TetGenSwitches.find('Y') == std::string::npos)
  {
    error = "the TetGen switches '" + options.TetGenSwitches +
      "' must contain p (a piecewise linear complex) and Y (keep the surface's triangles)";
    return false;
  }
  return true;
}

SurfaceMesh QuadSurface(const CubeMapQuadMesh& quads)
{
  SurfaceMesh mesh;
  mesh.Points = quads.Points;
  for (const auto& q : quads.Quads)
  {
    mesh.Faces.Add(q.begin(), q.end());
  }
  return mesh;
}

} // namespace

Eigen::Vector3d CubeBoundaryCoordinate(const CubeMapQuadMesh& layout, const Eigen::Vector3d& spherePoint)
{
  const Eigen::Vector3d u = layout.Frame.transpose() * spherePoint;
  int dominant = 0;
  u.cwiseAbs().maxCoeff(&dominant);
  Eigen::Vector3d c;
  for (int axis = 0; axis < 3; ++axis)
  {
    const int n = layout.Counts[axis];
    // On the face of the dominant axis; the other two by the inverse of the (warped) equiangular grid.
    c[axis] = axis == dominant ? (u[axis] > 0.0 ? n : 0.0)
                               : InverseGridAngle(layout.GridAngles[axis], std::atan(u[axis] / std::abs(u[dominant])));
  }
  return c;
}

BallHexStatus BuildBallHexMesh(const SurfaceMesh& surface, const std::vector<Eigen::Vector3d>& sphere,
  const CubeMapQuadMesh& quads, const BallHexOptions& options, BallHexResult& result, std::string& error)
{
  result = BallHexResult();
  const auto start = std::chrono::steady_clock::now();
  if (!CheckArguments(surface, sphere, quads, options, error))
  {
    return BallHexStatus::InvalidInput;
  }
  const SurfaceMesh quadSurface = QuadSurface(quads);
  result.Counts = quads.Counts;
  result.QuadPoints = static_cast<int>(quads.Points.size());
  result.QuadSurfaceVolume = EnclosedVolume(quadSurface);

  TetrahedralMesh tets;
  std::vector<std::array<Eigen::Vector3d, 4>> images;
  try
  {
    if (!HarmonicMapToBox(surface, sphere, quads, options.TetGenSwitches, tets, images, result, error))
    {
      return BallHexStatus::Failed;
    }
  }
  catch (const std::exception& e)
  {
    error = std::string("TetGen could not tetrahedralize the solid: ") + e.what();
    return BallHexStatus::InvalidInput;
  }

  // δ = t h with h = (n − 2δ)/n the shrunk box's cell on its shortest axis: the padding hexes are then about as
  // thick as the inner cells next to them, so neither layer is squashed against the other.
  const double t = options.PaddingThickness;
  const int shortest = *std::min_element(quads.Counts.begin(), quads.Counts.end());
  result.PaddingOffset = options.Padding ? t * shortest / (shortest + 2.0 * t) : 0.0;
  HexMesh& mesh = result.Mesh;
  const BallLattice lattice = BuildLatticeHexes(quads, options.Padding, result.PaddingOffset, mesh, result.PaddingHexes);
  std::vector<char> placed;
  PlaceLatticeNodes(surface, tets, images, lattice, result.QuadPoints, mesh, placed, result);
  const std::vector<std::vector<int>> neighbours = HexEdgeNeighbours(mesh);
  if (result.NotLocated > 0 && !PlaceByGraphHarmonicMap(mesh, neighbours, placed, error))
  {
    return BallHexStatus::Failed;
  }
  HexQualityCensus(mesh, result.InvertedBeforeImprovement, result.MinScaledJacobianBeforeImprovement);

  auto clock = std::chrono::steady_clock::now();
  HexImprovementStatistics statistics;
  ImproveHexMesh(mesh, result.QuadPoints, neighbours, options.Improvement, statistics);
  result.ImprovementSweeps = statistics.Sweeps;
  result.ImprovedVertices = statistics.ImprovedVertices;
  result.ImproveMs = MillisecondsSince(clock);
  HexQualityCensus(mesh, result.Inverted, result.MinScaledJacobian);
  double sum = 0.0;
  for (int h = 0; h < static_cast<int>(mesh.Hexes.size()); ++h)
  {
    sum += HexMinCornerScaledJacobian(mesh, h);
  }
  result.MeanScaledJacobian = mesh.Hexes.empty() ? 0.0 : sum / static_cast<double>(mesh.Hexes.size());
  result.Volume = HexMeshVolume(mesh);
  result.BoundaryMatchesQuads = BoundaryEqualsQuads(mesh, quadSurface);
  result.TotalMs = MillisecondsSince(start);
  if (!result.BoundaryMatchesQuads)
  {
    error = "internal error: the hex mesh's boundary is not the quad mesh";
    return BallHexStatus::Failed;
  }
  return BallHexStatus::Ok;
}

} // namespace cm
