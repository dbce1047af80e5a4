// Discrete exterior calculus on triangle meshes (DESIGN.md §4.3): cotan weights, the cotan Laplacian, the cotan
// inner product and co-differential of 1-forms (edge cochains oriented low→high), and per-face vectors of closed
// 1-forms. Pure C++.
#pragma once

#include "MeshTopology.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

namespace cm
{

/// w_e = ½ (cot α + cot β), the angles opposite edge e in its one or two triangles. Triangles only.
Eigen::VectorXd CotanWeights(const MeshTopology& topology, const std::vector<Eigen::Vector3d>& points);

/// L = Σ_e w_e (δ_lo − δ_hi)(δ_lo − δ_hi)ᵀ, the positive semi-definite cotan Laplacian (stiffness matrix of
/// piecewise-linear functions: fᵀ L f = ∫ |∇f|²).
Eigen::SparseMatrix<double> CotanLaplacian(const MeshTopology& topology, const Eigen::VectorXd& weights);

/// The cotan Laplacian restricted to the vertices with unknown[v] >= 0 (their row/column index); the others are
/// pinned (value 0) or unused. Pinning one vertex of a closed connected surface makes it positive definite.
Eigen::SparseMatrix<double> ReducedCotanLaplacian(
  const MeshTopology& topology, const Eigen::VectorXd& weights, const std::vector<int>& unknown, int numUnknowns);

/// δα at every vertex with the cotan Hodge star: (δα)_v = Σ_{e ∋ v} w_e α(e) · (+1 if v is e's head, −1 if its tail).
/// A 1-form is co-closed when this vanishes everywhere.
Eigen::MatrixXd CotanCodifferential(
  const MeshTopology& topology, const Eigen::VectorXd& weights, const Eigen::MatrixXd& forms);

/// Σ_f |Σ_{sides of f} ±α(e)| per column: the closedness defect of 1-forms (0 for closed forms), max over faces.
Eigen::VectorXd MaxFaceCirculation(const MeshTopology& topology, const Eigen::MatrixXd& forms);

/// The constant vector field of a closed 1-form on triangle f (the gradient of its local linear potential):
/// α(p_j − p_i) = v · (p_j − p_i) for every edge of the face.
Eigen::Vector3d FaceVector(const MeshTopology& topology, const std::vector<Eigen::Vector3d>& points, int f,
  const Eigen::VectorXd& form);

} // namespace cm
