// Zeros of a holomorphic 1-form on a closed quad mesh (an edge cochain of the quad-mesh metric M_Q, every quad a
// unit square): counted by the argument principle on the medial cells, and located inside flat charts of their
// neighbourhood by polynomial fits of the form. Internal to the quad-mesh analysis (AbelJacobi.cxx). Pure C++.
#pragma once

#include "HolomorphicForms.h"
#include "MeshTopology.h"

#include <Eigen/Core>

#include <complex>
#include <map>
#include <vector>

namespace cm
{

/// A flat chart of the quad-mesh metric around a vertex: the faces incident to the vertices within ChartRings − 1
/// edges, developed in the plane with every quad a unit square (counterclockwise faces → counterclockwise squares).
struct Chart
{
  std::map<int, std::complex<double>> Z; // vertex → coordinate, centre at 0
  std::vector<int> Edges;
};

/// Develops the chart of `rings` rings around `centre`; false when a vertex within rings − 1 edges is on the
/// boundary or irregular (valence or quads ≠ 4) or the patch does not develop flat and simply connected.
bool BuildChart(const MeshTopology& topology, const std::vector<int>& incidentQuads,
  const std::vector<char>& onBoundary, const std::vector<std::vector<int>>& vertexFaces, int centre, int rings,
  Chart& chart);

/// Least-squares fit of polynomials f(z) = Σ_j c_j z^j (degree `degree`) to edge integrals ∫_e f dz of the
/// columns of `cochains` (E × n complex) over the chart's edges; returns (degree+1) × n coefficients.
Eigen::MatrixXcd FitPolynomials(
  const MeshTopology& topology, const Chart& chart, const Eigen::MatrixXcd& cochains, int degree);

/// Roots of Σ_j c_j z^j (eigenvalues of the companion matrix; leading coefficients below 1e-12 of the largest
/// dropped).
std::vector<std::complex<double>> PolynomialRoots(const Eigen::VectorXcd& c);

/// Zeros of a holomorphic 1-form φ (edge cochain) by the argument principle on the medial cells: one cell around
/// every vertex and one inside every quad, bounded by the segments joining the midpoints of consecutive sides.
/// In a quad's chart dz is d·i^c on its side c, so f = φ/dz is known at the side midpoints up to the constant d;
/// the winding of f around a cell, Σ arg(f_next / f) over its corners, counts the zeros of φ inside. Around a
/// vertex of valence k the quad charts turn by i^k in total and dz ∝ w^(k/4 − 1) dw in the uniformizer w, so the
/// order there is winding + k/4 − 1. Unlike sign changes of Re φ this has no ties on symmetric meshes. Returns
/// false when a cell has negative order (φ too inaccurate there) or the orders do not add up to 2g − 2 = −χ.
/// A zero inside a quad is reported at the quad's first vertex (the chart fit then finds it).
bool ZerosByArgumentPrinciple(const MeshTopology& topology, const FaceList& faces,
  const std::vector<std::vector<int>>& vertexFaces, const std::vector<int>& valence, const Eigen::VectorXcd& phi,
  std::vector<Zero>& zeros);

} // namespace cm
