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

// The lattice of the hex mesh: (n_x + 1)(n_y + 1)(n_z + 1) nodes (i, j, k), each a hex-mesh vertex id.
struct BallLattice
{
  std::array<int, 3> N;
  std::vector<int> Vertex;
  size_t Index(int i, int j, int k) const { return (static_cast<size_t>(i) * (N[1] + 1) + j) * (N[2] + 1) + k; }
  int operator()(int i, int j, int k) const { return this->Vertex[this->Index(i, j, k)]; }
};

// tan of a grid angle, exactly ±1 at the ends (the cube's faces), as CubeMapQuads projects the lattice.
double Tangent(const std::vector<double>& t, int i)
{
  const int n = static_cast<int>(t.size()) - 1;
  return i == 0 ? -1.0 : i == n ? 1.0 : std::tan(t[i]);
}

// Where each lattice node (BallLattice::Index order) sits in the parameter domain, and the padding's offset.
//  Box: (i, j, k) itself, or padded the shrunk box x ↦ δ + x (n − 2δ)/n with δ = t h, h = (n − 2δ)/n the shrunk
//    box's cell on its shortest axis: the padding is then about as thick as the inner cells next to it.
//  Ball: w = Frame (tan t_x(i), tan t_y(j), tan t_z(k)), the cube whose central projection made the quads, so a
//    boundary node and its quad point lie on one ray. Padded: the flat inner cube a w, joined radially to the
//    sphere (an O-grid), with a√3 (1 + t π/n) = 1: along the diagonals the gap is t of the inner cube's corner
//    cell diagonals (√3 aπ/n at the equiangular grid's corners) — the padding cannot be thinner there and still
//    leave the inner cube flat. Unpadded: the cube pushed radially onto the ball, w ‖w‖∞ / ‖w‖₂ (its boundary is
//    the quads' sphere points).
std::vector<Eigen::Vector3d> LatticeParameters(
  const BallLattice& lattice, const CubeMapQuadMesh& quads, const BallHexOptions& options, double& offset)
{
  const auto& n = lattice.N;
  const double t = options.PaddingThickness;
  const int shortest = *std::min_element(n.begin(), n.end());
  offset = 0.0;
  if (options.Padding)
  {
    offset = options.Domain == BallParameterDomain::Box ? t * shortest / (shortest + 2.0 * t)
                                                        : 1.0 / (std::sqrt(3.0) * (1.0 + t * M_PI / shortest));
  }
  std::vector<Eigen::Vector3d> parameter(lattice.Vertex.size());
  for (int i = 0; i <= n[0]; ++i)
  {
    for (int j = 0; j <= n[1]; ++j)
    {
      for (int k = 0; k <= n[2]; ++k)
      {
        Eigen::Vector3d& x = parameter[lattice.Index(i, j, k)];
        if (options.Domain == BallParameterDomain::Box)
        {
          const Eigen::Vector3d ijk(i, j, k), size(n[0], n[1], n[2]);
          x = options.Padding
            ? (Eigen::Vector3d::Constant(offset) + ijk.cwiseProduct(size - Eigen::Vector3d::Constant(2.0 * offset)).cwiseQuotient(size)).eval()
            : ijk;
          continue;
        }
        const Eigen::Vector3d cube(Tangent(quads.GridAngles[0], i), Tangent(quads.GridAngles[1], j),
          Tangent(quads.GridAngles[2], k));
        x = options.Padding ? (offset * quads.Frame * cube).eval()
                            : (cube.lpNorm<Eigen::Infinity>() / cube.norm() * quads.Frame * cube).eval();
      }
    }
  }
  return parameter;
}

