#include "QuadMeshGate.h"

#include <string>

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

void CountFoldedCorners(const SurfaceMesh& surface, const QuadMesh& quads, QuadMeshGate& gate)
{
  gate.FoldedQuad.assign(quads.Quads.size(), 0);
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
      if (corner.dot(TriangleNormal(surface, face)) < 0.0)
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

} // namespace

QuadMeshGate GateQuadMesh(const SurfaceMesh& surface, const QuadMesh& quads, const QuadMeshCheck& check,
  const std::vector<Zero>& zeros, int eulerCharacteristic)
{
  QuadMeshGate gate;
  CountFoldedCorners(surface, quads, gate);
  const std::string singularities = CheckSingularities(quads, zeros, gate);
  const int chi = eulerCharacteristic;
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
  return gate;
}

} // namespace cm
