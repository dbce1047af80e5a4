#include "StarRefinement.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace cm
{

std::vector<RefinedFace> InitialFaces(
  const MeshTopology& topology, const Eigen::VectorXd& du, const Eigen::VectorXd& dv)
{
  const FaceList& faceList = topology.GetFaces();
  std::vector<RefinedFace> faces(topology.NumberOfFaces());
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    RefinedFace& face = faces[f];
    face.Chart[0].setZero();
    for (int c = 0; c < 3; ++c)
    {
      face.V[c] = faceList.Vertex(f, c);
      if (c < 2)
      {
        const int e = topology.FaceEdge(f, c);
        face.Chart[c + 1] = face.Chart[c] + topology.FaceEdgeSign(f, c) * Eigen::Vector2d(du[e], dv[e]);
      }
    }
    face.Bary = Eigen::Matrix3d::Identity();
    face.Parent = f;
  }
  return faces;
}

bool WidestStarEdge(const std::vector<Eigen::Vector3d>& points, const std::vector<RefinedFace>& faces, int z,
  double maxAngle, int& widest, int& corner)
{
  auto angleAt = [&](const RefinedFace& face, int c) {
    const Eigen::Vector3d a = points[face.V[(c + 1) % 3]] - points[face.V[c]];
    const Eigen::Vector3d b = points[face.V[(c + 2) % 3]] - points[face.V[c]];
    return std::atan2(a.cross(b).norm(), a.dot(b));
  };
  // Tangent plane at z (area-weighted normal of its faces) and the star of its one-ring.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  std::vector<char> ringOne(points.size(), 0);
  for (const RefinedFace& face : faces)
  {
    if (face.V[0] == z || face.V[1] == z || face.V[2] == z)
    {
      normal += (points[face.V[1]] - points[face.V[0]]).cross(points[face.V[2]] - points[face.V[0]]);
      for (int v : face.V)
      {
        ringOne[v] = 1;
      }
    }
  }
  if (!(normal.norm() > 0.0))
  {
    return false;
  }
  normal.normalize();
  const Eigen::Vector3d e1 = normal.unitOrthogonal(), e2 = normal.cross(e1);
  auto direction = [&](int v) {
    const Eigen::Vector3d d = points[v] - points[z];
    return std::atan2(d.dot(e2), d.dot(e1));
  };
  // The widest angle an edge of the star subtends at z (for an edge opposite z: the corner angle).
  widest = -1;
  corner = -1;
  double widestAngle = maxAngle;
  for (size_t f = 0; f < faces.size(); ++f)
  {
    const RefinedFace& face = faces[f];
    if (!ringOne[face.V[0]] && !ringOne[face.V[1]] && !ringOne[face.V[2]])
    {
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      const int a = face.V[(c + 1) % 3], b = face.V[(c + 2) % 3];
      if (a == z || b == z)
      {
        continue;
      }
      double angle = 0.0;
      if (face.V[c] == z)
      {
        angle = angleAt(face, c);
      }
      else
      {
        angle = std::abs(std::remainder(direction(a) - direction(b), 2.0 * M_PI));
      }
      if (angle > widestAngle)
      {
        widestAngle = angle;
        widest = static_cast<int>(f);
        corner = c;
      }
    }
  }
  return widest >= 0;
}

bool SplitEdge(std::vector<Eigen::Vector3d>& points, std::vector<RefinedFace>& faces, int widest, int corner, double t)
{
  const int a = faces[widest].V[(corner + 1) % 3], b = faces[widest].V[(corner + 2) % 3];
  int other = -1, otherCorner = -1; // the face (b, a, x)
  for (size_t f = 0; f < faces.size() && other < 0; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (faces[f].V[c] == b && faces[f].V[(c + 1) % 3] == a)
      {
        other = static_cast<int>(f);
        otherCorner = c;
      }
    }
  }
  if (other < 0)
  {
    return false;
  }
  const int p = static_cast<int>(points.size());
  points.push_back((1.0 - t) * points[a] + t * points[b]);
  // (z, a, b) → (z, a, p), (z, p, b) and (b, a, x) → (b, p, x), (p, a, x).
  auto splitFace = [&](int f, int c0, bool first) {
    const RefinedFace old = faces[f];
    const int i0 = c0, i1 = (c0 + 1) % 3, i2 = (c0 + 2) % 3;
    // The split edge is corner i1 → i2 in the first face (a → b) and i0 → i1 in the second (b → a).
    const int s0 = first ? i1 : i0, s1 = first ? i2 : i1;
    const double u = first ? t : 1.0 - t; // p = (1 − u) V[s0] + u V[s1]
    const Eigen::Vector2d chart = (1.0 - u) * old.Chart[s0] + u * old.Chart[s1];
    const Eigen::RowVector3d bary = (1.0 - u) * old.Bary.row(s0) + u * old.Bary.row(s1);
    RefinedFace one = old, two = old;
    one.V[s1] = p;
    one.Chart[s1] = chart;
    one.Bary.row(s1) = bary;
    two.V[s0] = p;
    two.Chart[s0] = chart;
    two.Bary.row(s0) = bary;
    faces[f] = one;
    faces.push_back(two);
  };
  splitFace(widest, corner, true);
  splitFace(other, otherCorner, false);
  return true;
}

