// The shared steps of the boundary-aligned quads (BoundaryQuadsSteps.h). Pure C++ (Eigen).
#include "BoundaryQuadsSteps.h"
#include "QuadMeshing.h"

#include "SparseCholesky.h"

namespace cm
{
namespace boundaryquads
{

DirichletSolver::DirichletSolver(const Eigen::SparseMatrix<double>& laplacian, const std::vector<char>& fixed)
  : Index(fixed.size(), -1)
{
  for (size_t v = 0; v < fixed.size(); ++v)
  {
    if (!fixed[v])
    {
      this->Index[v] = this->Free++;
    }
  }
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(laplacian.nonZeros());
  for (int c = 0; c < laplacian.outerSize(); ++c)
  {
    for (Eigen::SparseMatrix<double>::InnerIterator it(laplacian, c); it; ++it)
    {
      const int r = static_cast<int>(it.row());
      if (this->Index[r] < 0)
      {
        continue;
      }
      if (this->Index[c] >= 0)
      {
        triplets.emplace_back(this->Index[r], this->Index[c], it.value());
      }
      else
      {
        this->Coupling.emplace_back(this->Index[r], c, it.value());
      }
    }
  }
  if (this->Free > 0)
  {
    Eigen::SparseMatrix<double> a(this->Free, this->Free);
    a.setFromTriplets(triplets.begin(), triplets.end());
    this->Cholesky = std::make_unique<SparseCholesky>(a);
  }
}

DirichletSolver::~DirichletSolver() = default;

bool DirichletSolver::ok() const
{
  return this->Free == 0 || this->Cholesky->ok();
}

Eigen::VectorXd DirichletSolver::Solve(const Eigen::VectorXd& values, const Eigen::VectorXd* source) const
{
  Eigen::VectorXd x = values;
  if (this->Free == 0)
  {
    return x;
  }
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(this->Free);
  for (const auto& [row, column, value] : this->Coupling)
  {
    rhs[row] -= value * values[column];
  }
  for (size_t v = 0; source && v < this->Index.size(); ++v)
  {
    if (this->Index[v] >= 0)
    {
      rhs[this->Index[v]] += (*source)[v];
    }
  }
  const Eigen::VectorXd solution = this->Cholesky->Solve(rhs);
  for (size_t v = 0; v < this->Index.size(); ++v)
  {
    if (this->Index[v] >= 0)
    {
      x[v] = solution[this->Index[v]];
    }
  }
  return x;
}

bool SolveFixed(const Eigen::SparseMatrix<double>& laplacian, const std::vector<char>& fixed,
  const Eigen::VectorXd& values, const Eigen::VectorXd* source, Eigen::VectorXd& x, std::string& error)
{
  const DirichletSolver solver(laplacian, fixed);
  if (!solver.ok())
  {
    error = "the cotan Laplacian with the boundary conditions could not be factored (not positive definite)";
    return false;
  }
  x = solver.Solve(values, source);
  return true;
}

/// h along the oriented vertex pair a → b (edges are oriented low → high).
double Along(const MeshTopology& topology, const Eigen::VectorXd& h, int a, int b)
{
  const int e = topology.FindEdge(a, b);
  return a < b ? h[e] : -h[e];
}

int BoundaryFace(const MeshTopology& topology, int a, int b)
{
  return topology.GetEdgeSide(topology.FindEdge(a, b), 0).Face;
}

double SegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

std::vector<double> LoopArc(const SurfaceMesh& mesh, const std::vector<int>& loop)
{
  const size_t n = loop.size();
  std::vector<double> arc(n + 1, 0.0);
  for (size_t k = 0; k < n; ++k)
  {
    arc[k + 1] = arc[k] + (mesh.Points[loop[(k + 1) % n]] - mesh.Points[loop[k]]).norm();
  }
  return arc;
}

double GridStep(const SurfaceMesh& mesh, const BoundaryQuadOptions& options)
{
  const double quads = options.Counts[0] > 0 && options.Counts[1] > 0
    ? double(options.Counts[0]) * options.Counts[1]
    : double(std::max(1, options.TargetQuadCount));
  return std::sqrt(SurfaceArea(mesh) / quads);
}

double PathLength(const SurfaceMesh& mesh, const std::vector<int>& path)
{
  double length = 0.0;
  for (size_t k = 0; k + 1 < path.size(); ++k)
  {
    length += (mesh.Points[path[k + 1]] - mesh.Points[path[k]]).norm();
  }
  return length;
}

/// Loop vertices from position `from` to position `to` (inclusive), cyclically.
std::vector<int> LoopPath(const std::vector<int>& loop, int from, int to)
{
  const int n = static_cast<int>(loop.size());
  std::vector<int> path{ loop[from] };
  for (int k = from; k != to;)
  {
    k = (k + 1) % n;
    path.push_back(loop[k]);
  }
  return path;
}

/// Image triangles (u, v) of the faces, v lifted per face along h when `h` is given (the annulus), with copies
/// shifted by ±1 in v where they overlap the unit square; counts the flipped ones.
std::vector<ImageTriangle> ImageTriangles(const MeshTopology& topology, const std::vector<Eigen::Vector2d>& map,
  const Eigen::VectorXd* h, int& flipped)
{
  std::vector<ImageTriangle> triangles;
  triangles.reserve(topology.NumberOfFaces());
  flipped = 0;
  const FaceList& faces = topology.GetFaces();
  for (int f = 0; f < faces.Size(); ++f)
  {
    const int* v = faces.Begin(f);
    ImageTriangle t{ { map[v[0]], map[v[1]], map[v[2]] }, f };
    if (h)
    {
      t.P[1].y() = t.P[0].y() + topology.FaceEdgeSign(f, 0) * (*h)[topology.FaceEdge(f, 0)];
      t.P[2].y() = t.P[1].y() + topology.FaceEdgeSign(f, 1) * (*h)[topology.FaceEdge(f, 1)];
    }
    if (!(Cross2(t.P[1] - t.P[0], t.P[2] - t.P[0]) > 0.0))
    {
      ++flipped;
    }
    if (!h)
    {
      triangles.push_back(t);
      continue;
    }
    const double lo = std::min({ t.P[0].y(), t.P[1].y(), t.P[2].y() });
    const double hi = std::max({ t.P[0].y(), t.P[1].y(), t.P[2].y() });
    for (int shift = -1; shift <= 1; ++shift)
    {
      if (hi + shift >= 0.0 && lo + shift <= 1.0)
      {
        ImageTriangle s = t;
        for (auto& p : s.P)
        {
          p.y() += shift;
        }
        triangles.push_back(s);
      }
    }
  }
  return triangles;
}

void MarkUnused(const MeshTopology& topology, std::vector<char>& fixed)
{
  for (int v = 0; v < topology.NumberOfVertices(); ++v)
  {
    if (!topology.IsVertexUsed(v))
    {
      fixed[v] = 1;
    }
  }
}

} // namespace boundaryquads
} // namespace cm
