#include "DoubleCover.h"

#include <map>

namespace cm
{

namespace
{

// An interior edge with both ends on the boundary (a chord) would be shared by four faces of the double (its
// mirror is itself): it is split at its midpoint, which is an interior vertex. Returns the refined first sheet with
// per face its input face and per vertex its input vertex (−1 for a midpoint).
SurfaceMesh SplitChords(const SurfaceMesh& mesh, const MeshTopology& topology, const std::vector<char>& onBoundary,
  std::vector<int>& inputFace, std::vector<int>& inputVertex)
{
  SurfaceMesh refined;
  refined.Points = mesh.Points;
  inputVertex.resize(mesh.NumberOfPoints());
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    inputVertex[v] = v;
  }
  std::map<int, int> midpoint; // chord edge → its midpoint vertex
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    const auto& ends = topology.EdgeVertices(e);
    if (onBoundary[ends[0]] && onBoundary[ends[1]] && topology.LeftFace(e) >= 0 && topology.RightFace(e) >= 0)
    {
      midpoint[e] = refined.NumberOfPoints();
      refined.Points.push_back(0.5 * (mesh.Points[ends[0]] + mesh.Points[ends[1]]));
      inputVertex.push_back(-1);
    }
  }
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    // Fan the face from its corners and the midpoints of its chords, in order: a triangle with k split edges
    // becomes k + 1 triangles, all in its plane.
    const int* t = mesh.Faces.Begin(f);
    std::vector<int> polygon;
    for (int c = 0; c < 3; ++c)
    {
      polygon.push_back(t[c]);
      const auto it = midpoint.find(topology.FaceEdge(f, c));
      if (it != midpoint.end())
      {
        polygon.push_back(it->second);
      }
    }
    if (polygon.size() == 3)
    {
      refined.Faces.Add({ t[0], t[1], t[2] });
      inputFace.push_back(f);
      continue;
    }
    // Fan from a midpoint: every triangle then has an interior vertex, so no chord is left.
    int apex = 0;
    while (inputVertex[polygon[apex]] >= 0)
    {
      ++apex;
    }
    const int n = static_cast<int>(polygon.size());
    for (int k = 1; k + 1 < n; ++k)
    {
      refined.Faces.Add({ polygon[apex], polygon[(apex + k) % n], polygon[(apex + k + 1) % n] });
      inputFace.push_back(f);
    }
  }
  return refined;
}

} // namespace

DoubleCover BuildDoubleCover(const SurfaceMesh& mesh, const MeshTopology& topology)
{
  DoubleCover result;
  std::vector<char> onBoundary(mesh.NumberOfPoints(), 0);
  for (const auto& loop : topology.BoundaryLoops())
  {
    for (int v : loop)
    {
      onBoundary[v] = 1;
    }
  }
  const SurfaceMesh sheet = SplitChords(mesh, topology, onBoundary, result.InputFace, result.InputVertex);
  const int nv = sheet.NumberOfPoints(), nf = sheet.NumberOfFaces();
  result.Mesh.Points = sheet.Points;
  std::vector<int> mirror(nv);
  std::vector<char> used(nv, 0);
  for (int f = 0; f < nf; ++f)
  {
    const int* t = sheet.Faces.Begin(f);
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
  }
  for (int v = 0; v < nv; ++v)
  {
    const bool boundary = v < mesh.NumberOfPoints() && onBoundary[v];
    mirror[v] = v;
    if (!boundary && used[v])
    {
      mirror[v] = static_cast<int>(result.Mesh.Points.size());
      result.Mesh.Points.push_back(sheet.Points[v]);
      result.InputVertex.push_back(result.InputVertex[v]);
    }
  }
  for (int f = 0; f < nf; ++f)
  {
    const int* t = sheet.Faces.Begin(f);
    result.Mesh.Faces.Add({ t[0], t[1], t[2] });
  }
  for (int f = 0; f < nf; ++f)
  {
    const int* t = sheet.Faces.Begin(f);
    result.Mesh.Faces.Add({ mirror[t[0]], mirror[t[2]], mirror[t[1]] }); // reversed: the mirror's orientation
    result.InputFace.push_back(result.InputFace[f]);
  }
  result.FirstSheetVertices = nv;
  result.FirstSheetFaces = nf;
  return result;
}

} // namespace cm
