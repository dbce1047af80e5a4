#include "DoubleCover.h"

#include "CotanOperators.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include <map>

namespace cm
{

namespace
{

// An interior edge with both ends on the boundary (a chord) would be shared by four faces of the double (its
// mirror is itself): it is split at its midpoint, which is an interior vertex. Returns the refined first sheet with
// per face its input face and per vertex its input vertex (−1 for a midpoint).
SurfaceMesh SplitChords(const SurfaceMesh& mesh, const MeshTopology& topology, const std::vector<char>& onBoundary,
  std::vector<int>& inputFace, std::vector<int>& inputVertex)
{
  SurfaceMesh refined;
  refined.Points = mesh.Points;
  inputVertex.resize(mesh.NumberOfPoints());
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    inputVertex[v] = v;
  }
  std::map<int, int> midpoint; // chord edge → its midpoint vertex
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    const auto& ends = topology.EdgeVertices(e);
    if (onBoundary[ends[0]] && onBoundary[ends[1]] && topology.LeftFace(e) >= 0 && topology.RightFace(e) >= 0)
    {
      midpoint[e] = refined.NumberOfPoints();
      refined.Points.push_back(0.5 * (mesh.Points[ends[0]] + mesh.Points[ends[1]]));
      inputVertex.push_back(-1);
    }
  }
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    // Fan the face from its corners and the midpoints of its chords, in order: a triangle with k split edges
    // becomes k + 1 triangles, all in its plane.
    const int* t = mesh.Faces.Begin(f);
    std::vector<int> polygon;
    for (int c = 0; c < 3; ++c)
    {
      polygon.push_back(t[c]);
      const auto it = midpoint.find(topology.FaceEdge(f, c));
      if (it != midpoint.end())
      {
        polygon.push_back(it->second);
      }
    }
    if (polygon.size() == 3)
    {
      refined.Faces.Add({ t[0], t[1], t[2] });
      inputFace.push_back(f);
      continue;
    }
    // Fan from a midpoint: every triangle then has an interior vertex, so no chord is left.
    int apex = 0;
    while (inputVertex[polygon[apex]] >= 0)
    {
      ++apex;
    }
    const int n = static_cast<int>(polygon.size());
    for (int k = 1; k + 1 < n; ++k)
    {
      refined.Faces.Add({ polygon[apex], polygon[(apex + k) % n], polygon[(apex + k + 1) % n] });
      inputFace.push_back(f);
    }
  }
  return refined;
}

} // namespace

DoubleCover BuildDoubleCover(const SurfaceMesh& mesh, const MeshTopology& topology)
{
  DoubleCover result;
  std::vector<char> onBoundary(mesh.NumberOfPoints(), 0);
  for (const auto& loop : topology.BoundaryLoops())
  {
    for (int v : loop)
    {
      onBoundary[v] = 1;
    }
  }
  const SurfaceMesh sheet = SplitChords(mesh, topology, onBoundary, result.InputFace, result.InputVertex);
  const int nv = sheet.NumberOfPoints(), nf = sheet.NumberOfFaces();
  result.Mesh.Points = sheet.Points;
  std::vector<int> mirror(nv);
  std::vector<char> used(nv, 0);
  for (int f = 0; f < nf; ++f)
  {
    const int* t = sheet.Faces.Begin(f);
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
  }
  for (int v = 0; v < nv; ++v)
  {
    const bool boundary = v < mesh.NumberOfPoints() && onBoundary[v];
    mirror[v] = v;
    if (!boundary && used[v])
    {
      mirror[v] = static_cast<int>(result.Mesh.Points.size());
      result.Mesh.Points.push_back(sheet.Points[v]);
      result.InputVertex.push_back(result.InputVertex[v]);
    }
  }
  for (int f = 0; f < nf; ++f)
  {
    const int* t = sheet.Faces.Begin(f);
    result.Mesh.Faces.Add({ t[0], t[1], t[2] });
  }
  for (int f = 0; f < nf; ++f)
  {
    const int* t = sheet.Faces.Begin(f);
    result.Mesh.Faces.Add({ mirror[t[0]], mirror[t[2]], mirror[t[1]] }); // reversed: the mirror's orientation
    result.InputFace.push_back(result.InputFace[f]);
  }
  result.FirstSheetVertices = nv;
  result.FirstSheetFaces = nf;
  result.Involution.resize(result.Mesh.NumberOfPoints());
  for (int v = 0; v < nv; ++v)
  {
    result.Involution[v] = mirror[v];
    result.Involution[mirror[v]] = v;
  }
  return result;
}

