// Steps of the cone metric shared by its translation units (ConeMetric.cxx: the Newton solve;
// ConeMetricHolonomy.cxx: holonomy and the Abel–Jacobi residual). Internal; pure C++.
#pragma once

#include "ConeMetric.h"

namespace cm
{

/// Length of intrinsic edge e in the metric scaled by u: e^{(u_i + u_j)/2} l_e.
double FlatLength(const IntrinsicTriangulation& triangulation, const Eigen::VectorXd& u, int e);

/// Closed surfaces of genus ≥ 1: fills result.Holonomy, MaxHolonomyDeviation and the Abel–Jacobi fields from the
/// solved metric (result.Triangulation, FlatLengths, Valence); otherwise says why in AbelJacobiReason. Returns
/// false with `error` set when the holomorphic forms cannot be computed.
bool ComputeConeHolonomy(const SurfaceMesh& mesh, const MeshTopology& topology, const std::vector<Cone>& cones,
  const ConeMetricOptions& options, ConeMetric& result, std::string& error);

} // namespace cm
