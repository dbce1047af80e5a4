#include "TetPointLocation.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cm
{

MappedTetLocator::MappedTetLocator(const TetrahedralMesh& tets,
  const std::vector<std::array<Eigen::Vector3d, 4>>& cornerImages, const Eigen::Vector3d& low,
  const Eigen::Vector3d& high)
  : Tets(tets)
  , GridLow(low)
  , GridHigh(high)
{
  const int numTets = static_cast<int>(tets.Tetrahedra.size());
  // About four tetrahedra per cell.
  this->CellsPerAxis = std::max(4, static_cast<int>(std::cbrt(static_cast<double>(numTets) / 4.0)));
  this->CellSize = (high - low) / this->CellsPerAxis;
  this->Buckets.resize(static_cast<size_t>(this->CellsPerAxis) * this->CellsPerAxis * this->CellsPerAxis);
  this->Images.resize(numTets);
  for (int t = 0; t < numTets; ++t)
  {
    const auto& corner = cornerImages[t];
    Image& image = this->Images[t];
    image.Origin = corner[0];
    Eigen::Matrix3d frame;
    for (int k = 1; k < 4; ++k)
    {
      frame.col(k - 1) = corner[k] - corner[0];
    }
    image.Inverse = frame.inverse();
    image.Low = image.High = corner[0];
    for (int k = 1; k < 4; ++k)
    {
      image.Low = image.Low.cwiseMin(corner[k]);
      image.High = image.High.cwiseMax(corner[k]);
    }
    if (!image.Inverse.allFinite())
    {
      continue;
    }
    for (int a = this->CellOf(image.Low, 0); a <= this->CellOf(image.High, 0); ++a)
    {
      for (int b = this->CellOf(image.Low, 1); b <= this->CellOf(image.High, 1); ++b)
      {
        for (int c = this->CellOf(image.Low, 2); c <= this->CellOf(image.High, 2); ++c)
        {
          this->Buckets[this->Bucket(a, b, c)].push_back(t);
        }
      }
    }
  }
}

int MappedTetLocator::CellOf(const Eigen::Vector3d& p, int axis) const
{
  return std::clamp(static_cast<int>(std::floor((p[axis] - this->GridLow[axis]) / this->CellSize[axis])), 0,
    this->CellsPerAxis - 1);
}

size_t MappedTetLocator::Bucket(int a, int b, int c) const
{
  return (static_cast<size_t>(c) * this->CellsPerAxis + b) * this->CellsPerAxis + a;
}

double MappedTetLocator::Locate(const Eigen::Vector3d& p, Eigen::Vector3d& position) const
{
  double best = -std::numeric_limits<double>::infinity();
  for (int t : this->Buckets[this->Bucket(this->CellOf(p, 0), this->CellOf(p, 1), this->CellOf(p, 2))])
  {
    const Image& image = this->Images[t];
    if ((p.array() < image.Low.array() - 1e-12).any() || (p.array() > image.High.array() + 1e-12).any())
    {
      continue;
    }
    const Eigen::Vector3d l = image.Inverse * (p - image.Origin);
    const double smallest = std::min({ 1.0 - l.sum(), l[0], l[1], l[2] });
    if (smallest > best)
    {
      best = smallest;
      const auto& tet = this->Tets.Tetrahedra[t];
      position = (1.0 - l.sum()) * this->Tets.Points[tet[0]] + l[0] * this->Tets.Points[tet[1]] +
        l[1] * this->Tets.Points[tet[2]] + l[2] * this->Tets.Points[tet[3]];
    }
  }
  return best;
}

} // namespace cm