namespace
{

/// On a planar domain: the basis change that makes V_k = Im ∫ζ_k equal 1 on loop k + 1 and 0 on every other loop
/// (the harmonic measures). V is integrated along a breadth-first tree of the first sheet from loop 0 (on the double
/// V is multivalued: a path through the mirror sheet would add a period); false when the loop values are singular
/// (not a planar domain's forms).
bool HarmonicMeasureChange(const DoubleCover& cover, const MeshTopology& topology, const Eigen::MatrixXd& imag,
  const std::vector<std::vector<int>>& loops, Eigen::MatrixXd& change)
{
  const int g = static_cast<int>(imag.cols()), first = cover.FirstSheetVertices;
  Eigen::MatrixXd V = Eigen::MatrixXd::Zero(first, g);
  std::vector<char> reached(first, 0);
  std::vector<int> queue{ loops[0][0] };
  reached[loops[0][0]] = 1;
  for (size_t next = 0; next < queue.size(); ++next)
  {
    const int v = queue[next];
    for (int i = 0; i < topology.VertexDegree(v); ++i)
    {
      const int e = topology.VertexEdge(v, i);
      const int lo = topology.EdgeVertices(e)[0], hi = topology.EdgeVertices(e)[1], w = lo == v ? hi : lo;
      if (w < first && !reached[w])
      {
        V.row(w) = V.row(v) + (lo == v ? 1.0 : -1.0) * imag.row(e);
        reached[w] = 1;
        queue.push_back(w);
      }
    }
  }
  Eigen::MatrixXd M(g, g); // M(j, k) = V_k on loop j + 1
  for (int j = 0; j < g; ++j)
  {
    M.row(j) = V.row(loops[j + 1][0]) - V.row(loops[0][0]);
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(M);
  if (lu.rank() < g)
  {
    return false;
  }
  change = lu.inverse(); // V·change has the loop values M·change = I
  return true;
}

} // namespace

bool ComputeSymmetricForms(const DoubleCover& cover, const MeshTopology& topology, const HolomorphicForms& forms,
  const std::vector<std::vector<int>>& boundaryLoops, SymmetricForms& result, std::string& error)
{
  result = SymmetricForms();
  const Eigen::MatrixXd& harmonic = forms.Harmonic;
  const int edges = topology.NumberOfEdges(), dimension = static_cast<int>(harmonic.cols()), g = dimension / 2;
  // σ on the edges: e = (lo, hi) to the edge (σ lo, σ hi), with the sign of its orientation.
  std::vector<int> image(edges, -1), sign(edges, 1);
  std::vector<char> fixed(edges, 0);
  for (int e = 0; e < edges; ++e)
  {
    const int lo = topology.EdgeVertices(e)[0], hi = topology.EdgeVertices(e)[1];
    const int a = cover.Involution[lo], b = cover.Involution[hi];
    image[e] = topology.FindEdge(a, b);
    if (image[e] < 0)
    {
      error = "the involution does not map edge " + std::to_string(lo) + "-" + std::to_string(hi) + " to an edge";
      return false;
    }
    sign[e] = topology.EdgeVertices(image[e])[0] == a ? 1 : -1;
    fixed[e] = a == lo && b == hi; // a boundary edge
  }
  auto pullback = [&](const Eigen::MatrixXd& h) {
    Eigen::MatrixXd pulled(h.rows(), h.cols());
    for (int e = 0; e < edges; ++e)
    {
      pulled.row(e) = sign[e] * h.row(image[e]);
    }
    return pulled;
  };
  const Eigen::MatrixXd pulled = pullback(harmonic);
  const Eigen::MatrixXd S = (harmonic.transpose() * harmonic).ldlt().solve(harmonic.transpose() * pulled);
  result.InvarianceResidual = (harmonic * S - pulled).norm() / std::max(pulled.norm(), 1e-300);
  // The symmetric part P = (I + S) / 2 and an orthonormal basis of its range in the cotan inner product.
  const Eigen::VectorXd weights = CotanWeights(topology, cover.Mesh.Points);
  const Eigen::MatrixXd P = 0.5 * (Eigen::MatrixXd::Identity(dimension, dimension) + S);
  const Eigen::MatrixXd HP = harmonic * P;
  const Eigen::MatrixXd K = HP.transpose() * weights.asDiagonal() * HP;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(0.5 * (K + K.transpose()));
  const Eigen::VectorXd lambda = eigen.eigenvalues(); // ascending
  result.DroppedEigenvalue = g > 0 ? lambda[g - 1] / std::max(lambda[dimension - 1], 1e-300) : 0.0;
  if (g < 1 || !(lambda[g] > 1e-6 * lambda[dimension - 1]) || result.DroppedEigenvalue > 1e-6)
  {
    error = "the symmetric forms of the double do not span its genus (" + std::to_string(g) + ")";
    return false;
  }
  result.Coefficients.resize(dimension, g);
  for (int k = 0; k < g; ++k)
  {
    const int column = dimension - 1 - k; // the largest first
    result.Coefficients.col(k) = P * eigen.eigenvectors().col(column) / std::sqrt(lambda[column]);
  }
  result.Real = harmonic * result.Coefficients;
  result.Imag = harmonic * (forms.LambdaT * result.Coefficients);
  Eigen::MatrixXd change;
  if (static_cast<int>(boundaryLoops.size()) == g + 1 &&
    HarmonicMeasureChange(cover, topology, result.Imag, boundaryLoops, change))
  {
    result.HarmonicMeasureBasis = true;
    result.Coefficients = result.Coefficients * change;
    result.Real = result.Real * change; // the forms are linear in their coefficients
    result.Imag = result.Imag * change;
  }
  const Eigen::MatrixXd realPulled = pullback(result.Real), imagPulled = pullback(result.Imag);
  for (int k = 0; k < g; ++k)
  {
    const double re = std::max(result.Real.col(k).cwiseAbs().maxCoeff(), 1e-300);
    const double im = std::max(result.Imag.col(k).cwiseAbs().maxCoeff(), 1e-300);
    result.SymmetryResidual = std::max({ result.SymmetryResidual,
      (realPulled.col(k) - result.Real.col(k)).cwiseAbs().maxCoeff() / re,
      (imagPulled.col(k) + result.Imag.col(k)).cwiseAbs().maxCoeff() / im });
    for (int e = 0; e < edges; ++e)
    {
      result.BoundaryLeafResidual =
        std::max(result.BoundaryLeafResidual, fixed[e] ? std::abs(result.Imag(e, k)) / im : 0.0);
    }
    result.Zeros.push_back(ZerosOfForm(topology, result.Real.col(k)));
    result.InteriorZeroOrder.push_back(0);
    result.BoundaryZeroOrder.push_back(0);
    for (const Zero& z : result.Zeros.back())
    {
      const bool fixedPoint = cover.Involution[z.Vertex] == z.Vertex;
      result.InteriorZeroOrder.back() += !fixedPoint && z.Vertex < cover.FirstSheetVertices ? z.Order : 0;
      result.BoundaryZeroOrder.back() += fixedPoint ? z.Order : 0;
    }
  }
  return true;
}

} // namespace cm
