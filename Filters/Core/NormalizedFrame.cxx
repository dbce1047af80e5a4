#include "NormalizedFrame.h"

#include <cmath>
#include <limits>

namespace cm
{

FrameStatus FrameOf(const std::vector<Eigen::Vector3d>& points, NormalizedFrame& frame, std::string& error, int* largest)
{
  frame = NormalizedFrame();
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Vector3d low = Eigen::Vector3d::Constant(inf), high = Eigen::Vector3d::Constant(-inf);
  int count = 0, biggest = -1;
  double biggestMagnitude = -1.0;
  for (size_t v = 0; v < points.size(); ++v)
  {
    const Eigen::Vector3d& p = points[v];
    if (!p.allFinite())
    {
      continue;
    }
    ++count;
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
    const double magnitude = p.cwiseAbs().maxCoeff();
    if (magnitude > biggestMagnitude)
    {
      biggestMagnitude = magnitude;
      biggest = static_cast<int>(v);
    }
  }
  if (largest)
  {
    *largest = biggest;
  }
  if (count == 0)
  {
    error = "no point has finite coordinates";
    return FrameStatus::NoFinitePoint;
  }
  // Half-extents cannot overflow where the extents (high - low, up to 2 x 1.8e308) can.
  const Eigen::Vector3d centre = 0.5 * low + 0.5 * high;
  const Eigen::Vector3d halfExtent = 0.5 * high - 0.5 * low;
  const double halfDiagonal = std::hypot(halfExtent.x(), halfExtent.y(), halfExtent.z());
  if (!(halfDiagonal <= std::numeric_limits<double>::max() / 2))
  {
    error = "the coordinates are too large to normalize (the bounding-box diagonal overflows a double)";
    return FrameStatus::TooLarge;
  }
  if (!(halfDiagonal > 0.0))
  {
    error = "all points coincide (the bounding box has diagonal 0)";
    return FrameStatus::Coincident;
  }
  frame.Scale = 2.0 * halfDiagonal;
  // The centroid as the box centre plus the mean offset from it: the offsets are bounded by the diagonal, so the
  // sum cannot overflow.
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points)
  {
    if (p.allFinite())
    {
      offset += (p - centre) / frame.Scale;
    }
  }
  frame.Origin = centre + (offset / count) * frame.Scale;
  return FrameStatus::Ok;
}

void ToNormalized(const NormalizedFrame& frame, std::vector<Eigen::Vector3d>& points)
{
  for (Eigen::Vector3d& p : points)
  {
    p = frame.ToNormalized(p);
  }
}

void ToWorld(const NormalizedFrame& frame, std::vector<Eigen::Vector3d>& points)
{
  for (Eigen::Vector3d& p : points)
  {
    p = frame.ToWorld(p);
  }
}

} // namespace cm
