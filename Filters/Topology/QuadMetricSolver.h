// The flat metric of a quad mesh (every quad a unit square, the quad-mesh Riemann surface M_Q of
// QuadMeshAnalysis.h) as a triangulation the holomorphic forms are solved on: the quads split uniformly, graded
// towards the cone points by newest-vertex bisection, with the exact cotan weights of the flat cone metric; the
// holomorphic forms of M_Q integrated along the quad edges. Internal to the quad-mesh analysis. Pure C++ (Eigen).
#pragma once

#include "HolomorphicForms.h"
#include "MeshTopology.h"
#include "QuadMeshAnalysis.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace cm
{

// The surface M_Q triangulated for solving the holomorphic forms (QuadAnalysisOptions::Subdivision, GradeCones):
// every quad the unit square of its own frame (corners 0, 1, 1+i, i), split n × n, each small square cut along a
// diagonal into two right isosceles triangles whose hypotenuse is their refinement edge, then newest-vertex
// bisection (which keeps every triangle right isosceles and the mesh conforming) of the triangles near the
// cones. The cotan weights are those of the exact flat cone metric. The quad vertices keep their ids.
struct SolverMesh
{
  SurfaceMesh Triangles;
  Eigen::VectorXd Weights;
  /// Per quad edge (MeshTopology numbering): the solver vertices along it, from EdgeVertices(e)[0] to [1].
  std::vector<std::vector<int>> EdgePaths;
};

/// The solver mesh of the closed quad mesh `quads` (vertexFaces: the quads at each vertex) with
/// options.Subdivision, GradeCones, GradingRadius (> 0) and GradingMinimumSize.
SolverMesh BuildSolverMesh(const SurfaceMesh& quads, const MeshTopology& topology,
  const std::vector<std::vector<int>>& vertexFaces, const QuadAnalysisOptions& options);

/// The holomorphic forms of M_Q and their integrals along the quad edges.
struct QuadMetricForms
{
  HolomorphicForms Forms;
  /// ∫ ζ_i along every quad edge (MeshTopology numbering, oriented from lower to higher vertex id): E × g.
  Eigen::MatrixXcd Zeta;
  /// Size of the mesh the forms were solved on.
  int SolverVertices = 0;
  int SolverTriangles = 0;
};

/// Solves the holomorphic forms of M_Q normalized on the canonical basis `cycles` (closed vertex walks along quad
/// edges): on the quad graph itself with unit weights when options.Subdivision ≤ 1 without GradeCones, else on
/// BuildSolverMesh(options). Returns false with `reason` set (a walk that leaves the edges, a failed solve).
bool SolveQuadMetricForms(const SurfaceMesh& quads, const MeshTopology& topology,
  const std::vector<std::vector<int>>& vertexFaces, const std::vector<std::vector<int>>& cycles,
  const QuadAnalysisOptions& options, QuadMetricForms& forms, std::string& reason);

} // namespace cm