// The padding thinned to the local cell size: each padding hex's inner node (a lattice boundary node) goes to its
// quad point moved along the inward normal of the quads by t mean quad edges there, and the lattice's interior
// follows by the graph-harmonic extension of those displacements (the lattice hexes' edge graph, its boundary
// fixed). The O-grid's padding edges are up to 1 − a ≈ half the radius at the inner cube's face centres (spot at
// 4000 quads: 6.8 mean quad edges on average); in a thin part such an edge runs through the whole part, its
// direction far from the normal, and the hex inverts (all of spot's 457 inverted hexes are padding hexes).
bool ThinPadding(const CubeMapQuadMesh& quads, const BallLattice& lattice, double thickness, HexMesh& mesh,
  std::string& error)
{
  const int numQuadPoints = static_cast<int>(quads.Points.size());
  std::vector<double> edge(numQuadPoints, 0.0);
  std::vector<int> count(numQuadPoints, 0);
  std::vector<Eigen::Vector3d> normal(numQuadPoints, Eigen::Vector3d::Zero());
  for (const auto& q : quads.Quads)
  {
    const auto& x = quads.Points;
    const Eigen::Vector3d area = 0.5 * (x[q[2]] - x[q[0]]).cross(x[q[3]] - x[q[1]]); // the bilinear quad's vector area
    for (int k = 0; k < 4; ++k)
    {
      normal[q[k]] += area;
    }
    for (int c = 0; c < 4; ++c)
    {
      const double length = (quads.Points[q[c]] - quads.Points[q[(c + 1) % 4]]).norm();
      edge[q[c]] += length;
      edge[q[(c + 1) % 4]] += length;
      count[q[c]] += 2; // both ends of the edge, counted at its first end: each point is that once per quad
    }
  }
  HexMesh displacement;
  displacement.Points.assign(mesh.Points.size(), Eigen::Vector3d::Zero());
  displacement.Hexes.assign(mesh.Hexes.begin(), mesh.Hexes.end() - static_cast<long>(quads.Quads.size()));
  std::vector<char> fixed(mesh.Points.size(), 0);
  std::fill(fixed.begin(), fixed.begin() + numQuadPoints, 1);
  for (int p = 0; p < numQuadPoints; ++p)
  {
    const auto& l = quads.Lattice[p];
    const int v = lattice(l[0], l[1], l[2]);
    const double wanted = thickness * edge[p] / std::max(1, count[p]);
    fixed[v] = 1;
    const Eigen::Vector3d inward = -normal[p].normalized();
    displacement.Points[v] = quads.Points[p] + wanted * inward - mesh.Points[v];
  }
  if (!PlaceByGraphHarmonicMap(displacement, HexEdgeNeighbours(displacement), fixed, error))
  {
    return false;
  }
  for (size_t v = numQuadPoints; v < mesh.Points.size(); ++v)
  {
    mesh.Points[v] += displacement.Points[v];
  }
  return true;
}