bool SplitAtBisector(std::vector<Eigen::Vector3d>& points, std::vector<RefinedFace>& faces, int z, int widest,
  int corner)
{
  const int a = faces[widest].V[(corner + 1) % 3], b = faces[widest].V[(corner + 2) % 3];
  const double la = (points[a] - points[z]).norm(), lb = (points[b] - points[z]).norm();
  return SplitEdge(points, faces, widest, corner, la / (la + lb)); // the bisector meets ab at a + t (b − a)
}

void AssembleRefinedMesh(const std::vector<Eigen::Vector3d>& points, const std::vector<RefinedFace>& faces,
  RefinedMesh& refined)
{
  refined.Mesh.Points = points;
  refined.Mesh.Faces = FaceList();
  refined.Parent.clear();
  refined.Corners.clear();
  for (const RefinedFace& face : faces)
  {
    refined.Mesh.Faces.Add({ face.V[0], face.V[1], face.V[2] });
    refined.Parent.push_back(face.Parent);
    refined.Corners.push_back(face.Bary);
  }
  refined.Topology = std::make_unique<MeshTopology>(static_cast<int>(points.size()), refined.Mesh.Faces);
  const MeshTopology& r = *refined.Topology;
  refined.DU = Eigen::VectorXd::Zero(r.NumberOfEdges());
  refined.DV = Eigen::VectorXd::Zero(r.NumberOfEdges());
  for (int f = 0; f < r.NumberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int e = r.FaceEdge(f, c);
      const Eigen::Vector2d d = r.FaceEdgeSign(f, c) * (faces[f].Chart[(c + 1) % 3] - faces[f].Chart[c]);
      refined.DU[e] = d[0];
      refined.DV[e] = d[1];
    }
  }
}

void SubdivideAtMidpoints(std::vector<Eigen::Vector3d>& points, std::vector<RefinedFace>& faces)
{
  std::map<std::pair<int, int>, int> midpoint;
  std::vector<RefinedFace> children;
  children.reserve(4 * faces.size());
  for (const RefinedFace& face : faces)
  {
    std::array<int, 3> m;
    std::array<Eigen::Vector2d, 3> chart;
    std::array<Eigen::RowVector3d, 3> bary;
    for (int c = 0; c < 3; ++c)
    {
      const int a = face.V[c], b = face.V[(c + 1) % 3];
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto [it, inserted] = midpoint.emplace(key, static_cast<int>(points.size()));
      if (inserted)
      {
        points.push_back(0.5 * (points[a] + points[b]));
      }
      m[c] = it->second;
      chart[c] = 0.5 * (face.Chart[c] + face.Chart[(c + 1) % 3]);
      bary[c] = 0.5 * (face.Bary.row(c) + face.Bary.row((c + 1) % 3));
    }
    // Corner c keeps (V[c], m[c], m[c − 1]); the middle face is (m0, m1, m2).
    for (int c = 0; c < 3; ++c)
    {
      RefinedFace child = face;
      const int previous = (c + 2) % 3;
      child.V = { face.V[c], m[c], m[previous] };
      child.Chart = { face.Chart[c], chart[c], chart[previous] };
      child.Bary.row(0) = face.Bary.row(c);
      child.Bary.row(1) = bary[c];
      child.Bary.row(2) = bary[previous];
      children.push_back(child);
    }
    RefinedFace middle = face;
    middle.V = m;
    middle.Chart = chart;
    for (int c = 0; c < 3; ++c)
    {
      middle.Bary.row(c) = bary[c];
    }
    children.push_back(middle);
  }
  faces = std::move(children);
}

int RefineStar(std::vector<Eigen::Vector3d>& points, std::vector<RefinedFace>& faces, int z, double maxAngle,
  int maxSplits)
{
  int splits = 0;
  for (; splits < maxSplits; ++splits)
  {
    int widest = -1, corner = -1;
    if (!WidestStarEdge(points, faces, z, maxAngle, widest, corner) ||
      !SplitAtBisector(points, faces, z, widest, corner))
    {
      break;
    }
  }
  return splits;
}

void MapToParentFaces(const RefinedMesh& refined, std::vector<int>& pointFace,
  std::vector<Eigen::Vector3d>& pointBarycentric, std::vector<int>& faces)
{
  for (size_t p = 0; p < pointFace.size(); ++p)
  {
    const int f = pointFace[p];
    pointBarycentric[p] = refined.Corners[f].transpose() * pointBarycentric[p];
    pointFace[p] = refined.Parent[f];
  }
  for (int& f : faces)
  {
    f = refined.Parent[f];
  }
}

} // namespace cm
