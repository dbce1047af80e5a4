// Per-face isometric frames of a triangle mesh, for the as-rigid-as-possible area balancing of the integer grid map
// (AreaBalance.cxx). Pure C++ (Eigen).
#pragma once

#include "SurfaceMesh.h"

#include <Eigen/Core>
#include <Eigen/LU>

#include <array>
#include <vector>

namespace cm
{

/// Face f laid out in its plane: X0 = 0, X1 = (l, 0), X2 = (p, q) with q > 0.
struct IsometricFrames
{
  std::vector<Eigen::Matrix2d> FrameInverse;       // (X1 X2)⁻¹; a chart Jacobian is (Y1 − Y0, Y2 − Y0) times it
  std::vector<std::array<Eigen::Vector2d, 3>> Side; // side c runs from corner c to corner c + 1
  std::vector<std::array<double, 3>> HalfCot;       // ½ cot of the angle opposite side c (Σ over faces: CotanWeights)
  std::vector<double> Area;

  IsometricFrames(const FaceList& faces, const std::vector<Eigen::Vector3d>& points);
};

/// Target scales σ_f = λ_f^{1−β} s^β of area balancing β (λ_f = √det J_f the map's own scale, `determinants` per
/// face), normalised so that Σ σ_f² A_f is the map's chart area Σ det J_f A_f.
std::vector<double> BalancedScales(const std::vector<double>& determinants, const std::vector<double>& area,
  double balance);

/// σ R, R the rotation closest to J (the local step of the as-rigid-as-possible iterations, Liu et al. 2008).
inline Eigen::Matrix2d ScaledClosestRotation(const Eigen::Matrix2d& j, double sigma)
{
  const double angle = std::atan2(j(1, 0) - j(0, 1), j(0, 0) + j(1, 1));
  Eigen::Matrix2d rotation;
  rotation << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return sigma * rotation;
}

} // namespace cm
