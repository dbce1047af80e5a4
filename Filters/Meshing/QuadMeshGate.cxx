#include "QuadMeshGate.h"

#include <string>
#include <vector>

namespace cm
{

namespace
{

// Normal of input triangle f (not normalized).
Eigen::Vector3d TriangleNormal(const SurfaceMesh& surface, int f)
{
  const std::array<int, 3> t = Triangle(surface, f);
  const Eigen::Vector3d& a = surface.Points[t[0]];
  return (surface.Points[t[1]] - a).cross(surface.Points[t[2]] - a);
}

// A corner is folded when its normal opposes the surface's normal there in both readings of a triangle mesh: as
// the polyhedral surface (the normal of the triangle the corner lies on; at an input vertex, the vertex's
// area-weighted normal) and as the smooth surface it samples (the unit vertex normals interpolated at the
// corner's barycentric coordinates). Either alone refuses quads that follow the surface: on a noisy scan or a
// marching-cubes surface a small triangle can stand at 90° to its neighbours (measured: normal noise of a quarter
// edge length tilts the triangles under planar square quads by 95–100°), while on a coarse model with sharp
// features the interpolated normal turns away from a face that corners follow (the horns of spot).
void CountFoldedCorners(const SurfaceMesh& surface, const QuadMesh& quads, QuadMeshGate& gate)
{
  gate.FoldedQuad.assign(quads.Quads.size(), 0);
  std::vector<Eigen::Vector3d> vertexNormal(surface.NumberOfPoints(), Eigen::Vector3d::Zero());
  for (int f = 0; f < surface.NumberOfFaces(); ++f)
  {
    const Eigen::Vector3d n = TriangleNormal(surface, f);
    for (int v : Triangle(surface, f))
    {
      vertexNormal[v] += n;
    }
  }
  for (Eigen::Vector3d& n : vertexNormal)
  {
    const double length = n.norm();
    n = length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
  }
  auto opposes = [&](const Eigen::Vector3d& corner, int p, int face) {
    const Eigen::Vector3d& b = quads.PointBarycentric[p];
    const std::array<int, 3> t = Triangle(surface, face);
    int atVertex = -1;
    for (int c = 0; c < 3; ++c)
    {
      atVertex = b[c] >= 1.0 - 1e-12 ? t[c] : atVertex;
    }
    const Eigen::Vector3d polyhedral = atVertex >= 0 ? vertexNormal[atVertex] : TriangleNormal(surface, face);
    const Eigen::Vector3d smooth = b[0] * vertexNormal[t[0]] + b[1] * vertexNormal[t[1]] + b[2] * vertexNormal[t[2]];
    return corner.dot(polyhedral) < 0.0 && corner.dot(smooth) < 0.0;
  };
  for (size_t q = 0; q < quads.Quads.size(); ++q)
  {
    const std::array<int, 4>& quad = quads.Quads[q];
    for (int c = 0; c < 4; ++c)
    {
      const int p = quad[c], next = quad[(c + 1) % 4], previous = quad[(c + 3) % 4];
      const int face = quads.PointFace[p];
      if (face < 0 || face >= surface.NumberOfFaces())
      {
        continue;
      }
      const Eigen::Vector3d corner =
        (quads.Points[next] - quads.Points[p]).cross(quads.Points[previous] - quads.Points[p]);
      if (opposes(corner, p, face))
      {
        ++gate.FoldedCorners;
        gate.FoldedQuad[q] = 1;
      }
    }
    gate.FoldedQuads += gate.FoldedQuad[q];
  }
}

// Condition 4; returns "" or the reason.
std::string CheckSingularities(const QuadMesh& quads, const std::vector<Zero>& zeros, QuadMeshGate& gate)
{
  int zeroOrder = 0, singularOrder = 0, singular = 0;
  for (const Zero& z : zeros)
  {
    zeroOrder += z.Order;
  }
  for (const int k : quads.Valence)
  {
    if (k == 4)
    {
      continue;
    }
    ++singular;
    if (k % 4 != 0 || k < 8)
    {
      ++gate.UnexpectedSingularities;
    }
    else
    {
      singularOrder += k / 4 - 1;
    }
  }
  if (gate.UnexpectedSingularities > 0)
  {
    return std::to_string(gate.UnexpectedSingularities) +
      " vertices have a valence that no zero of the form explains (not 8, 12, ...)";
  }
  if (singular > static_cast<int>(zeros.size()) || singularOrder != zeroOrder)
  {
    gate.UnexpectedSingularities = singular;
    return "the singular vertices (" + std::to_string(singular) + ", of total order " +
      std::to_string(singularOrder) + ") are not the zeros of the form (" + std::to_string(zeros.size()) +
      ", of total order " + std::to_string(zeroOrder) + ")";
  }
  return "";
}

// Conditions 1–5 in order, with the singularity condition's reason `singularities`.
void Decide(const QuadMesh& quads, const QuadMeshCheck& check, int chi, const std::string& singularities,
  QuadMeshGate& gate)
{
  if (quads.Quads.empty())
  {
    gate.Reason = "no quads";
  }
  else if (!check.ClosedManifold)
  {
    gate.Reason = "the quads are not a closed oriented manifold (" + std::to_string(check.NonManifoldEdges) +
      " non-manifold and " + std::to_string(check.BoundaryEdges) + " boundary edges, " +
      std::to_string(check.BadVertexLinks) + " vertices whose quads do not form one cycle)";
  }
  else if (check.EulerCharacteristic != chi)
  {
    gate.Reason = "the quads have Euler characteristic " + std::to_string(check.EulerCharacteristic) +
      ", the surface " + std::to_string(chi);
  }
  else if (check.GaussBonnetResidual != 0)
  {
    gate.Reason = "the quads violate Gauss-Bonnet (residual " + std::to_string(check.GaussBonnetResidual) + ")";
  }
  else if (!singularities.empty())
  {
    gate.Reason = singularities;
  }
  else if (gate.FoldedQuads > 0)
  {
    gate.Reason = std::to_string(gate.FoldedQuads) + " quads have a corner folded against the surface (" +
      std::to_string(gate.FoldedCorners) + " corners)";
  }
  gate.Passed = gate.Reason.empty();
}

} // namespace

QuadMeshGate GateQuadMesh(const SurfaceMesh& surface, const QuadMesh& quads, const QuadMeshCheck& check,
  const std::vector<Zero>& zeros, int eulerCharacteristic)
{
  QuadMeshGate gate;
  CountFoldedCorners(surface, quads, gate);
  const std::string singularities = CheckSingularities(quads, zeros, gate);
  Decide(quads, check, eulerCharacteristic, singularities, gate);
  return gate;
}

QuadMeshGate GateConeQuadMesh(const SurfaceMesh& surface, const QuadMesh& quads, const QuadMeshCheck& check,
  const std::vector<Cone>& cones, int eulerCharacteristic)
{
  QuadMeshGate gate;
  CountFoldedCorners(surface, quads, gate);
  // Condition 4 for cones: every irregular vertex is a cone point of the cone's valence, every cone is one.
  std::vector<int> seen(cones.size(), 0);
  for (size_t p = 0; p < quads.Valence.size(); ++p)
  {
    const int cone = p < quads.PointZero.size() ? quads.PointZero[p] : -1;
    const bool valid = cone >= 0 && cone < static_cast<int>(cones.size());
    if (valid)
    {
      ++seen[cone];
    }
    if (valid ? quads.Valence[p] != cones[cone].Valence : quads.Valence[p] != 4)
    {
      ++gate.UnexpectedSingularities;
    }
  }
  for (int count : seen)
  {
    gate.UnexpectedSingularities += count != 1;
  }
  const std::string singularities = gate.UnexpectedSingularities == 0 ? "" :
    std::to_string(gate.UnexpectedSingularities) + " vertices are irregular where there is no cone, or a cone " +
      "does not have its valence";
  Decide(quads, check, eulerCharacteristic, singularities, gate);
  return gate;
}

} // namespace cm
