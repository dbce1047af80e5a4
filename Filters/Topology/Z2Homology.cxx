#include "Z2Homology.h"

#include "DomainGeometry.h"
#include "MeshTopology.h"

#include <tetgen.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <numeric>
#include <stdexcept>

namespace cm
{

namespace
{

// The surface as TetGen input: used vertices only (renumbered), one triangular facet per triangle, facet marker
// = triangle index + 1.
struct TetGenSurface
{
  std::vector<int> SurfaceVertex; // surface id -> TetGen id (-1 unused)
  std::vector<int> Vertices;      // TetGen id -> surface id
  std::vector<std::array<int, 3>> Triangles; // TetGen ids
  std::vector<int> TriangleFace;
};

TetGenSurface MakeTetGenSurface(const SurfaceMesh& mesh)
{
  TetGenSurface s;
  std::vector<int> triangleFace;
  const std::vector<std::array<int, 3>> triangles = TriangulateFaces(mesh, &s.TriangleFace);
  s.SurfaceVertex.assign(mesh.NumberOfPoints(), -1);
  for (int v : mesh.Faces.Indices)
  {
    s.SurfaceVertex[v] = 0;
  }
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if (s.SurfaceVertex[v] == 0)
    {
      s.SurfaceVertex[v] = static_cast<int>(s.Vertices.size());
      s.Vertices.push_back(v);
    }
  }
  s.Triangles.reserve(triangles.size());
  for (const auto& t : triangles)
  {
    s.Triangles.push_back({ s.SurfaceVertex[t[0]], s.SurfaceVertex[t[1]], s.SurfaceVertex[t[2]] });
  }
  return s;
}

void FillTetGenInput(const SurfaceMesh& mesh, const TetGenSurface& s, tetgenio& in)
{
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(s.Vertices.size());
  in.pointlist = new REAL[3 * s.Vertices.size()];
  for (size_t i = 0; i < s.Vertices.size(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      in.pointlist[3 * i + k] = mesh.Points[s.Vertices[i]][k];
    }
  }
  const int numFacets = static_cast<int>(s.Triangles.size());
  in.numberoffacets = numFacets;
  in.facetlist = new tetgenio::facet[numFacets];
  in.facetmarkerlist = new int[numFacets];
  for (int f = 0; f < numFacets; ++f)
  {
    tetgenio::facet& facet = in.facetlist[f];
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    facet.numberofholes = 0;
    facet.holelist = nullptr;
    facet.polygonlist[0].numberofvertices = 3;
    facet.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k)
    {
      facet.polygonlist[0].vertexlist[k] = s.Triangles[f][k];
    }
    in.facetmarkerlist[f] = f + 1;
  }
}

std::string TetGenErrorMessage(int code)
{
  switch (code)
  {
    case 1: return "TetGen ran out of memory";
    case 2: return "TetGen reported an internal error";
    case 3: return "TetGen found a self-intersection of the surface";
    case 4: return "TetGen found a very small input feature (nearly coincident vertices or nearly degenerate quads)";
    case 5: return "TetGen found two very close input faces";
    case 10: return "TetGen found an input error";
    default: return "TetGen failed with code " + std::to_string(code);
  }
}

void RunTetGen(const std::string& switches, tetgenio& in, tetgenio& out)
{
  std::vector<char> buffer(switches.begin(), switches.end());
  buffer.push_back('\0');
  try
  {
    tetrahedralize(buffer.data(), &in, &out);
  }
  catch (int code)
  {
    throw HexInputError(TetGenErrorMessage(code) + " (switches '" + switches + "')");
  }
}

std::array<int, 3> Sorted(std::array<int, 3> t)
{
  std::sort(t.begin(), t.end());
  return t;
}

} // namespace

