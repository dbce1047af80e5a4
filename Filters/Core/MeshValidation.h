// Validation of surface meshes (DESIGN.md §4.1): every problem found is reported with a message a user can act
// on and the elements where it occurs. Pure C++ (no VTK types).
#pragma once

#include "MeshTopology.h"
#include "SurfaceMesh.h"

#include <memory>

#include <string>
#include <vector>

namespace cm
{

enum class ProblemKind
{
  Empty,
  NonFiniteCoordinate,
  CoordinateTooLarge,
  VertexIdOutOfRange,
  RepeatedVertexInFace,
  WrongFaceType,
  NonManifoldEdge,
  NonManifoldVertex,
  InconsistentOrientation,
  NonOrientable,
  DegenerateFace,
  UnusedVertices,
  MultipleComponents,
  OpenSurface,
};

/// Geometry is checked in the normalized frame (NormalizedFrame.h): any scale works; only coordinates whose
/// bounding box a double cannot hold (diagonal above 1.8e308) are CoordinateTooLarge.

/// Short stable name of a problem kind (used in JSON reports), e.g. "non_manifold_edge".
const char* ProblemKindName(ProblemKind kind);

struct MeshProblem
{
  ProblemKind Kind;
  bool IsError = true; // false: a warning (e.g. unused vertices, which are ignored)
  int Count = 0;       // how many elements have the problem
  std::string Message; // e.g. "3 non-manifold edges, first at vertices 17-42"
  std::vector<int> Where; // the first offending element's vertex ids (or face id for face problems)
};

enum class RequiredFaces
{
  Any,
  Triangles,
  Quads,
};

struct ValidationOptions
{
  RequiredFaces Faces = RequiredFaces::Triangles;
  bool RequireClosed = true;
  bool RequireSingleComponent = true;
  /// A face is degenerate when its area is at most this times the square of its longest edge
  /// (0 area, or collinear vertices up to rounding).
  double DegenerateAreaRatio = 1e-12;
};

/// Counts describing a surface; the genus fields are meaningful only when the surface is a manifold and
/// orientable (no structural errors).
struct SurfaceSummary
{
  int Vertices = 0;     // used vertices
  int Edges = 0;
  int Faces = 0;
  int BoundaryLoops = 0;
  int Components = 0;
  int EulerCharacteristic = 0;
  std::vector<int> ComponentGenus;         // per component, (2 - χ_i - b_i) / 2
  std::vector<int> ComponentBoundaryLoops; // per component
  int Genus() const;                       // sum over components
};

struct ValidationReport
{
  std::vector<MeshProblem> Problems;
  SurfaceSummary Summary;
  /// The connectivity built while validating (null when face indices were invalid), for reuse by the caller.
  std::shared_ptr<const MeshTopology> Topology;
  bool HasErrors() const;
  /// The error messages joined with "; " (empty when there are none).
  std::string ErrorMessage() const;
  const MeshProblem* Find(ProblemKind kind) const;
};

ValidationReport ValidateSurface(const SurfaceMesh& mesh, const ValidationOptions& options = {});

} // namespace cm
