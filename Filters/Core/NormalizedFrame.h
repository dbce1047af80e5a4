// The frame the math core computes in (DESIGN.md §3, issue 17): the input moved so that its centroid is the origin
// and scaled so that its bounding-box diagonal is 1. Areas, cotan weights and angles are then computed on numbers
// near 1 whatever the input's units: a mesh of size 1e-150 (whose areas underflow) or 1e150 (whose squared areas
// overflow) gives the same results as at unit size. The filters map points back with ToWorld.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace cm
{

/// world = Origin + Scale * normalized.
struct NormalizedFrame
{
  Eigen::Vector3d Origin = Eigen::Vector3d::Zero();
  double Scale = 1.0;

  Eigen::Vector3d ToNormalized(const Eigen::Vector3d& world) const { return (world - Origin) / Scale; }
  Eigen::Vector3d ToWorld(const Eigen::Vector3d& normalized) const { return Origin + Scale * normalized; }
};

enum class FrameStatus
{
  Ok,
  NoFinitePoint,
  Coincident, // all finite points coincide: the bounding box has diagonal 0
  TooLarge,   // the bounding-box diagonal overflows a double
};

/// The frame of the finite points among `points`: Origin their centroid, Scale the diagonal of their bounding
/// box. Otherwise the reason, with `error` set and `frame` the identity; `largest` is the finite point of largest
/// magnitude (-1 without one).
FrameStatus FrameOf(const std::vector<Eigen::Vector3d>& points, NormalizedFrame& frame, std::string& error,
  int* largest = nullptr);

/// `points` mapped into (ToNormalized) or out of (ToWorld) the frame, in place.
void ToNormalized(const NormalizedFrame& frame, std::vector<Eigen::Vector3d>& points);
void ToWorld(const NormalizedFrame& frame, std::vector<Eigen::Vector3d>& points);

} // namespace cm
