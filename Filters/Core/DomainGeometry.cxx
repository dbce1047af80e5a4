#include "DomainGeometry.h"

#include <cmath>
#include <map>

namespace cm
{

void AppendFaceTriangles(const SurfaceMesh& mesh, int face, std::vector<std::array<int, 3>>& triangles)
{
  const int n = mesh.Faces.Degree(face);
  const int* v = mesh.Faces.Begin(face);
  if (n == 4)
  {
    const double d02 = (mesh.Points[v[2]] - mesh.Points[v[0]]).squaredNorm();
    const double d13 = (mesh.Points[v[3]] - mesh.Points[v[1]]).squaredNorm();
    if (d13 < d02)
    {
      triangles.push_back({ v[1], v[2], v[3] });
      triangles.push_back({ v[1], v[3], v[0] });
    }
    else
    {
      triangles.push_back({ v[0], v[1], v[2] });
      triangles.push_back({ v[0], v[2], v[3] });
    }
    return;
  }
  for (int c = 1; c + 1 < n; ++c)
  {
    triangles.push_back({ v[0], v[c], v[c + 1] });
  }
}

std::vector<std::array<int, 3>> TriangulateFaces(const SurfaceMesh& mesh, std::vector<int>* triangleFace)
{
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(2 * static_cast<size_t>(mesh.NumberOfFaces()));
  if (triangleFace)
  {
    triangleFace->clear();
  }
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const size_t before = triangles.size();
    AppendFaceTriangles(mesh, f, triangles);
    if (triangleFace)
    {
      triangleFace->insert(triangleFace->end(), triangles.size() - before, f);
    }
  }
  return triangles;
}

double SignedSolidAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double det = a.dot(b.cross(c));
  const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::atan2(det, denominator);
}

double WindingNumber(
  const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 3>>& triangles, const Eigen::Vector3d& p)
{
  double sum = 0.0;
  for (const auto& t : triangles)
  {
    sum += SignedSolidAngle(points[t[0]] - p, points[t[1]] - p, points[t[2]] - p);
  }
  return sum / (4.0 * M_PI);
}

std::vector<double> LabelledWindingNumbers(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 3>>& triangles, const std::vector<int>& labels, int numberOfLabels,
  const Eigen::Vector3d& p)
{
  std::vector<double> sums(numberOfLabels, 0.0);
  for (size_t i = 0; i < triangles.size(); ++i)
  {
    const auto& t = triangles[i];
    sums[labels[i]] += SignedSolidAngle(points[t[0]] - p, points[t[1]] - p, points[t[2]] - p);
  }
  for (double& s : sums)
  {
    s /= 4.0 * M_PI;
  }
  return sums;
}

