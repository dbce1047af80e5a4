// Steps of the cone metric shared by its translation units (ConeMetric.cxx: the Newton solve;
// ConeMetricHolonomy.cxx: holonomy and the Abel–Jacobi residual). Internal; pure C++.
#pragma once

#include "ConeMetric.h"
#include "HolomorphicForms.h"
#include "SparseCholesky.h"

namespace cm
{

/// Length of intrinsic edge e in the metric scaled by u: e^{(u_i + u_j)/2} l_e.
double FlatLength(const IntrinsicTriangulation& triangulation, const Eigen::VectorXd& u, int e);

/// What successive Newton solves on one triangulation share: the factor of an earlier Hessian. The Hessians of
/// successive iterations, and of neighbouring cone sets, differ little (away from the moved cones the scaled
/// metric barely changes), so conjugate gradients preconditioned by an old factor replace most factorizations.
struct NewtonWorkspace
{
  SparseCholesky Factor;
  Eigen::Index FactorSize = 0;
  int Factorizations = 0;
  int ConjugateGradientIterations = 0;
};

/// Newton's method for the conformal factor with angle sums `theta` (any targets that sum to π × faces), from
/// result.U when it has one value per vertex (else from 0), on `triangulation`, which is Ptolemy-flipped in place.
/// Sets U, Iterations, Converged and CurvatureError and adds to Flips; false with `error` when it did not converge.
/// Steps are inexact (relative residual min(10⁻², |gradient|∞), which keeps the convergence quadratic); `workspace`,
/// when given, carries the factor from one call to the next.
bool SolveConformalFactor(IntrinsicTriangulation& triangulation, const Eigen::VectorXd& theta,
  const ConeMetricOptions& options, ConeMetric& result, std::string& error, NewtonWorkspace* workspace = nullptr);

/// Shifts result.U so that the flat metric has area `inputArea`; fills FlatLengths and LogAreaFactorSpread.
void NormalizeConeMetric(double inputArea, const std::vector<Cone>& cones, ConeMetric& result);

/// 2 (max u − min u) over the vertices of the triangulation that are not cones.
double AreaFactorSpread(const IntrinsicTriangulation& triangulation, const Eigen::VectorXd& u,
  const std::vector<Cone>& cones);

/// Closed surfaces of genus ≥ 1: fills result.Holonomy, MaxHolonomyDeviation and the Abel–Jacobi fields from the
/// solved metric (result.Triangulation, FlatLengths, Valence); otherwise says why in AbelJacobiReason. Returns
/// false with `error` set when the holomorphic forms cannot be computed.
bool ComputeConeHolonomy(const SurfaceMesh& mesh, const MeshTopology& topology, const ConeMetricOptions& options,
  ConeMetric& result, std::string& error);

/// The same with the input's holomorphic forms already computed (HolomorphicFormsOptions::IntrinsicDelaunay on).
bool ConeHolonomyFromForms(const MeshTopology& topology, const HolomorphicForms& forms,
  const ConeMetricOptions& options, ConeMetric& result, std::string& error);

/// The Abel–Jacobi residual r = X + Ω Y (X, Y in (−½, ½]^g) that the holonomy of the solved metric measures
/// (result.Holonomy filled): hol(a_i) ≡ −(π/2) Y_i, hol(b_i) ≡ (π/2) X_i. It is exact for the discrete metric,
/// whereas AbelJacobiValue puts the zeros of φ at vertices.
Eigen::VectorXcd AbelJacobiFromHolonomy(const HolomorphicForms& forms, const ConeMetric& metric);

} // namespace cm
