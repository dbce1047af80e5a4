#include "Tetrahedralization.h"

#include "DomainGeometry.h"

#include <tetgen.h>

#include <algorithm>
#include <map>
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

} // namespace cm