DomainDecomposition DecomposeDomain(const SurfaceMesh& mesh, const MeshTopology& topology)
{
  DomainDecomposition d;
  const int numComponents = topology.NumberOfComponents();
  d.BoundaryComponents = numComponents;
  std::vector<int> triangleFace;
  const std::vector<std::array<int, 3>> triangles = TriangulateFaces(mesh, &triangleFace);
  std::vector<int> labels(triangles.size());
  std::vector<double> volume(numComponents, 0.0);
  std::vector<double> bestArea(numComponents, -1.0);
  std::vector<int> bestTriangle(numComponents, -1);
  for (size_t i = 0; i < triangles.size(); ++i)
  {
    const int component = topology.FaceComponent(triangleFace[i]);
    labels[i] = component;
    const Eigen::Vector3d& a = mesh.Points[triangles[i][0]];
    const Eigen::Vector3d& b = mesh.Points[triangles[i][1]];
    const Eigen::Vector3d& c = mesh.Points[triangles[i][2]];
    volume[component] += a.dot(b.cross(c)) / 6.0;
    const double area = 0.5 * (b - a).cross(c - a).norm();
    if (area > bestArea[component])
    {
      bestArea[component] = area;
      bestTriangle[component] = static_cast<int>(i);
    }
  }
  d.ComponentOrientation.resize(numComponents);
  d.ProbeFace.resize(numComponents);
  d.WindingBehind.resize(numComponents);
  d.WindingInFront.resize(numComponents);
  d.ComponentDomain.resize(numComponents);
  std::map<std::vector<int>, int> domainOfSignature;
  std::vector<int> wrong;
  for (int k = 0; k < numComponents; ++k)
  {
    d.ComponentOrientation[k] = volume[k] >= 0.0 ? 1 : -1;
    const auto& t = triangles[bestTriangle[k]];
    d.ProbeFace[k] = triangleFace[bestTriangle[k]];
    const Eigen::Vector3d& a = mesh.Points[t[0]];
    const Eigen::Vector3d& b = mesh.Points[t[1]];
    const Eigen::Vector3d& c = mesh.Points[t[2]];
    const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
    const Eigen::Vector3d centre = (a + b + c) / 3.0;
    const double step = 1e-3 * std::sqrt(bestArea[k]);
    const std::vector<double> behind =
      LabelledWindingNumbers(mesh.Points, triangles, labels, numComponents, centre - step * normal);
    const std::vector<double> inFront =
      LabelledWindingNumbers(mesh.Points, triangles, labels, numComponents, centre + step * normal);
    std::vector<int> signature(numComponents);
    double totalBehind = 0.0, totalInFront = 0.0;
    for (int j = 0; j < numComponents; ++j)
    {
      const double rounded = std::round(behind[j]);
      if (std::abs(behind[j] - rounded) > 1e-3 || std::abs(inFront[j] - std::round(inFront[j])) > 1e-3)
      {
        throw HexInputError("the winding number of boundary component " + std::to_string(j) +
          " near face " + std::to_string(d.ProbeFace[k]) + " is not an integer (" + std::to_string(behind[j]) +
          "): the surface is not closed or intersects itself");
      }
      signature[j] = static_cast<int>(rounded);
      totalBehind += behind[j];
      totalInFront += inFront[j];
    }
    d.WindingBehind[k] = static_cast<int>(std::lround(totalBehind));
    d.WindingInFront[k] = static_cast<int>(std::lround(totalInFront));
    if (d.WindingBehind[k] != 1 || d.WindingInFront[k] != 0)
    {
      wrong.push_back(k);
    }
    const auto inserted = domainOfSignature.emplace(signature, static_cast<int>(domainOfSignature.size()));
    d.ComponentDomain[k] = inserted.first->second;
  }
  d.DomainComponents = static_cast<int>(domainOfSignature.size());
  if (!wrong.empty())
  {
    bool allInverted = static_cast<int>(wrong.size()) == numComponents;
    for (int k : wrong)
    {
      allInverted = allInverted && d.WindingBehind[k] == 0 && d.WindingInFront[k] == -1;
    }
    if (allInverted)
    {
      throw HexInputError("the surface is oriented inward (its normals point into the solid): reverse the "
                          "orientation of all faces (e.g. vtkReverseSense or vtkPolyDataNormals with "
                          "AutoOrientNormals)");
    }
    std::string list;
    for (size_t i = 0; i < wrong.size() && i < 5; ++i)
    {
      const int k = wrong[i];
      list += (i ? ", " : "") + std::to_string(k) + " (winding number " + std::to_string(d.WindingBehind[k]) +
        " behind face " + std::to_string(d.ProbeFace[k]) + ")";
    }
    throw HexInputError("the orientation does not describe a solid: " + std::to_string(wrong.size()) +
      " of " + std::to_string(numComponents) + " boundary components have normals pointing into the domain, " +
      list + "; every component must be oriented with its normals pointing out of the solid (outer boundaries "
             "outward, voids towards the void's inside): reverse those components' faces");
  }
  return d;
}

} // namespace cm
