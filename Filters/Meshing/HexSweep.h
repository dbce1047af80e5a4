// Hex mesh of a solid torus by sweeping a quad-meshed meridian disk around the longitude (DESIGN.md §4.7).
//
// Input: a closed quad surface of genus 1 whose vertices all have valence 4, i.e. a torus grid: its quad edges
// form two families of straight loops. One family must be meridians (each loop bounds a disk inside the solid;
// decided by linking numbers of pushed-off loops), with M = 4k edges per loop, stacked in N rows around the
// longitude; going once around, row 0 comes back rotated by the twist T, which must be a multiple of k (a whole
// number of quarter turns). vtkQuadFromFoliation's Sweepable option produces exactly such meshes.
//
// The meridian disk is meshed as an O-grid: an inner k × k block of quads (its 4 corners are the disk's only
// singular vertices, of valence 3) and R rings of 4k quads out to the boundary loop, so no boundary vertex is
// singular. The O-grid is symmetric under a quarter turn, so the same disk swept through the N rows closes up
// after the twist: one hex layer per quad row, the hex mesh's boundary is the input quad mesh face for face.
//
// Interior vertices are placed by the volumetric harmonic map of a TetGen tetrahedralization of the solid onto
// D × S¹ (a circle-valued angle and a disk coordinate whose holonomy is the twist; grid points mapped back by
// barycentric interpolation), or by the discrete harmonic map of the structured grid itself; then untangled
// (Knupp) and smoothed with a guard, boundary fixed. Pure C++ over Filters/Volume (TetGen, harmonic maps, point
// location, untangling), no VTK.
#pragma once

#include "HexMesh.h"
#include "HexUntangling.h"
#include "SurfaceMesh.h"
#include "Tetrahedralization.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace cm
{

/// The grid structure of a closed quad torus (all valences 4) as the sweep sees it.
struct SweepStructure
{
  /// M = 4k edges on every meridian loop, N rows (meridian loops), twist T in [0, M): following the transverse
  /// edges once around the longitude brings vertex p of row 0 to vertex p + T of row 0.
  int LeafEdges = 0, Rows = 0, Twist = 0;
  /// Quad-mesh vertex at row j, position p (Rows × LeafEdges, row-major). Position p + 1 follows p along the loop;
  /// row j + 1 is across one transverse edge.
  std::vector<int> GridVertex;
  int Vertex(int row, int position) const { return this->GridVertex[row * this->LeafEdges + position]; }
};

/// How the interior vertices are placed before untangling.
enum class HexSweepPlacement
{
  /// DESIGN.md §4.7: a TetGen tetrahedralization of the solid, the volumetric harmonic map onto D × S¹
  /// (circle-valued angle θ and a disk coordinate z with the twist as holonomy), grid points mapped back by
  /// barycentric interpolation. Stays inside non-convex cross-sections.
  VolumetricHarmonic = 0,
  /// The discrete harmonic map of the structured hex grid itself (every interior vertex the mean of its grid
  /// neighbours); no tetrahedra. Fast, but bridges concave cross-sections.
  GridHarmonic = 1,
};

struct HexSweepOptions
{
  HexSweepPlacement Placement = HexSweepPlacement::VolumetricHarmonic;
  /// TetGen switches of the volumetric placement; must preserve the boundary ("Y").
  std::string TetGenSwitches = "pYq1.5Q";
  /// A tetrahedral mesh of the solid to use instead of TetGen's (not owned; nullptr: tetrahedralize). Its
  /// boundary must be the quads split into triangles, SurfaceVertex giving the tet point of each quad vertex.
  const TetrahedralMesh* Tetrahedra = nullptr;
  /// Rings of quads between the O-grid's inner k × k block and the boundary loop; 0 chooses about 0.45 k
  /// (at least 1), for which the harmonic placement gives nearly square disk quads.
  int Rings = 0;
  /// Untangling: at most this many sweeps over the vertices of hexes with a corner scaled Jacobian below
  /// UntangleTarget.
  int UntangleSweeps = 100;
  /// Guarded Laplacian smoothing passes after untangling (a vertex moves halfway to its neighbours' mean only if
  /// the worst scaled Jacobian of its hexes does not drop).
  int SmoothingIterations = 10;
  double UntangleTarget = 0.2;
  /// Push-off distance for the linking numbers that identify the meridians (fraction of the shortest edge).
  double PushOffFraction = 0.05;
};

struct HexSweepResult
{
  SweepStructure Structure;
  /// O-grid: inner block size k and number of rings; quads and vertices of one disk.
  int BlockSize = 0, Rings = 0, DiskQuads = 0, DiskVertices = 0;
  HexMesh Mesh;
  /// Hexes with a non-positive corner Jacobian after the harmonic placement and after untangling; the smallest
  /// corner scaled Jacobian after each.
  int InvertedBeforeUntangling = 0, Inverted = 0;
  double MinCornerScaledJacobianBeforeUntangling = 0.0, MinCornerScaledJacobian = 0.0;
  int UntangleSweeps = 0, UntangledVertices = 0;
  /// The global untangling, when the local one left inverted hexes (GlobalUntangling.Regions == 0: not run).
  HexUntanglingStatistics GlobalUntangling;
  /// The boundary faces of the hex mesh (faces of exactly one hex) are the input quads (as vertex sets).
  bool BoundaryMatchesInput = false;
  /// Edges of valence ≠ 4 inside, ≠ 2 on the boundary: the O-grid's 4 block corners swept, 4 per row, valence 3.
  HexSingularEdges SingularEdges;
  /// Σ of the hex volumes (the trilinear cells' exact volumes) and the volume enclosed by the input quads.
  double Volume = 0.0, QuadSurfaceVolume = 0.0;
  /// When the input is rejected: 1 / 0 the hex-existence verdict of the quads (CheckHexExistence), −1 unknown.
  int AdmitsHexMesh = -1;
  /// Volumetric placement: tetrahedra and points of the TetGen mesh, hex vertices whose preimage was not found
  /// (they keep the grid-harmonic position), and its timings (inside PlacementMs).
  int Tetrahedra = 0, TetPoints = 0, NotLocated = 0;
  double TetGenMs = 0.0, HarmonicMapMs = 0.0, LocateMs = 0.0;
  double StructureMs = 0.0, PlacementMs = 0.0, UntangleMs = 0.0;
};

enum class HexSweepStatus
{
  Ok = 0,
  InvalidInput = 1, ///< not a sweepable genus-1 torus grid (the message says what to change upstream)
  Failed = 2,       ///< numerical failure
};

/// Reads the torus-grid structure of a closed, manifold, outward-oriented quad surface; false with `error` naming
/// what is wrong (a vertex of valence ≠ 4, the wrong genus, no meridian family, M not a multiple of 4, a twist
/// that is not a multiple of k).
bool ReadSweepStructure(const SurfaceMesh& quads, double pushOffFraction, SweepStructure& structure,
  std::string& error);

/// The whole sweep on a validated closed manifold quad surface (see HexSweep.h's introduction).
HexSweepStatus SweepHexMesh(
  const SurfaceMesh& quads, const HexSweepOptions& options, HexSweepResult& result, std::string& error);

} // namespace cm
