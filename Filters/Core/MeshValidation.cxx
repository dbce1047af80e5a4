#include "MeshValidation.h"

#include "MeshTopology.h"
#include "NormalizedFrame.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <queue>
#include <sstream>

namespace cm
{

const char* ProblemKindName(ProblemKind kind)
{
  switch (kind)
  {
    case ProblemKind::Empty: return "empty";
    case ProblemKind::NonFiniteCoordinate: return "non_finite_coordinate";
    case ProblemKind::CoordinateTooLarge: return "coordinate_too_large";
    case ProblemKind::VertexIdOutOfRange: return "vertex_id_out_of_range";
    case ProblemKind::RepeatedVertexInFace: return "repeated_vertex_in_face";
    case ProblemKind::WrongFaceType: return "wrong_face_type";
    case ProblemKind::NonManifoldEdge: return "non_manifold_edge";
    case ProblemKind::NonManifoldVertex: return "non_manifold_vertex";
    case ProblemKind::InconsistentOrientation: return "inconsistent_orientation";
    case ProblemKind::NonOrientable: return "non_orientable";
    case ProblemKind::DegenerateFace: return "degenerate_face";
    case ProblemKind::UnusedVertices: return "unused_vertices";
    case ProblemKind::MultipleComponents: return "multiple_components";
    case ProblemKind::OpenSurface: return "open_surface";
  }
  return "unknown";
}

int SurfaceSummary::Genus() const
{
  int g = 0;
  for (int gi : this->ComponentGenus)
  {
    g += gi;
  }
  return g;
}

bool ValidationReport::HasErrors() const
{
  return std::any_of(
    this->Problems.begin(), this->Problems.end(), [](const MeshProblem& p) { return p.IsError; });
}

std::string ValidationReport::ErrorMessage() const
{
  std::string out;
  for (const MeshProblem& p : this->Problems)
  {
    if (p.IsError)
    {
      out += (out.empty() ? "" : "; ") + p.Message;
    }
  }
  return out;
}

const MeshProblem* ValidationReport::Find(ProblemKind kind) const
{
  for (const MeshProblem& p : this->Problems)
  {
    if (p.Kind == kind)
    {
      return &p;
    }
  }
  return nullptr;
}

namespace
{

std::string Plural(int n, const char* one, const char* many)
{
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

void Add(ValidationReport& report, ProblemKind kind, int count, std::string message, std::vector<int> where,
  bool isError = true)
{
  report.Problems.push_back({ kind, isError, count, std::move(message), std::move(where) });
}

// Area of face f in the normalized frame (numbers near 1 at any input scale: no underflow or overflow).
double FaceArea(const SurfaceMesh& mesh, const NormalizedFrame& frame, int f, double& longestEdgeSquared)
{
  const int n = mesh.Faces.Degree(f);
  Eigen::Vector3d vectorArea = Eigen::Vector3d::Zero();
  longestEdgeSquared = 0.0;
  const Eigen::Vector3d p0 = frame.ToNormalized(mesh.Points[mesh.Faces.Vertex(f, 0)]);
  Eigen::Vector3d a = p0;
  for (int c = 0; c < n; ++c)
  {
    const Eigen::Vector3d b = c + 1 < n ? frame.ToNormalized(mesh.Points[mesh.Faces.Vertex(f, c + 1)]) : p0;
    vectorArea += (a - p0).cross(b - p0);
    longestEdgeSquared = std::max(longestEdgeSquared, (b - a).squaredNorm());
    a = b;
  }
  return 0.5 * vectorArea.norm();
}

// Coordinates: finite, and together normalizable (NormalizedFrame: the bounding-box diagonal must not overflow).
// Returns the points whose coordinates are unusable; `frame` is empty when the mesh cannot be normalized.
std::vector<char> CheckCoordinates(
  const SurfaceMesh& mesh, ValidationReport& report, std::optional<NormalizedFrame>& frame)
{
  const int numPoints = mesh.NumberOfPoints();
  std::vector<char> badPoint(static_cast<size_t>(numPoints), 0);
  int count = 0, first = -1;
  for (int v = 0; v < numPoints; ++v)
  {
    if (!mesh.Points[v].allFinite())
    {
      first = count++ == 0 ? v : first;
      badPoint[v] = 1;
    }
  }
  if (count > 0)
  {
    Add(report, ProblemKind::NonFiniteCoordinate, count,
      Plural(count, "point has", "points have") + " NaN or infinite coordinates, first is point " +
        std::to_string(first),
      { first });
  }
  NormalizedFrame normalized;
  std::string error;
  int largest = -1;
  const FrameStatus status = FrameOf(mesh.Points, normalized, error, &largest);
  frame.reset();
  if (status != FrameStatus::TooLarge)
  {
    frame = normalized; // the identity when all points coincide: every face then has zero area
  }
  else
  {
    const Eigen::Vector3d& p = mesh.Points[largest];
    std::ostringstream message;
    message.precision(6);
    message << error << ": the largest is point " << largest << " at (" << p.x() << ", " << p.y() << ", "
            << p.z() << "); scale the mesh down";
    Add(report, ProblemKind::CoordinateTooLarge, 1, message.str(), { largest });
  }
  return badPoint;
}

// Face indices and face types; the topology below needs valid, non-repeating indices. False when connectivity cannot be analysed.
bool CheckFaceIndices(const SurfaceMesh& mesh, const ValidationOptions& options, ValidationReport& report)
{
  const int numPoints = mesh.NumberOfPoints();
  const int numFaces = mesh.NumberOfFaces();
  int outOfRange = 0, firstOut = -1, repeated = 0, firstRepeated = -1, wrongType = 0, firstWrong = -1;
  int firstWrongDegree = 0;
  for (int f = 0; f < numFaces; ++f)
  {
    const int n = mesh.Faces.Degree(f);
    bool bad = false;
    for (int c = 0; c < n; ++c)
    {
      const int v = mesh.Faces.Vertex(f, c);
      if (v < 0 || v >= numPoints)
      {
        bad = true;
      }
    }
    if (bad)
    {
      firstOut = outOfRange++ == 0 ? f : firstOut;
      continue;
    }
    std::vector<int> sorted(mesh.Faces.Begin(f), mesh.Faces.Begin(f) + n);
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end() || n < 3)
    {
      firstRepeated = repeated++ == 0 ? f : firstRepeated;
    }
    const bool typeOk = options.Faces == RequiredFaces::Any ||
      (options.Faces == RequiredFaces::Triangles && n == 3) || (options.Faces == RequiredFaces::Quads && n == 4);
    if (!typeOk)
    {
      if (wrongType++ == 0)
      {
        firstWrong = f;
        firstWrongDegree = n;
      }
    }
  }
  if (outOfRange > 0)
  {
    Add(report, ProblemKind::VertexIdOutOfRange, outOfRange,
      Plural(outOfRange, "face refers", "faces refer") + " to point ids outside 0.." +
        std::to_string(numPoints - 1) + ", first is face " + std::to_string(firstOut),
      { firstOut });
  }
  if (repeated > 0)
  {
    Add(report, ProblemKind::RepeatedVertexInFace, repeated,
      Plural(repeated, "face repeats a vertex", "faces repeat a vertex") +
        " or have fewer than 3 vertices (degenerate), first is face " + std::to_string(firstRepeated),
      { firstRepeated });
  }
  if (wrongType > 0)
  {
    const bool wantTriangles = options.Faces == RequiredFaces::Triangles;
    std::string message = Plural(wrongType, "face is not a ", "faces are not ") +
      (wrongType == 1 ? (wantTriangles ? "triangle" : "quad") : (wantTriangles ? "triangles" : "quads")) +
      ", first is face " + std::to_string(firstWrong) + " with " + std::to_string(firstWrongDegree) +
      " vertices";
    if (wantTriangles)
    {
      message += " (triangulate the input first, e.g. with vtkTriangleFilter)";
    }
    Add(report, ProblemKind::WrongFaceType, wrongType, message, { firstWrong });
  }
  if (outOfRange > 0 || repeated > 0)
  {
    return false; // connectivity cannot be analysed
  }
  return true;
}

// Non-manifold edges (reported) and edges traversed twice in the same direction (counted, and the first one kept
// for the orientation report).
struct EdgeOrientationDefects
{
  int Inconsistent = 0;
  std::vector<int> FirstInconsistent;
};

EdgeOrientationDefects CheckEdges(const MeshTopology& topology, ValidationReport& report)
{
  const int numEdges = topology.NumberOfEdges();
  EdgeOrientationDefects defects;
  int nonManifold = 0;
  std::vector<int> firstNonManifold;
  for (int e = 0; e < numEdges; ++e)
  {
    const int sides = topology.NumberOfEdgeSides(e);
    if (sides > 2)
    {
      if (nonManifold++ == 0)
      {
        firstNonManifold = { topology.EdgeVertices(e)[0], topology.EdgeVertices(e)[1] };
      }
    }
    else if (sides == 2 && topology.GetEdgeSide(e, 0).Forward == topology.GetEdgeSide(e, 1).Forward)
    {
      if (defects.Inconsistent++ == 0)
      {
        defects.FirstInconsistent = { topology.EdgeVertices(e)[0], topology.EdgeVertices(e)[1] };
      }
    }
  }
  if (nonManifold > 0)
  {
    Add(report, ProblemKind::NonManifoldEdge, nonManifold,
      Plural(nonManifold, "non-manifold edge", "non-manifold edges") + " (shared by more than two faces), first at vertices " +
        std::to_string(firstNonManifold[0]) + "-" + std::to_string(firstNonManifold[1]),
      firstNonManifold);
  }

  return defects;
}

// Vertex fans: corners around a vertex are connected through the manifold edges they share.
void CheckVertexFans(const SurfaceMesh& mesh, const MeshTopology& topology, ValidationReport& report)
{
  const int numPoints = mesh.NumberOfPoints();
  const int numEdges = topology.NumberOfEdges();
  const int numCorners = static_cast<int>(mesh.Faces.Indices.size());
  UnionFind fans(numCorners);
  for (int e = 0; e < numEdges; ++e)
  {
    if (topology.NumberOfEdgeSides(e) != 2)
    {
      continue;
    }
    const EdgeSide& s0 = topology.GetEdgeSide(e, 0);
    const EdgeSide& s1 = topology.GetEdgeSide(e, 1);
    for (int endpoint : topology.EdgeVertices(e))
    {
      auto cornerAt = [&](const EdgeSide& s) {
        const int n = mesh.Faces.Degree(s.Face);
        const int c0 = s.Corner, c1 = (s.Corner + 1) % n;
        return mesh.Faces.Offsets[s.Face] + (mesh.Faces.Vertex(s.Face, c0) == endpoint ? c0 : c1);
      };
      fans.Union(cornerAt(s0), cornerAt(s1));
    }
  }
  std::vector<int> fanRoot(numPoints, -1);
  std::vector<char> pinched(numPoints, 0);
  for (int corner = 0; corner < numCorners; ++corner)
  {
    const int v = mesh.Faces.Indices[corner];
    const int root = fans.Find(corner);
    if (fanRoot[v] < 0)
    {
      fanRoot[v] = root;
    }
    else if (fanRoot[v] != root)
    {
      pinched[v] = 1;
    }
  }
  // A vertex on a non-manifold edge is reported through that edge already.
  std::vector<char> onBadEdge(numPoints, 0);
  for (int e = 0; e < numEdges; ++e)
  {
    if (topology.NumberOfEdgeSides(e) > 2)
    {
      onBadEdge[topology.EdgeVertices(e)[0]] = onBadEdge[topology.EdgeVertices(e)[1]] = 1;
    }
  }
  int count = 0, first = -1;
  for (int v = 0; v < numPoints; ++v)
  {
    if (pinched[v] && !onBadEdge[v])
    {
      first = count++ == 0 ? v : first;
    }
  }
  if (count > 0)
  {
    Add(report, ProblemKind::NonManifoldVertex, count,
      Plural(count, "non-manifold vertex", "non-manifold vertices") +
        " (faces around it form more than one fan), first is vertex " + std::to_string(first),
      { first });
  }
}

// Orientation: propagate a flip flag across manifold edges; a contradiction means non-orientable.
void CheckOrientation(const SurfaceMesh& mesh, const MeshTopology& topology, const EdgeOrientationDefects& defects,
  ValidationReport& report)
{
  const int numFaces = mesh.NumberOfFaces();
  const int inconsistent = defects.Inconsistent;
  const std::vector<int>& firstInconsistent = defects.FirstInconsistent;
  std::vector<int> flip(numFaces, -1);
  bool orientable = true;
  std::vector<int> conflictEdge;
  int flippedFaces = 0, firstFlipped = -1;
  for (int seed = 0; seed < numFaces; ++seed)
  {
    if (flip[seed] >= 0)
    {
      continue;
    }
    std::vector<int> component;
    std::queue<int> queue;
    flip[seed] = 0;
    queue.push(seed);
    while (!queue.empty())
    {
      const int f = queue.front();
      queue.pop();
      component.push_back(f);
      for (int c = 0; c < mesh.Faces.Degree(f); ++c)
      {
        const int e = topology.FaceEdge(f, c);
        if (topology.NumberOfEdgeSides(e) != 2)
        {
          continue;
        }
        const EdgeSide& s0 = topology.GetEdgeSide(e, 0);
        const EdgeSide& s1 = topology.GetEdgeSide(e, 1);
        const EdgeSide& mine = s0.Face == f ? s0 : s1;
        const EdgeSide& other = s0.Face == f ? s1 : s0;
        const int want = flip[f] ^ (mine.Forward == other.Forward ? 1 : 0);
        if (flip[other.Face] < 0)
        {
          flip[other.Face] = want;
          queue.push(other.Face);
        }
        else if (flip[other.Face] != want && orientable)
        {
          orientable = false;
          conflictEdge = { topology.EdgeVertices(e)[0], topology.EdgeVertices(e)[1] };
        }
      }
    }
    int flipped = 0, firstInComponent = -1;
    for (int f : component)
    {
      if (flip[f] == 1)
      {
        firstInComponent = flipped++ == 0 ? f : firstInComponent;
      }
    }
    // Report the minority orientation of each component as the flipped faces.
    if (2 * flipped > static_cast<int>(component.size()))
    {
      flipped = static_cast<int>(component.size()) - flipped;
      firstInComponent = -1;
      for (int f : component)
      {
        if (flip[f] == 0)
        {
          firstInComponent = f;
          break;
        }
      }
    }
    if (flipped > 0 && firstFlipped < 0)
    {
      firstFlipped = firstInComponent;
    }
    flippedFaces += flipped;
  }
  if (!orientable)
  {
    Add(report, ProblemKind::NonOrientable, 1,
      "surface is non-orientable (like a Moebius strip): no consistent face orientation exists; the "
      "contradiction closes at edge " +
        std::to_string(conflictEdge[0]) + "-" + std::to_string(conflictEdge[1]),
      conflictEdge);
  }
  else
  {
    Add(report, ProblemKind::InconsistentOrientation, inconsistent,
      "inconsistent face orientation: " + Plural(flippedFaces, "face is", "faces are") +
        " flipped against their neighbours, first is face " + std::to_string(firstFlipped) + " (" +
        Plural(inconsistent, "edge", "edges") + " traversed twice in the same direction, first at vertices " +
        std::to_string(firstInconsistent[0]) + "-" + std::to_string(firstInconsistent[1]) +
        "); reorient with vtkPolyDataNormals (ConsistencyOn)",
      { firstFlipped });
  }
}

// Degenerate faces.
void CheckDegenerateFaces(const SurfaceMesh& mesh, const ValidationOptions& options,
  const std::vector<char>& badPoint, const NormalizedFrame& frame, ValidationReport& report)
{
  const int numFaces = mesh.NumberOfFaces();
  int count = 0, first = -1;
  for (int f = 0; f < numFaces; ++f)
  {
    // Areas of faces at non-finite points mean nothing (reported above).
    const int* corners = mesh.Faces.Begin(f);
    if (std::any_of(corners, corners + mesh.Faces.Degree(f), [&](int v) { return badPoint[v] != 0; }))
    {
      continue;
    }
    double longest2 = 0.0;
    const double area = FaceArea(mesh, frame, f, longest2);
    if (!(area > options.DegenerateAreaRatio * longest2) || longest2 == 0.0)
    {
      first = count++ == 0 ? f : first;
    }
  }
  if (count > 0)
  {
    Add(report, ProblemKind::DegenerateFace, count,
      Plural(count, "face has", "faces have") + " zero area (collinear or coincident vertices), first is face " +
        std::to_string(first),
      { first });
  }
}

// Unused vertices: a warning; they are ignored.
void ReportUnusedVertices(const MeshTopology& topology, int numPoints, ValidationReport& report)
{
  const int unused = numPoints - topology.NumberOfUsedVertices();
  if (unused > 0)
  {
    int first = -1;
    for (int v = 0; v < numPoints && first < 0; ++v)
    {
      first = topology.IsVertexUsed(v) ? -1 : v;
    }
    Add(report, ProblemKind::UnusedVertices, unused,
      Plural(unused, "point is", "points are") + " not used by any face and will be ignored, first is point " +
        std::to_string(first),
      { first }, false);
  }
}

// Components and boundary loops (errors only when the options require one closed component).
void ReportComponentsAndBoundary(const MeshTopology& topology, const ValidationOptions& options, ValidationReport& report)
{
  const int components = topology.NumberOfComponents();
  if (components > 1)
  {
    Add(report, ProblemKind::MultipleComponents, components,
      "surface has " + std::to_string(components) +
        " connected components (faces joined through edges); this filter needs exactly one (split it with vtkPolyDataConnectivityFilter)",
      {}, options.RequireSingleComponent);
  }

  const int loops = static_cast<int>(topology.BoundaryLoops().size());
  if (loops > 0)
  {
    int boundaryEdges = 0;
    for (const auto& loop : topology.BoundaryLoops())
    {
      boundaryEdges += static_cast<int>(loop.size());
    }
    const int v0 = topology.BoundaryLoops()[0][0];
    const int v1 = topology.BoundaryLoops()[0].size() > 1 ? topology.BoundaryLoops()[0][1] : v0;
    Add(report, ProblemKind::OpenSurface, loops,
      "surface is open: " + Plural(loops, "boundary loop", "boundary loops") + " (" +
        Plural(boundaryEdges, "boundary edge", "boundary edges") + "), first at vertices " + std::to_string(v0) +
        "-" + std::to_string(v1) + (options.RequireClosed ? "; this filter needs a closed surface" : ""),
      { v0, v1 }, options.RequireClosed);
  }

}

// The summary, with per-component genus.
void Summarize(const SurfaceMesh& mesh, const MeshTopology& topology, ValidationReport& report)
{
  const int numPoints = mesh.NumberOfPoints();
  const int numFaces = mesh.NumberOfFaces();
  const int numEdges = topology.NumberOfEdges();
  const int loops = static_cast<int>(topology.BoundaryLoops().size());
  const int components = topology.NumberOfComponents();
  SurfaceSummary& s = report.Summary;
  s.Vertices = topology.NumberOfUsedVertices();
  s.Edges = numEdges;
  s.Faces = numFaces;
  s.BoundaryLoops = loops;
  s.Components = components;
  s.EulerCharacteristic = topology.EulerCharacteristic();
  std::vector<int> chi(components, 0), loopsPer(components, 0);
  std::vector<int> vertexComponent(numPoints, -1);
  for (int f = 0; f < numFaces; ++f)
  {
    const int c = topology.FaceComponent(f);
    chi[c] += 1;
    for (int k = 0; k < mesh.Faces.Degree(f); ++k)
    {
      vertexComponent[mesh.Faces.Vertex(f, k)] = c;
    }
  }
  for (int v = 0; v < numPoints; ++v)
  {
    if (vertexComponent[v] >= 0)
    {
      chi[vertexComponent[v]] += 1;
    }
  }
  for (int e = 0; e < numEdges; ++e)
  {
    chi[topology.FaceComponent(topology.GetEdgeSide(e, 0).Face)] -= 1;
  }
  for (const auto& loop : topology.BoundaryLoops())
  {
    loopsPer[vertexComponent[loop[0]]] += 1;
  }
  for (int c = 0; c < components; ++c)
  {
    s.ComponentGenus.push_back((2 - chi[c] - loopsPer[c]) / 2);
    s.ComponentBoundaryLoops.push_back(loopsPer[c]);
  }
}

} // namespace

ValidationReport ValidateSurface(const SurfaceMesh& mesh, const ValidationOptions& options)
{
  ValidationReport report;
  const int numPoints = mesh.NumberOfPoints();
  const int numFaces = mesh.NumberOfFaces();
  if (numPoints == 0 || numFaces == 0)
  {
    Add(report, ProblemKind::Empty, 1,
      "input is empty (" + Plural(numPoints, "point", "points") + ", " + Plural(numFaces, "face", "faces") + ")",
      {});
    return report;
  }
  std::optional<NormalizedFrame> frame;
  const std::vector<char> badPoint = CheckCoordinates(mesh, report, frame);
  if (!CheckFaceIndices(mesh, options, report))
  {
    return report;
  }
  auto sharedTopology = std::make_shared<const MeshTopology>(numPoints, mesh.Faces);
  report.Topology = sharedTopology;
  const MeshTopology& topology = *sharedTopology;
  const EdgeOrientationDefects defects = CheckEdges(topology, report);
  CheckVertexFans(mesh, topology, report);
  if (defects.Inconsistent > 0)
  {
    CheckOrientation(mesh, topology, defects, report);
  }
  if (frame)
  {
    CheckDegenerateFaces(mesh, options, badPoint, *frame, report); // else no area means anything
  }
  ReportUnusedVertices(topology, numPoints, report);
  ReportComponentsAndBoundary(topology, options, report);
  Summarize(mesh, topology, report);
  return report;
}

} // namespace cm
