// The foliation of a closed triangle surface by the level sets of a circle-valued piecewise-linear function
// s: S → R/Z — the leaf coordinate of an orientable Strebel differential Φ = ω², Im ω = ds (DESIGN.md §4.4) —
// cut along its critical leaves into cylinders. Pure C++ (Eigen), no VTK.
//
// s is given by its value in [0, 1) at every vertex and, per edge, the integer n_e that unwraps it along the edge
// (s(hi) + n_e − s(lo) = ∫_lo^hi ds). Inside a triangle s is linear in the face-locally unwrapped vertex values,
// so every level set {s = y} is an exact polyline and every band s⁻¹((t_k, t_{k+1})) between consecutive critical
// values is an exact union of polygonal pieces of triangles. The critical vertices (the zeros of ds) are exactly on
// their levels; every other vertex that happens to equal a level is treated as lying infinitesimally above it
// (symbolic perturbation), so the combinatorics never depend on a floating-point tie. By PL Morse theory each
// connected component of a band is then an annulus of height t_{k+1} − t_k; a cylinder of the foliation is a
// maximal union of such annuli glued along regular leaves (level-set components that contain no zero).
#pragma once

#include "HolomorphicForms.h"
#include "MeshTopology.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace cm
{

/// A polyline of the foliation picture or of the critical graph.
struct FoliationPolyline
{
  enum Kinds
  {
    Critical = 0,   ///< a critical horizontal trajectory, from zero to zero
    Horizontal = 1, ///< a regular horizontal leaf (closed)
    Vertical = 2,   ///< a vertical trajectory (integral curve of ∇s) across a cylinder
  };
  int Kind = Horizontal;
  std::vector<Eigen::Vector3d> Points;
  /// s in [0, 1) at every point.
  std::vector<double> LeafCoordinate;
  /// The last point joins the first (which is not repeated).
  bool Closed = false;
  /// The cylinder the polyline lies in (-1 for critical trajectories).
  int Cylinder = -1;
  /// Critical and horizontal: the level s; vertical: the seed's position along its cylinder's core leaf, as a
  /// fraction in [0, 1) of the circumference.
  double Value = 0.0;
  /// Critical: index of the critical value (into CriticalValues); -1 otherwise.
  int Level = -1;
  /// Critical: the zero vertices at the start and at the end (-1 when the trajectory does not end at a zero).
  int StartZero = -1, EndZero = -1;
};

/// One cylinder: a maximal annulus swept by closed regular leaves.
struct FoliationCylinder
{
  /// Width of its range of s (the sum of the widths of the bands it is made of); in units of s.
  double Height = 0.0;
  /// ∫ |ds|² dA over the cylinder: its area in the flat metric |Φ| (exact for the PL function: faces are split at
  /// the critical levels).
  double Area = 0.0;
  /// Area / Height: the mean length of its leaves in the |Φ| metric.
  double Circumference = 0.0;
  /// |∮ *ds| along its core leaf (the period of the conjugate form, equal to the circumference for an exact
  /// conjugate: the Cauchy–Riemann check of the discrete Strebel differential).
  double StarPeriod = 0.0;
  /// Length of the core leaf in the |Φ| metric (Σ |ds| · length over its segments).
  double CoreLength = 0.0;
  /// Level of the core leaf (the middle of the widest band of the cylinder), in [0, 1).
  double CoreLevel = 0.0;
  /// Number of band components (annuli between consecutive critical levels) glued into it.
  int BandComponents = 0;
  /// Faces whose largest piece lies in this cylinder.
  int Faces = 0;
};

class CircleValuedFoliation
{
public:
  /// `s`: per vertex, in [0, 1); `edgeOffset`: per edge (lo → hi) the integer n_e; `zeros`: the critical
  /// vertices (their values are the critical levels); `form` (= ds) and `conjugate` (*ds): edge cochains, for the
  /// per-face vectors. `zeroTolerance` (optional, one per zero): how precisely each zero's critical value is known
  /// (e.g. the variation of s over its 1-ring). Consecutive critical levels closer than the sum of their
  /// tolerances form one thick critical level: the thin bands between them (slivers, the discretization's split
  /// of a saddle connection) are not cylinders — their pieces join the nearest cylinder — and the main bands are
  /// measured between the clusters' values (the most precisely known zero's). Throws std::runtime_error when the
  /// unwrapping is inconsistent around a face (ds not closed) or a face spans a whole period of s (the mesh is
  /// too coarse for the class).
  CircleValuedFoliation(const SurfaceMesh& mesh, const MeshTopology& topology, const std::vector<double>& s,
    const std::vector<int>& edgeOffset, const std::vector<Zero>& zeros, const Eigen::VectorXd& form,
    const Eigen::VectorXd& conjugate, const std::vector<double>& zeroTolerance = {});

  /// The algebraic number of times a closed vertex walk crosses the cylinder's core leaf in the direction of
  /// increasing s (= ± the intersection number of the walk with the core curve). For every closed walk x,
  /// Σ_cylinders Height × CoreCrossings(x) = ∮_x ds: the decomposition accounts for all of the periods.
  int CoreCrossings(int cylinder, const std::vector<int>& walk) const;

  /// Critical levels merged into a thick level with another, and the largest spread of s within a thick level.
  int MergedLevels() const { return this->NumMerged; }
  double LargestLevelSpread() const { return this->MaxMerge; }

  /// Distinct critical values in [0, 1), increasing (empty without zeros); one per thick level.
  const std::vector<double>& CriticalValues() const { return this->CriticalLevels; }
  const std::vector<FoliationCylinder>& Cylinders() const { return this->CylinderList; }
  /// Per face: the cylinder holding the largest part of it.
  const std::vector<int>& FaceCylinder() const { return this->FaceCylinders; }
  /// ∫ |ds|² dA over the surface (= Σ cylinder areas up to rounding).
  double TotalArea() const { return this->Total; }

  /// The critical horizontal trajectories: the level-set components through the zeros, split at the zeros.
  std::vector<FoliationPolyline> CriticalGraph() const;
  /// Regular horizontal leaves at s = (j + ½)/n, j = 0..n−1: every closed level-set component.
  std::vector<FoliationPolyline> HorizontalLeaves(int n) const;
  /// Vertical trajectories: about n × (circumference) per cylinder (spacing 1/n in the |Φ| metric, like the
  /// leaves), seeded evenly along each cylinder's core leaf and traced along ±∇s face to face until they leave
  /// the cylinder, reach a zero, or (cylinders without critical boundary) close up.
  std::vector<FoliationPolyline> VerticalTrajectories(int n, int maximumPerCylinder = 4096) const;

private:
  struct Piece
  {
    int Face;
    int Band; // face-local band copy index m·K + k
    double Area;
  };
  struct Node
  {
    int Vertex = -1;   // a zero on its level, or
    int Edge = -1;     // an edge crossing
    int EdgeLevel = 0; // level copy in the edge's unwrapping (lo at offset 0)
  };
  struct Segment
  {
    int Face;
    int LevelCopy; // face-local level copy index
    int A, B;      // node indices
  };
  // The construction steps, in order (StrebelFoliation.cxx); `Gluing` holds what they share.
  struct Gluing;
  void UnwrapFaces();
  void FindLevels(const std::vector<Zero>& zeros);
  void ClusterLevels(const std::vector<Zero>& zeros, const std::vector<double>& zeroTolerance);
  void ComputeFaceVectors(const Eigen::VectorXd& form, const Eigen::VectorXd& conjugate);
  void SplitFacesIntoPieces();
  void GluePiecesAcrossEdges(Gluing& gluing) const;
  void FindLevelSetNodes(Gluing& gluing);
  void FindLevelSegments(Gluing& gluing);
  void GluePiecesAcrossRegularLeaves(Gluing& gluing) const;
  void NumberCylinders(Gluing& gluing);
  void AssignSliverPieces(const Gluing& gluing);
  void MeasureCylinders(const Gluing& gluing);
  void FindCoreLeaves(const Gluing& gluing);
  /// Width of band k (from level k to the next, across 1 for the last).
  double BandWidth(int k) const;
  /// The height band k contributes to its cylinder: 0 for a sliver, else measured between its clusters' values.
  double MainWidth(int k) const;
  /// The band (0..K−1) of piece p.
  int BandOfPiece(int p) const;
  static double Fraction01(double x) { return x - std::floor(x); }

  int NumLevels() const { return static_cast<int>(this->Levels.size()); }
  double LevelValue(int levelCopy) const;
  int FloorDiv(int a, int b) const;
  /// Value of corner c of face f in the face's unwrapping (corner 0 at offset 0).
  int CornerOffset(int f, int c) const { return this->Offsets[3 * f + c]; }
  double CornerValue(int f, int c) const;
  /// Index of the highest level copy ≤ the vertex value (o, s_v), ties included.
  int Position(int offset, int v) const;
  /// Whether vertex v is a zero (it lies exactly on its own level).
  bool IsOn(int v) const { return this->VertexLevel[v] >= 0; }
  /// -1 / 0 / +1: the vertex value (o, s_v) below, exactly on (a zero on its own level), above level copy l.
  int Compare(int offset, int v, int levelCopy) const;
  int LowBand(int offset, int v) const { return this->Position(offset, v); }
  int HighBand(int offset, int v) const { return this->Position(offset, v) - (this->IsOn(v) ? 1 : 0); }
  int PieceIndex(int f, int band) const;
  /// The band copy containing a face-local value (ties: the band above).
  int BandOfValue(double value) const;
  Eigen::Vector3d EdgePoint(int e, double value) const; // point of edge e where the edge-unwrapped s = value
  int EdgeOffsetInFace(int f, int e) const;             // offset of e's lo vertex in face f's unwrapping
  /// The level set {s = y} in the given faces, face f at the face-local value m + y for its copy m (a regular
  /// value: a vertex equal to it counts as above). Nodes are edge crossings; each segment lies in one face.
  struct RegularSegments
  {
    std::vector<Eigen::Vector3d> Points; // per node
    std::vector<long long> Keys;         // per node: (edge, edge-local copy)
    std::vector<std::array<int, 2>> Segments;
    std::vector<int> Face, Copy; // per segment
  };
  RegularSegments RegularLevelSet(double y, const std::vector<std::pair<int, int>>& faceCopies) const;
  /// Closed chains of segments (each node in two segments): per loop, the nodes in order and the segment from
  /// node i to node i+1. Open chains (should not happen on a closed surface) are returned too.
  struct Chain
  {
    std::vector<int> Nodes, Segments;
    bool Closed = true;
  };
  static std::vector<Chain> ChainSegments(int numNodes, const std::vector<std::array<int, 2>>& segments);
  double FaceValueAt(int f, const Eigen::Vector3d& p) const;
  // Tracing a vertical trajectory (StrebelTrajectories.cxx): steps from a vertex and through a face until one
  // returns false (a zero, an extremum, the budget of rise spent, the cylinder's boundary, the surface's edge).
  struct VerticalTrace;
  FoliationPolyline TraceVertical(int cylinder, int face, const Eigen::Vector3d& start, double sign, double budget,
    bool stopAtBoundary) const;
  /// Where a trajectory at vertex v goes: into the face its direction enters (nextFace), else along the steepest
  /// edge upwards (nextVertex); both -1 at a local extremum of s.
  void LeaveVertex(int v, double sign, int& nextFace, int& nextVertex) const;
  bool StepFromVertex(VerticalTrace& trace, double sign, double budget) const;
  bool StepThroughFace(VerticalTrace& trace, int cylinder, double sign, double budget, bool stopAtBoundary) const;
  /// Whether the step through the face (`tau` along `d`) crosses a level into another cylinder; it then ends the
  /// trajectory there.
  bool StopAtCylinderBoundary(VerticalTrace& trace, int cylinder, double sign, const Eigen::Vector3d& d,
    double speed, double tau, double localValue) const;
  /// From point q on face edge `exitEdge` of the trace's face: into the neighbour face, or along the edge when
  /// both faces push the trajectory onto it.
  bool CrossEdge(VerticalTrace& trace, int exitEdge, const Eigen::Vector3d& q, double sign, double budget) const;

  const SurfaceMesh& Mesh;
  const MeshTopology& Topology;
  std::vector<double> S;
  std::vector<int> EdgeN;
  std::vector<int> Offsets; // 3 per face
  std::vector<double> Levels;
  std::vector<double> CriticalLevels;
  std::vector<int> VertexLevel; // level index of a zero on its own level, else -1
  std::vector<char> IsZero;
  std::vector<Eigen::Vector3d> Gradient, ConjugateVector, Normal;
  std::vector<double> FaceArea;
  std::vector<int> FirstBand, PieceOffset;
  std::vector<Piece> Pieces;
  std::vector<int> PieceCylinder, PieceBandComponent;
  std::vector<FoliationCylinder> CylinderList;
  std::vector<int> CylinderCoreComponent; // band component holding each cylinder's core leaf
  std::vector<std::vector<std::pair<int, int>>> CoreFaces; // (face, copy) of the core band component's pieces
  std::vector<double> CoreValue; // the core leaf's level in its band's unwrapping
  std::vector<std::vector<long long>> CoreNodes; // sorted node keys of each core leaf
  std::vector<int> FaceCylinders;
  double Total = 0.0;
  bool HasCriticalLevels = false;
  int NumMerged = 0;
  double MaxMerge = 0.0;
  // Thick critical levels: per band whether it lies inside a cluster of levels, per level its cluster, per
  // cluster its value (the most precisely known zero's) and spread.
  std::vector<char> BandIsSliver;
  std::vector<int> LevelCluster;
  std::vector<double> ClusterValue, ClusterSpread;
  // The level sets at the levels, for the critical graph.
  std::vector<Node> Nodes;
  std::vector<Eigen::Vector3d> NodePoints;
  std::vector<Segment> LevelSegments;
  std::vector<char> NodeCritical; // per node: its level-set component contains a zero
};

} // namespace cm
