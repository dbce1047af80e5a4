#include "CotanOperators.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace cm
{

Eigen::VectorXd CotanWeights(const MeshTopology& topology, const std::vector<Eigen::Vector3d>& points)
{
  Eigen::VectorXd weights = Eigen::VectorXd::Zero(topology.NumberOfEdges());
  const FaceList& faces = topology.GetFaces();
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      // Corner opposite the side c → c+1.
      const Eigen::Vector3d& apex = points[faces.Vertex(f, (c + 2) % 3)];
      const Eigen::Vector3d u = points[faces.Vertex(f, c)] - apex;
      const Eigen::Vector3d v = points[faces.Vertex(f, (c + 1) % 3)] - apex;
      weights[topology.FaceEdge(f, c)] += 0.5 * u.dot(v) / u.cross(v).norm();
    }
  }
  return weights;
}

Eigen::SparseMatrix<double> CotanLaplacian(const MeshTopology& topology, const Eigen::VectorXd& weights)
{
  const int n = topology.NumberOfVertices();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(4 * topology.NumberOfEdges());
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    const int a = topology.EdgeVertices(e)[0], b = topology.EdgeVertices(e)[1];
    const double w = weights[e];
    entries.emplace_back(a, a, w);
    entries.emplace_back(b, b, w);
    entries.emplace_back(a, b, -w);
    entries.emplace_back(b, a, -w);
  }
  Eigen::SparseMatrix<double> laplacian(n, n);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  return laplacian;
}

Eigen::MatrixXd CotanCodifferential(
  const MeshTopology& topology, const Eigen::VectorXd& weights, const Eigen::MatrixXd& forms)
{
  Eigen::MatrixXd divergence = Eigen::MatrixXd::Zero(topology.NumberOfVertices(), forms.cols());
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    const auto& ev = topology.EdgeVertices(e);
    divergence.row(ev[1]) += weights[e] * forms.row(e);
    divergence.row(ev[0]) -= weights[e] * forms.row(e);
  }
  return divergence;
}

Eigen::VectorXd MaxFaceCirculation(const MeshTopology& topology, const Eigen::MatrixXd& forms)
{
  Eigen::VectorXd worst = Eigen::VectorXd::Zero(forms.cols());
  const FaceList& faces = topology.GetFaces();
  for (int k = 0; k < forms.cols(); ++k)
  {
    for (int f = 0; f < topology.NumberOfFaces(); ++f)
    {
      double sum = 0.0;
      for (int c = 0; c < faces.Degree(f); ++c)
      {
        sum += topology.FaceEdgeSign(f, c) * forms(topology.FaceEdge(f, c), k);
      }
      worst[k] = std::max(worst[k], std::abs(sum));
    }
  }
  return worst;
}

Eigen::SparseMatrix<double> ReducedCotanLaplacian(
  const MeshTopology& topology, const Eigen::VectorXd& weights, const std::vector<int>& unknown, int numUnknowns)
{
  // Assembled column by column from the vertex-edge adjacency (no triplet sort): column j of vertex v holds
  // Σ w at the diagonal and −w_e at each unknown neighbour.
  Eigen::SparseMatrix<double> laplacian(numUnknowns, numUnknowns);
  Eigen::VectorXi perColumn = Eigen::VectorXi::Zero(numUnknowns);
  for (int v = 0; v < topology.NumberOfVertices(); ++v)
  {
    if (unknown[v] >= 0)
    {
      perColumn[unknown[v]] = topology.VertexDegree(v) + 1;
    }
  }
  laplacian.reserve(perColumn);
  std::vector<std::pair<int, double>> column;
  for (int v = 0; v < topology.NumberOfVertices(); ++v)
  {
    const int j = unknown[v];
    if (j < 0)
    {
      continue;
    }
    column.clear();
    double diagonal = 0.0;
    for (int i = 0; i < topology.VertexDegree(v); ++i)
    {
      const int e = topology.VertexEdge(v, i);
      const auto& ev = topology.EdgeVertices(e);
      const int w = unknown[ev[0] == v ? ev[1] : ev[0]];
      diagonal += weights[e];
      if (w >= 0)
      {
        column.emplace_back(w, -weights[e]);
      }
    }
    column.emplace_back(j, diagonal);
    std::sort(column.begin(), column.end());
    for (const auto& [row, value] : column)
    {
      laplacian.insert(row, j) = value;
    }
  }
  laplacian.makeCompressed();
  return laplacian;
}

Eigen::Vector3d FaceVector(const MeshTopology& topology, const std::vector<Eigen::Vector3d>& points, int f,
  const Eigen::VectorXd& form)
{
  const FaceList& faces = topology.GetFaces();
  const Eigen::Vector3d& p0 = points[faces.Vertex(f, 0)];
  const Eigen::Vector3d e1 = points[faces.Vertex(f, 1)] - p0;
  const Eigen::Vector3d e2 = points[faces.Vertex(f, 2)] - p0;
  // Values of the local potential: u1 = α(0→1), u2 = −α(2→0).
  const double u1 = topology.FaceEdgeSign(f, 0) * form[topology.FaceEdge(f, 0)];
  const double u2 = -topology.FaceEdgeSign(f, 2) * form[topology.FaceEdge(f, 2)];
  // Solve v·e1 = u1, v·e2 = u2 with v in the face plane.
  const Eigen::Vector3d n = e1.cross(e2);
  const double n2 = n.squaredNorm();
  return (u1 * e2.cross(n) + u2 * n.cross(e1)) / n2;
}

} // namespace cm