std::vector<int> SelfIntersectingFaces(const SurfaceMesh& mesh)
{
  const TetGenSurface s = MakeTetGenSurface(mesh);
  tetgenio in, out;
  FillTetGenInput(mesh, s, in);
  RunTetGen("pdQ", in, out);
  std::vector<int> faces;
  for (int i = 0; i < out.numberoftrifaces; ++i)
  {
    const int marker = out.trifacemarkerlist ? out.trifacemarkerlist[i] : 0;
    if (marker >= 1 && marker <= static_cast<int>(s.TriangleFace.size()))
    {
      faces.push_back(s.TriangleFace[marker - 1]);
    }
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  if (faces.empty() && out.numberoftrifaces > 0)
  {
    throw std::runtime_error("TetGen reported " + std::to_string(out.numberoftrifaces) +
      " self-intersecting triangles without facet markers");
  }
  return faces;
}

TetrahedralMesh TetrahedralizeDomain(const SurfaceMesh& mesh, const std::string& switches)
{
  const TetGenSurface s = MakeTetGenSurface(mesh);
  tetgenio in, out;
  FillTetGenInput(mesh, s, in);
  RunTetGen(switches, in, out);
  const int numSurfacePoints = static_cast<int>(s.Vertices.size());
  if (out.numberofpoints < numSurfacePoints || out.numberoftetrahedra == 0 || out.numberofcorners < 4)
  {
    throw std::runtime_error("TetGen returned " + std::to_string(out.numberoftetrahedra) +
      " tetrahedra on " + std::to_string(out.numberofpoints) + " points for a surface with " +
      std::to_string(numSurfacePoints) + " vertices (switches '" + switches + "')");
  }
  TetrahedralMesh result;
  result.SurfaceVertex = s.SurfaceVertex;
  result.Points.resize(out.numberofpoints);
  for (int i = 0; i < out.numberofpoints; ++i)
  {
    result.Points[i] = Eigen::Vector3d(out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]);
    if (i < numSurfacePoints && result.Points[i] != mesh.Points[s.Vertices[i]])
    {
      throw std::runtime_error("TetGen moved surface vertex " + std::to_string(s.Vertices[i]));
    }
  }
  const int numTets = out.numberoftetrahedra;
  std::vector<std::array<int, 4>> tets(numTets);
  for (int t = 0; t < numTets; ++t)
  {
    for (int k = 0; k < 4; ++k)
    {
      tets[t][k] = out.tetrahedronlist[t * out.numberofcorners + k];
    }
  }

  // Faces of all tetrahedra, to flood regions across faces that are not surface triangles.
  struct FaceRecord
  {
    std::array<int, 3> Key;
    int Tet;
  };
  std::vector<FaceRecord> faces;
  faces.reserve(4 * static_cast<size_t>(numTets));
  for (int t = 0; t < numTets; ++t)
  {
    const auto& q = tets[t];
    faces.push_back({ Sorted({ q[1], q[2], q[3] }), t });
    faces.push_back({ Sorted({ q[0], q[2], q[3] }), t });
    faces.push_back({ Sorted({ q[0], q[1], q[3] }), t });
    faces.push_back({ Sorted({ q[0], q[1], q[2] }), t });
  }
  std::sort(faces.begin(), faces.end(),
    [](const FaceRecord& a, const FaceRecord& b) { return a.Key != b.Key ? a.Key < b.Key : a.Tet < b.Tet; });
  std::vector<std::array<int, 3>> surfaceKeys;
  surfaceKeys.reserve(s.Triangles.size());
  for (const auto& t : s.Triangles)
  {
    surfaceKeys.push_back(Sorted(t));
  }
  std::sort(surfaceKeys.begin(), surfaceKeys.end());
  UnionFind regions(numTets);
  std::vector<char> surfaceFound(surfaceKeys.size(), 0);
  for (size_t i = 0; i < faces.size();)
  {
    size_t j = i + 1;
    while (j < faces.size() && faces[j].Key == faces[i].Key)
    {
      ++j;
    }
    const auto it = std::lower_bound(surfaceKeys.begin(), surfaceKeys.end(), faces[i].Key);
    const bool onSurface = it != surfaceKeys.end() && *it == faces[i].Key;
    if (onSurface)
    {
      surfaceFound[it - surfaceKeys.begin()] = 1;
    }
    else if (j - i == 2)
    {
      regions.Union(faces[i].Tet, faces[i + 1].Tet);
    }
    i = j;
  }
  for (size_t k = 0; k < surfaceKeys.size(); ++k)
  {
    if (!surfaceFound[k])
    {
      throw std::runtime_error("TetGen did not keep the surface triangle " + std::to_string(surfaceKeys[k][0]) +
        "-" + std::to_string(surfaceKeys[k][1]) + "-" + std::to_string(surfaceKeys[k][2]) + " (switches '" +
        switches + "' must preserve the boundary, e.g. pYQ)");
    }
  }
  // One winding number per region, at the centroid of its first tetrahedron.
  std::vector<std::array<int, 3>> surfaceTriangles;
  for (const auto& t : s.Triangles)
  {
    surfaceTriangles.push_back(t);
  }
  std::map<int, bool> inside;
  for (int t = 0; t < numTets; ++t)
  {
    const int root = regions.Find(t);
    auto it = inside.find(root);
    if (it == inside.end())
    {
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (int v : tets[t])
      {
        centroid += result.Points[v] / 4.0;
      }
      const double w = WindingNumber(result.Points, surfaceTriangles, centroid);
      const double rounded = std::round(w);
      if (std::abs(w - rounded) > 1e-3 || (rounded != 0.0 && rounded != 1.0))
      {
        throw HexInputError("a region bounded by the surface has winding number " + std::to_string(w) +
          " (not 0 or 1): the surface intersects itself or is not consistently oriented");
      }
      it = inside.emplace(root, rounded == 1.0).first;
    }
    if (it->second)
    {
      result.Tetrahedra.push_back(tets[t]);
    }
    else
    {
      ++result.DiscardedTetrahedra;
    }
  }
  result.Regions = static_cast<int>(inside.size());
  return result;
}

