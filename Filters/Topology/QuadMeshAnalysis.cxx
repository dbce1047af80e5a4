#include "QuadMeshAnalysis.h"

#include "AbelJacobi.h"
#include "MeshValidation.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <queue>

namespace cm
{
namespace
{

constexpr double HalfPi = 1.57079632679489661923;

double AngleAt(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d u = a - p, v = b - p;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

// Sizes, χ, boundary loops, components and genus.
void CountElements(const MeshTopology& topology, const ValidationReport& report, QuadMeshAnalysisResult& result)
{
  result.Vertices = topology.NumberOfUsedVertices();
  result.Edges = topology.NumberOfEdges();
  result.Faces = topology.NumberOfFaces();
  result.EulerCharacteristic = topology.EulerCharacteristic();
  result.BoundaryLoops = static_cast<int>(topology.BoundaryLoops().size());
  result.Components = topology.NumberOfComponents();
  result.Genus = report.Summary.Genus();
  result.Closed = result.BoundaryLoops == 0;
}

// Per vertex: the quads at it (IncidentQuads, `vertexFaces`), its component, whether it is on the boundary and
// there its interior angle θ (the sum of the incident quads' angles). The other per-vertex arrays are sized.
void VertexIncidences(const SurfaceMesh& mesh, const MeshTopology& topology, QuadMeshAnalysisResult& result,
  std::vector<std::vector<int>>& vertexFaces, std::vector<int>& vertexComponent)
{
  const FaceList& faces = mesh.Faces;
  const int nv = mesh.NumberOfPoints();
  result.Valence.assign(nv, 0);
  result.IncidentQuads.assign(nv, 0);
  result.OnBoundary.assign(nv, 0);
  result.Curvature.assign(nv, 0.0);
  result.Index.assign(nv, 0);
  result.CornerType.assign(nv, -1);
  result.CornerAngle.assign(nv, 0.0);
  vertexFaces.assign(nv, {});
  vertexComponent.assign(nv, -1);
  for (int f = 0; f < faces.Size(); ++f)
  {
    for (int c = 0; c < 4; ++c)
    {
      const int v = faces.Vertex(f, c);
      ++result.IncidentQuads[v];
      vertexFaces[v].push_back(f);
      vertexComponent[v] = topology.FaceComponent(f);
    }
  }
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    if (topology.IsBoundaryEdge(e))
    {
      result.OnBoundary[topology.EdgeVertices(e)[0]] = 1;
      result.OnBoundary[topology.EdgeVertices(e)[1]] = 1;
    }
  }
  for (int f = 0; f < faces.Size(); ++f)
  {
    for (int c = 0; c < 4; ++c)
    {
      const int v = faces.Vertex(f, c);
      if (result.OnBoundary[v])
      {
        result.CornerAngle[v] += AngleAt(mesh.Points[v], mesh.Points[faces.Vertex(f, (c + 1) % 4)],
          mesh.Points[faces.Vertex(f, (c + 3) % 4)]);
      }
    }
  }
}

// Valences, curvature, singularity indices and corner types; the Gauss–Bonnet residual, colorability, and per
// component with boundary the IMR 2017 formula (χ and boundary loops per component).
void CurvatureAndBoundaryRegions(const MeshTopology& topology, const FaceList& faces,
  const std::vector<int>& vertexComponent, QuadMeshAnalysisResult& result)
{
  const int nv = static_cast<int>(vertexComponent.size());
  const int nc = topology.NumberOfComponents();
  std::vector<int> compV(nc, 0), compE(nc, 0), compF(nc, 0), compLoops(nc, 0);
  std::vector<BoundaryRegionResult> regions(nc);
  for (int f = 0; f < faces.Size(); ++f)
  {
    ++compF[topology.FaceComponent(f)];
  }
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    ++compE[topology.FaceComponent(topology.GetEdgeSide(e, 0).Face)];
  }
  for (const auto& loop : topology.BoundaryLoops())
  {
    if (!loop.empty())
    {
      ++compLoops[vertexComponent[loop.front()]];
    }
  }

