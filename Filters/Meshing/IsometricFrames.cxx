#include "IsometricFrames.h"

#include <cmath>

namespace cm
{

IsometricFrames::IsometricFrames(const FaceList& faces, const std::vector<Eigen::Vector3d>& points)
{
  const int numFaces = faces.Size();
  this->FrameInverse.resize(numFaces);
  this->Side.resize(numFaces);
  this->HalfCot.resize(numFaces);
  this->Area.resize(numFaces);
  for (int f = 0; f < numFaces; ++f)
  {
    const Eigen::Vector3d& p0 = points[faces.Vertex(f, 0)];
    const Eigen::Vector3d a = points[faces.Vertex(f, 1)] - p0, b = points[faces.Vertex(f, 2)] - p0;
    const double l = a.norm();
    const Eigen::Vector2d x1(l, 0.0), x2(a.dot(b) / l, a.cross(b).norm() / l);
    Eigen::Matrix2d frame;
    frame << x1, x2;
    this->FrameInverse[f] = frame.inverse();
    this->Side[f] = { x1, x2 - x1, -x2 };
    this->Area[f] = 0.5 * l * x2.y();
    for (int c = 0; c < 3; ++c)
    {
      // The corner opposite side c is c + 2; its edges are −side(c + 2) and side(c + 1).
      const Eigen::Vector2d u = -this->Side[f][(c + 2) % 3], v = this->Side[f][(c + 1) % 3];
      this->HalfCot[f][c] = 0.5 * u.dot(v) / std::abs(u.x() * v.y() - u.y() * v.x());
    }
  }
}

std::vector<double> BalancedScales(const std::vector<double>& determinants, const std::vector<double>& area,
  double balance)
{
  std::vector<double> sigma(determinants.size());
  double chartArea = 0.0, weighted = 0.0;
  for (size_t f = 0; f < determinants.size(); ++f)
  {
    sigma[f] = std::pow(determinants[f], 0.5 * (1.0 - balance));
    chartArea += determinants[f] * area[f];
    weighted += sigma[f] * sigma[f] * area[f];
  }
  for (double& s : sigma)
  {
    s *= std::sqrt(chartArea / weighted);
  }
  return sigma;
}

} // namespace cm