Z2DomainHomology::Z2DomainHomology(const TetrahedralMesh& mesh)
{
  const int numPoints = static_cast<int>(mesh.Points.size());
  const int numTets = static_cast<int>(mesh.Tetrahedra.size());

  // Triangles of the complex and their tetrahedra.
  std::vector<std::pair<std::array<int, 3>, int>> faceRecords;
  faceRecords.reserve(4 * static_cast<size_t>(numTets));
  for (int t = 0; t < numTets; ++t)
  {
    const auto& q = mesh.Tetrahedra[t];
    faceRecords.push_back({ Sorted({ q[1], q[2], q[3] }), t });
    faceRecords.push_back({ Sorted({ q[0], q[2], q[3] }), t });
    faceRecords.push_back({ Sorted({ q[0], q[1], q[3] }), t });
    faceRecords.push_back({ Sorted({ q[0], q[1], q[2] }), t });
  }
  std::sort(faceRecords.begin(), faceRecords.end());
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::array<int, 2>> triangleTets; // up to two, -1 when absent
  std::vector<std::array<int, 4>> tetTriangles(numTets);
  std::vector<int> tetFill(numTets, 0);
  for (size_t i = 0; i < faceRecords.size();)
  {
    size_t j = i;
    const int id = static_cast<int>(triangles.size());
    triangles.push_back(faceRecords[i].first);
    std::array<int, 2> owners{ -1, -1 };
    int count = 0;
    while (j < faceRecords.size() && faceRecords[j].first == faceRecords[i].first)
    {
      if (count < 2)
      {
        owners[count] = faceRecords[j].second;
      }
      ++count;
      const int t = faceRecords[j].second;
      tetTriangles[t][tetFill[t]++] = id;
      ++j;
    }
    if (count > 2)
    {
      throw std::runtime_error("a triangle of the tetrahedral mesh is shared by " + std::to_string(count) +
        " tetrahedra");
    }
    triangleTets.push_back(owners);
    i = j;
  }
  faceRecords.clear();
  faceRecords.shrink_to_fit();
  const int numTriangles = static_cast<int>(triangles.size());
  this->NumTriangles = numTriangles;

  // Edges of the complex (from the triangles; isolated points do not matter for H1).
  std::vector<std::array<int, 2>> edgeKeys;
  edgeKeys.reserve(3 * static_cast<size_t>(numTriangles));
  for (const auto& t : triangles)
  {
    edgeKeys.push_back({ t[0], t[1] });
    edgeKeys.push_back({ t[0], t[2] });
    edgeKeys.push_back({ t[1], t[2] });
  }
  std::sort(edgeKeys.begin(), edgeKeys.end());
  edgeKeys.erase(std::unique(edgeKeys.begin(), edgeKeys.end()), edgeKeys.end());
  this->Edges = edgeKeys;
  const int numEdges = static_cast<int>(this->Edges.size());
  this->VertexEdgeOffsets.assign(numPoints + 1, 0);
  for (const auto& e : this->Edges)
  {
    ++this->VertexEdgeOffsets[e[0] + 1];
    ++this->VertexEdgeOffsets[e[1] + 1];
  }
  for (int v = 0; v < numPoints; ++v)
  {
    this->VertexEdgeOffsets[v + 1] += this->VertexEdgeOffsets[v];
  }
  this->VertexEdges.resize(this->VertexEdgeOffsets[numPoints]);
  {
    std::vector<int> fill(this->VertexEdgeOffsets.begin(), this->VertexEdgeOffsets.end() - 1);
    for (int e = 0; e < numEdges; ++e)
    {
      this->VertexEdges[fill[this->Edges[e][0]]++] = e;
      this->VertexEdges[fill[this->Edges[e][1]]++] = e;
    }
  }
  std::vector<std::array<int, 3>> triangleEdges(numTriangles);
  for (int f = 0; f < numTriangles; ++f)
  {
    const auto& t = triangles[f];
    triangleEdges[f] = { this->EdgeId(t[0], t[1]), this->EdgeId(t[0], t[2]), this->EdgeId(t[1], t[2]) };
  }

  // Collapse tetrahedra through free triangles (triangles of exactly one remaining tetrahedron).
  std::vector<char> tetAlive(numTets, 1), triangleAlive(numTriangles, 1);
  std::vector<int> triangleCount(numTriangles, 0);
  for (int f = 0; f < numTriangles; ++f)
  {
    triangleCount[f] = (triangleTets[f][0] >= 0) + (triangleTets[f][1] >= 0);
  }
  std::deque<int> queue;
  for (int f = 0; f < numTriangles; ++f)
  {
    if (triangleCount[f] == 1)
    {
      queue.push_back(f);
    }
  }
  while (!queue.empty())
  {
    const int f = queue.front();
    queue.pop_front();
    if (!triangleAlive[f] || triangleCount[f] != 1)
    {
      continue;
    }
    int t = triangleTets[f][0];
    if (t < 0 || !tetAlive[t])
    {
      t = triangleTets[f][1];
    }
    tetAlive[t] = 0;
    triangleAlive[f] = 0;
    for (int g : tetTriangles[t])
    {
      if (g != f && --triangleCount[g] == 1)
      {
        queue.push_back(g);
      }
    }
  }
  // The 2-skeleton is all that matters for H1: collapse triangles through free edges.
  std::vector<int> edgeTriangleOffsets(numEdges + 1, 0), edgeTriangles;
  for (int f = 0; f < numTriangles; ++f)
  {
    for (int e : triangleEdges[f])
    {
      ++edgeTriangleOffsets[e + 1];
    }
  }
  for (int e = 0; e < numEdges; ++e)
  {
    edgeTriangleOffsets[e + 1] += edgeTriangleOffsets[e];
  }
  edgeTriangles.resize(edgeTriangleOffsets[numEdges]);
  {
    std::vector<int> fill(edgeTriangleOffsets.begin(), edgeTriangleOffsets.end() - 1);
    for (int f = 0; f < numTriangles; ++f)
    {
      for (int e : triangleEdges[f])
      {
        edgeTriangles[fill[e]++] = f;
      }
    }
  }
  std::vector<int> edgeCount(numEdges, 0);
  for (int f = 0; f < numTriangles; ++f)
  {
    if (triangleAlive[f])
    {
      for (int e : triangleEdges[f])
      {
        ++edgeCount[e];
      }
    }
  }
  std::vector<char> edgeAlive(numEdges, 1);
  for (int e = 0; e < numEdges; ++e)
  {
    if (edgeCount[e] == 1)
    {
      queue.push_back(e);
    }
  }
  while (!queue.empty())
  {
    const int e = queue.front();
    queue.pop_front();
    if (!edgeAlive[e] || edgeCount[e] != 1)
    {
      continue;
    }
    int f = -1;
    for (int i = edgeTriangleOffsets[e]; i < edgeTriangleOffsets[e + 1]; ++i)
    {
      if (triangleAlive[edgeTriangles[i]])
      {
        f = edgeTriangles[i];
        break;
      }
    }
    triangleAlive[f] = 0;
    edgeAlive[e] = 0;
    std::array<int, 3> record{ e, -1, -1 };
    int k = 1;
    for (int g : triangleEdges[f])
    {
      if (g != e)
      {
        record[k++] = g;
        if (--edgeCount[g] == 1)
        {
          queue.push_back(g);
        }
      }
    }
    this->Collapses.push_back(record);
  }

  // Spanning forest of the surviving graph; the surviving non-tree edges generate H1 of the graph.
  std::vector<char> reached(numPoints, 0);
  std::vector<char> inTree(numEdges, 0);
  for (int root = 0; root < numPoints; ++root)
  {
    if (reached[root])
    {
      continue;
    }
    reached[root] = 1;
    std::deque<int> bfs{ root };
    while (!bfs.empty())
    {
      const int v = bfs.front();
      bfs.pop_front();
      for (int i = this->VertexEdgeOffsets[v]; i < this->VertexEdgeOffsets[v + 1]; ++i)
      {
        const int e = this->VertexEdges[i];
        if (!edgeAlive[e])
        {
          continue;
        }
        const int w = this->Edges[e][0] == v ? this->Edges[e][1] : this->Edges[e][0];
        if (!reached[w])
        {
          reached[w] = 1;
          inTree[e] = 1;
          bfs.push_back(w);
        }
      }
    }
  }
  this->NonTreeIndex.assign(numEdges, -1);
  int numNonTree = 0;
  for (int e = 0; e < numEdges; ++e)
  {
    if (edgeAlive[e] && !inTree[e])
    {
      this->NonTreeIndex[e] = numNonTree++;
    }
  }
  // Relations: boundaries of the surviving triangles, reduced to distinct pivots (largest entry).
  this->PivotRelation.assign(numNonTree, -1);
  for (int f = 0; f < numTriangles; ++f)
  {
    if (!triangleAlive[f])
    {
      continue;
    }
    ++this->NumRemainingTriangles;
    SparseZ2 row;
    for (int e : triangleEdges[f])
    {
      if (this->NonTreeIndex[e] >= 0)
      {
        row.push_back(this->NonTreeIndex[e]);
      }
    }
    std::sort(row.begin(), row.end());
    while (!row.empty() && this->PivotRelation[row.back()] >= 0)
    {
      AddInto(row, this->Relations[this->PivotRelation[row.back()]]);
    }
    if (!row.empty())
    {
      this->PivotRelation[row.back()] = static_cast<int>(this->Relations.size());
      this->Relations.push_back(std::move(row));
    }
  }
  this->Betti1 = numNonTree - static_cast<int>(this->Relations.size());
}

