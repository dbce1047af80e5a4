#include "TestSurfaces.h"

#include <cmath>
#include <random>

namespace cmtest
{

cm::SurfaceMesh TorusOfRevolution(double R, double r, int nu, int nv, double jitter)
{
  cm::SurfaceMesh mesh;
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  const double du = 2.0 * M_PI / nu, dv = 2.0 * M_PI / nv;
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const double u = (i + (jitter > 0 ? offset(random) : 0.0)) * du;
      const double v = (j + (jitter > 0 ? offset(random) : 0.0)) * dv;
      mesh.Points.emplace_back(
        (R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  }
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      // (u, v) is a positively oriented chart for the outward normal.
      mesh.Faces.Add({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      mesh.Faces.Add({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return mesh;
}

cm::SurfaceMesh Inverted(const cm::SurfaceMesh& mesh, const Eigen::Vector3d& centre)
{
  cm::SurfaceMesh out = mesh;
  for (auto& p : out.Points)
  {
    const Eigen::Vector3d d = p - centre;
    p = centre + d / d.squaredNorm();
  }
  return out;
}

} // namespace cmtest
