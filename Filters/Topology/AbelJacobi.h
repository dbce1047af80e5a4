// The Abel–Jacobi residual μ(D_Q − 4(φ)) of a closed quad mesh of genus ≥ 1 (seed 001, QuadMeshAnalysis.h): the
// holomorphic forms of the quad-mesh metric M_Q (QuadMetricSolver.h), the Abel–Jacobi map along the quad edges,
// the zeros of a candidate form φ found by the argument principle and located in flat charts (polynomial fits),
// and the distance of μ to the Jacobian lattice Z^g + Ω Z^g (LatticeReduction.h). Internal to the quad-mesh
// analysis. Pure C++ (Eigen).
#pragma once

#include "MeshTopology.h"
#include "QuadMeshAnalysis.h"
#include "SurfaceMesh.h"

#include <vector>

namespace cm
{

/// Fills result.AbelJacobi for a validated quad mesh whose counts, valences, IncidentQuads and OnBoundary are in
/// `result` (vertexFaces: the quads at each vertex). When the residual is not computed (not requested, boundary,
/// several components, genus 0, a failed solve, a bad divisor or form) AbelJacobi.Reason says why.
void ComputeAbelJacobiResidual(const SurfaceMesh& mesh, const MeshTopology& topology,
  const std::vector<std::vector<int>>& vertexFaces, const QuadAnalysisOptions& options,
  QuadMeshAnalysisResult& result);

} // namespace cm