void Z2DomainHomology::AddInto(SparseZ2& target, const SparseZ2& source)
{
  SparseZ2 sum;
  sum.reserve(target.size() + source.size());
  std::set_symmetric_difference(target.begin(), target.end(), source.begin(), source.end(), std::back_inserter(sum));
  target.swap(sum);
}

int Z2DomainHomology::EdgeId(int a, int b) const
{
  if (a > b)
  {
    std::swap(a, b);
  }
  if (a < 0 || b + 1 >= static_cast<int>(this->VertexEdgeOffsets.size()))
  {
    return -1;
  }
  for (int i = this->VertexEdgeOffsets[a]; i < this->VertexEdgeOffsets[a + 1]; ++i)
  {
    const int e = this->VertexEdges[i];
    if (this->Edges[e][0] == a && this->Edges[e][1] == b)
    {
      return e;
    }
  }
  return -1;
}

Z2DomainHomology::SparseZ2 Z2DomainHomology::Reduced(const std::vector<std::vector<int>>& walks) const
{
  // The cycle as a Z2 edge set, carried through the collapses, then restricted to the non-tree edges and reduced.
  std::map<int, char> chain;
  for (const std::vector<int>& walk : walks)
  {
    const size_t n = walk.size();
    for (size_t i = 0; i < n && n >= 2; ++i)
    {
      const int e = this->EdgeId(walk[i], walk[(i + 1) % n]);
      if (e < 0)
      {
        throw std::invalid_argument("vertices " + std::to_string(walk[i]) + " and " +
          std::to_string(walk[(i + 1) % n]) + " are not joined by an edge of the tetrahedral mesh");
      }
      chain[e] ^= 1;
    }
  }
  std::vector<char> in(this->Edges.size(), 0);
  for (const auto& [e, c] : chain)
  {
    in[e] = c;
  }
  for (const auto& record : this->Collapses)
  {
    if (in[record[0]])
    {
      in[record[0]] = 0;
      in[record[1]] ^= 1;
      in[record[2]] ^= 1;
    }
  }
  SparseZ2 row;
  for (size_t e = 0; e < in.size(); ++e)
  {
    if (in[e] && this->NonTreeIndex[e] >= 0)
    {
      row.push_back(this->NonTreeIndex[e]);
    }
  }
  while (!row.empty() && this->PivotRelation[row.back()] >= 0)
  {
    AddInto(row, this->Relations[this->PivotRelation[row.back()]]);
  }
  return row;
}