  int gaussBonnet = 0;
  result.Colorable = true;
  for (int v = 0; v < nv; ++v)
  {
    if (!topology.IsVertexUsed(v))
    {
      continue;
    }
    const int k = topology.VertexDegree(v);
    const int q = result.IncidentQuads[v];
    const int comp = vertexComponent[v];
    result.Valence[v] = k;
    ++result.ValenceHistogram[k];
    ++compV[comp];
    if (result.OnBoundary[v])
    {
      const int type = static_cast<int>(std::lround(result.CornerAngle[v] / HalfPi));
      result.CornerType[v] = type;
      result.Curvature[v] = HalfPi * (2 - q);
      result.Index[v] = q - type;
      gaussBonnet += 2 - q;
      regions[comp].Predicted += 2 - type;
      regions[comp].BoundaryIndexSum += q - type;
      regions[comp].Corners += type != 2 ? 1 : 0;
      regions[comp].MismatchedCorners += q != type ? 1 : 0;
    }
    else
    {
      result.Curvature[v] = HalfPi * (4 - k);
      result.Index[v] = k - 4;
      gaussBonnet += 4 - k;
      regions[comp].Found += k - 4;
      result.Colorable = result.Colorable && k % 2 == 0;
    }
  }
  result.GaussBonnetResidual = gaussBonnet - 4 * result.EulerCharacteristic;
  for (int c = 0; c < nc; ++c)
  {
    if (compLoops[c] == 0)
    {
      continue;
    }
    BoundaryRegionResult region = regions[c];
    region.Component = c;
    region.EulerCharacteristic = compV[c] - compE[c] + compF[c];
    region.BoundaryLoops = compLoops[c];
    region.Predicted += -4 * region.EulerCharacteristic;
    result.BoundaryRegions.push_back(region);
  }
}

// Bipartite: BFS 2-colouring of the vertex graph.
void TwoColouring(const MeshTopology& topology, int nv, QuadMeshAnalysisResult& result)
{
  result.Bipartite = true;
  result.VertexColor.assign(nv, -1);
  for (int s = 0; s < nv; ++s)
  {
    if (!topology.IsVertexUsed(s) || result.VertexColor[s] >= 0)
    {
      continue;
    }
    result.VertexColor[s] = 0;
    std::queue<int> queue;
    queue.push(s);
    while (!queue.empty())
    {
      const int u = queue.front();
      queue.pop();
      for (int i = 0; i < topology.VertexDegree(u); ++i)
      {
        const auto& ends = topology.EdgeVertices(topology.VertexEdge(u, i));
        const int w = ends[0] == u ? ends[1] : ends[0];
        if (result.VertexColor[w] < 0)
        {
          result.VertexColor[w] = 1 - result.VertexColor[u];
          queue.push(w);
        }
        else if (result.VertexColor[w] == result.VertexColor[u])
        {
          result.Bipartite = false;
        }
      }
    }
  }
}

} // namespace

bool AnalyzeQuadMesh(const SurfaceMesh& mesh, const QuadAnalysisOptions& options, QuadMeshAnalysisResult& result,
  std::string& error)
{
  result = QuadMeshAnalysisResult();
  ValidationOptions validation;
  validation.Faces = RequiredFaces::Quads;
  validation.RequireClosed = false;
  validation.RequireSingleComponent = false;
  const ValidationReport report = ValidateSurface(mesh, validation);
  if (report.HasErrors() || !report.Topology)
  {
    error = report.ErrorMessage();
    if (error.empty())
    {
      error = "invalid quad mesh";
    }
    return false;
  }
  const MeshTopology& topology = *report.Topology;
  CountElements(topology, report, result);
  std::vector<std::vector<int>> vertexFaces;
  std::vector<int> vertexComponent;
  VertexIncidences(mesh, topology, result, vertexFaces, vertexComponent);
  CurvatureAndBoundaryRegions(topology, mesh.Faces, vertexComponent, result);
  TwoColouring(topology, mesh.NumberOfPoints(), result);
  // Abel–Jacobi residual on the quad-mesh metric (AbelJacobi.cxx).
  ComputeAbelJacobiResidual(mesh, topology, vertexFaces, options, result);
  return true;
}

} // namespace cm