// Numbers the lattice nodes and builds the hexes. Without padding the nodes on ∂B are the quad points; with it
// every node is new, and each quad is joined to its lattice copy on the inner box's boundary.
BallLattice BuildLatticeHexes(const CubeMapQuadMesh& quads, bool padding, HexMesh& mesh, int& paddingHexes)
{
  BallLattice lattice;
  const auto& n = quads.Counts;
  lattice.N = n;
  const size_t nodes = static_cast<size_t>(n[0] + 1) * (n[1] + 1) * (n[2] + 1);
  lattice.Vertex.assign(nodes, -1);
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
  for (int& v : lattice.Vertex)
  {
    if (v < 0)
    {
      v = static_cast<int>(mesh.Points.size());
      mesh.Points.push_back(Eigen::Vector3d::Zero());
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

// Steps 1–2 of BallHexMesh.h: the harmonic map u of the tetrahedralized solid onto the parameter domain (the box
// with the cube map as boundary values, or the unit ball with the spherical map), as each tetrahedron's corner
// images.
bool HarmonicMapToDomain(const SurfaceMesh& boundary, const std::vector<Eigen::Vector3d>& boundaryValues,
  const BallHexOptions& options, TetrahedralMesh& tets, std::vector<std::array<Eigen::Vector3d, 4>>& images,
  BallHexResult& result, std::string& error)
{
  auto clock = std::chrono::steady_clock::now();
  tets = TetrahedralizeDomain(boundary, options.TetGenSwitches); // throws on input TetGen refuses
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
  for (int v = 0; v < boundary.NumberOfPoints(); ++v)
  {
    const int q = tets.SurfaceVertex[v];
    if (q < 0)
    {
      continue;
    }
    const Eigen::Vector3d& c = boundaryValues[v];
    fixed[q] = 1;
    for (int axis = 0; axis < 3; ++axis)
    {
      u[axis][q] = c[axis];
    }
  }
  const TetComplex complex = BuildTetComplex(tets);
  const std::vector<double> weight = TetCotanWeights(tets, complex, options.CotanWeightFloor);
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
  const std::vector<std::array<Eigen::Vector3d, 4>>& images, const BallLattice& lattice,
  const std::vector<Eigen::Vector3d>& parameter, BallParameterDomain domain, int numQuadPoints, HexMesh& mesh,
  std::vector<char>& placed, BallHexResult& result)
{
  const auto clock = std::chrono::steady_clock::now();
  const Eigen::Vector3d n(lattice.N[0], lattice.N[1], lattice.N[2]);
  const Eigen::Vector3d high = domain == BallParameterDomain::Box ? n : Eigen::Vector3d::Ones();
  const Eigen::Vector3d low = domain == BallParameterDomain::Box ? Eigen::Vector3d::Zero().eval() : (-high).eval();
  const MappedTetLocator locator(tets, images, low - 0.05 * (high - low), high + 0.05 * (high - low));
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
    if (locator.Locate(parameter[index], position) >= -1e-9)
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
  if (!(options.PaddingThickness > 0.0 && options.PaddingThickness <= 8.0))
  {
    error = "PaddingThickness must lie in (0, 8] cells";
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

  // The hexes fill the solid the quads bound, so the tetrahedra are that solid's, with exact boundary values (the
  // lattice, or the quads' sphere points). Folded quads can make the quad surface self-intersect, which TetGen
  // does not survive (it frees its pools twice): then the input surface's solid is used, its vertices carried to
  // the parameter domain by the layout.
  const bool box = options.Domain == BallParameterDomain::Box;
  TetrahedralMesh tets;
  std::vector<std::array<Eigen::Vector3d, 4>> images;
  bool mapped = false;
  try
  {
    result.TetrahedralizedQuads = SelfIntersectingFaces(quadSurface).empty();
    std::vector<Eigen::Vector3d> values;
    if (result.TetrahedralizedQuads)
    {
      for (size_t p = 0; p < quads.Points.size(); ++p)
      {
        const auto& l = quads.Lattice[p];
        values.push_back(box ? Eigen::Vector3d(l[0], l[1], l[2]) : quads.SpherePoints[p]);
      }
    }
    else
    {
      for (int v = 0; v < surface.NumberOfPoints(); ++v)
      {
        // The sphere the quads were laid out on (the area-equalized one), not the conformal input map.
        const Eigen::Vector3d& s = quads.VertexSphere.size() == sphere.size() ? quads.VertexSphere[v] : sphere[v];
        values.push_back(box ? CubeBoundaryCoordinate(quads, s) : s);
      }
    }
    mapped = HarmonicMapToDomain(
      result.TetrahedralizedQuads ? quadSurface : surface, values, options, tets, images, result, error);
  }
  catch (const std::exception& e)
  {
    error = std::string("TetGen could not tetrahedralize the solid: ") + e.what();
    return BallHexStatus::InvalidInput;
  }
  if (!mapped)
  {
    return BallHexStatus::Failed;
  }

  HexMesh& mesh = result.Mesh;
  const BallLattice lattice = BuildLatticeHexes(quads, options.Padding, mesh, result.PaddingHexes);
  const std::vector<Eigen::Vector3d> parameter = LatticeParameters(lattice, quads, options, result.PaddingOffset);
  std::vector<char> placed;
  PlaceLatticeNodes(
    surface, tets, images, lattice, parameter, options.Domain, result.QuadPoints, mesh, placed, result);
  const std::vector<std::vector<int>> neighbours = HexEdgeNeighbours(mesh);
  if (result.NotLocated > 0 && !PlaceByGraphHarmonicMap(mesh, neighbours, placed, error))
  {
    return BallHexStatus::Failed;
  }
  HexQualityCensus(mesh, result.InvertedBeforeImprovement, result.MinScaledJacobianBeforeImprovement);
  result.InvertedOGrid = result.InvertedBeforeImprovement;

  auto clock = std::chrono::steady_clock::now();
  const std::vector<Eigen::Vector3d> placedPoints = mesh.Points;
  HexImprovementStatistics statistics;
  // The O-grid inverts where the solid is thin (its padding edges run through the part): try the padding thinned
  // along the inward normals, improved, and keep it only if it ends with fewer inverted hexes than the O-grid's
  // placement; otherwise the O-grid is improved as before.
  bool thinned = false;
  if (result.InvertedOGrid > 0 && options.Padding && options.Domain == BallParameterDomain::Ball)
  {
    if (!ThinPadding(quads, lattice, options.PaddingThickness, mesh, error))
    {
      return BallHexStatus::Failed;
    }
    ImproveHexMesh(mesh, result.QuadPoints, neighbours, options.Improvement, statistics);
    result.ThinnedImprovement = statistics;
    int inverted = 0;
    double smallest = 0.0;
    HexQualityCensus(mesh, inverted, smallest);
    result.InvertedThinned = inverted;
    thinned = inverted < result.InvertedOGrid;
    if (!thinned)
    {
      mesh.Points = placedPoints;
      statistics = HexImprovementStatistics();
    }
  }
  result.ThinnedPadding = thinned;
  if (!thinned)
  {
    ImproveHexMesh(mesh, result.QuadPoints, neighbours, options.Improvement, statistics);
  }
  result.Improvement = statistics;
  result.ImprovementSweeps = statistics.Sweeps;
  result.ImprovedVertices = statistics.ImprovedVertices;
  result.ImproveMs = MillisecondsSince(clock);
  HexQualityCensus(mesh, result.Inverted, result.MinScaledJacobian);
  // The untangling phase may leave more inverted hexes than it found (measured on meshes whose boundary quads
  // fold): then the harmonic placement is the better answer.
  if (result.Inverted > result.InvertedBeforeImprovement)
  {
    mesh.Points = placedPoints;
    result.Inverted = result.InvertedBeforeImprovement;
    result.MinScaledJacobian = result.MinScaledJacobianBeforeImprovement;
    result.ImprovementReverted = true;
    result.ThinnedPadding = false;
  }
  double sum = 0.0;
  for (int h = 0; h < static_cast<int>(mesh.Hexes.size()); ++h)
  {
    sum += HexMinCornerScaledJacobian(mesh, h);
  }
  result.MeanScaledJacobian = mesh.Hexes.empty() ? 0.0 : sum / static_cast<double>(mesh.Hexes.size());
  result.Volume = HexMeshVolume(mesh);
  result.BoundaryMatchesQuads = BoundaryEqualsQuads(mesh, quadSurface);
  result.SingularEdges = CountSingularEdges(mesh);
  result.TotalMs = MillisecondsSince(start);
  if (!result.BoundaryMatchesQuads)
  {
    error = "internal error: the hex mesh's boundary is not the quad mesh";
    return BallHexStatus::Failed;
  }
  return BallHexStatus::Ok;
}

BallHexStatus BuildBallHexMesh(const SurfaceMesh& surface, const CubeMapQuadMesh& quads,
  const BallHexOptions& options, BallHexResult& result, std::string& error)
{
  return BuildBallHexMesh(surface, quads.VertexSphere, quads, options, result, error);
}

} // namespace cm