bool Z2DomainHomology::Bounds(const std::vector<std::vector<int>>& walks) const
{
  return this->Reduced(walks).empty();
}

IntegerMatrix Z2DomainHomology::BoundingCombinations(
  const std::vector<std::vector<std::vector<int>>>& cycles) const
{
  const int n = static_cast<int>(cycles.size());
  // Tracked elimination of the residues: a residue that reduces to zero gives a bounding combination.
  std::vector<SparseZ2> rows;
  std::vector<std::vector<char>> masks;
  std::map<int, int> pivot; // largest entry -> row
  std::vector<std::vector<char>> kernel;
  for (int k = 0; k < n; ++k)
  {
    SparseZ2 row = this->Reduced(cycles[k]);
    std::vector<char> mask(n, 0);
    mask[k] = 1;
    for (;;)
    {
      while (!row.empty() && this->PivotRelation[row.back()] >= 0)
      {
        AddInto(row, this->Relations[this->PivotRelation[row.back()]]);
      }
      if (row.empty())
      {
        break;
      }
      const auto it = pivot.find(row.back());
      if (it == pivot.end())
      {
        break;
      }
      AddInto(row, rows[it->second]);
      for (int j = 0; j < n; ++j)
      {
        mask[j] ^= masks[it->second][j];
      }
    }
    if (row.empty())
    {
      kernel.push_back(mask);
    }
    else
    {
      pivot[row.back()] = static_cast<int>(rows.size());
      rows.push_back(std::move(row));
      masks.push_back(mask);
    }
  }
  IntegerMatrix result(kernel.size(), n);
  for (size_t i = 0; i < kernel.size(); ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      result(i, j) = kernel[i][j];
    }
  }
  return result;
}

} // namespace cm
