#include "IntrinsicTriangulation.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <sstream>
#include <stdexcept>
#include <string>

namespace cm
{

namespace
{

/// Area of a triangle with side lengths a, b, c by Kahan's stable form of Heron's formula (sides sorted
/// a ≥ b ≥ c; the parentheses matter). 0 when rounding breaks the triangle inequality.
double TriangleArea(double a, double b, double c)
{
  if (a < b)
  {
    std::swap(a, b);
  }
  if (a < c)
  {
    std::swap(a, c);
  }
  if (b < c)
  {
    std::swap(b, c);
  }
  const double product = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return product > 0.0 ? 0.25 * std::sqrt(product) : 0.0;
}

/// Sorts terms by input edge, adds coefficients of equal edges and drops zeros.
void Normalize(std::vector<IntrinsicTriangulation::ChainTerm>& terms)
{
  std::sort(terms.begin(), terms.end());
  size_t out = 0;
  for (size_t i = 0; i < terms.size();)
  {
    const int edge = terms[i].first;
    int sum = 0;
    for (; i < terms.size() && terms[i].first == edge; ++i)
    {
      sum += terms[i].second;
    }
    if (sum != 0)
    {
      terms[out++] = { edge, sum };
    }
  }
  terms.resize(out);
}

} // namespace

IntrinsicTriangulation::IntrinsicTriangulation(
  const MeshTopology& topology, const std::vector<Eigen::Vector3d>& points)
{
  if (static_cast<int>(points.size()) < topology.NumberOfVertices())
  {
    throw std::invalid_argument("fewer points than vertices");
  }
  this->Lengths.resize(topology.NumberOfEdges());
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    const auto& ev = topology.EdgeVertices(e);
    this->Lengths[e] = (points[ev[1]] - points[ev[0]]).norm();
  }
  this->Build(topology);
}

IntrinsicTriangulation::IntrinsicTriangulation(const MeshTopology& topology, const Eigen::VectorXd& edgeLengths)
{
  if (edgeLengths.size() != topology.NumberOfEdges())
  {
    throw std::invalid_argument("expected one length per edge");
  }
  this->Lengths.assign(edgeLengths.data(), edgeLengths.data() + edgeLengths.size());
  this->Build(topology);
}

void IntrinsicTriangulation::Build(const MeshTopology& topology)
{
  this->NumVertices = topology.NumberOfVertices();
  this->NumInputEdges = topology.NumberOfEdges();
  const int numEdges = topology.NumberOfEdges();
  const FaceList& faces = topology.GetFaces();
  for (int e = 0; e < numEdges; ++e)
  {
    const int sides = topology.NumberOfEdgeSides(e);
    const auto& ev = topology.EdgeVertices(e);
    if (sides > 2)
    {
      throw std::invalid_argument("non-manifold edge " + std::to_string(ev[0]) + "-" + std::to_string(ev[1]));
    }
    if (sides == 2 && topology.GetEdgeSide(e, 0).Forward == topology.GetEdgeSide(e, 1).Forward)
    {
      throw std::invalid_argument(
        "faces on both sides of edge " + std::to_string(ev[0]) + "-" + std::to_string(ev[1]) + " are not consistently oriented");
    }
  }
  this->NextHalfedge.assign(2 * numEdges, -1);
  this->HalfedgeFace.assign(2 * numEdges, -1);
  this->TailVertex.resize(2 * numEdges);
  for (int e = 0; e < numEdges; ++e)
  {
    this->TailVertex[2 * e] = topology.EdgeVertices(e)[0];
    this->TailVertex[2 * e + 1] = topology.EdgeVertices(e)[1];
  }
  this->FaceHalfedges.resize(topology.NumberOfFaces());
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    if (faces.Degree(f) != 3)
    {
      throw std::invalid_argument("face " + std::to_string(f) + " is not a triangle");
    }
    int h[3];
    for (int c = 0; c < 3; ++c)
    {
      // The side c → c+1 runs low→high along halfedge 2e, high→low along 2e + 1.
      h[c] = 2 * topology.FaceEdge(f, c) + (topology.FaceEdgeSign(f, c) > 0 ? 0 : 1);
    }
    for (int c = 0; c < 3; ++c)
    {
      this->NextHalfedge[h[c]] = h[(c + 1) % 3];
      this->HalfedgeFace[h[c]] = f;
    }
    this->FaceHalfedges[f] = h[0];
  }
  this->Flipped.assign(numEdges, 0);
  this->Chains.assign(numEdges, {});
}

double IntrinsicTriangulation::OppositeCotan(int h) const
{
  if (this->HalfedgeFace[h] < 0)
  {
    return 0.0;
  }
  const int n = this->Next(h), p = this->Next(n);
  const double a = this->Lengths[Edge(h)], b = this->Lengths[Edge(n)], c = this->Lengths[Edge(p)];
  // cot = cos / sin = ((b² + c² − a²) / 2bc) / (2A / bc).
  return (b * b + c * c - a * a) / (4.0 * TriangleArea(a, b, c));
}

double IntrinsicTriangulation::FaceArea(int f) const
{
  const int h = this->FaceHalfedges[f], n = this->Next(h), p = this->Next(n);
  return TriangleArea(this->Lengths[Edge(h)], this->Lengths[Edge(n)], this->Lengths[Edge(p)]);
}

bool IntrinsicTriangulation::IsDelaunay(int e, double tolerance) const
{
  if (this->IsBoundaryEdge(e))
  {
    return true;
  }
  // α + β > π iff cos α + cos β < 0 (cos decreases on [0, π]): bounded, and right even for degenerate triangles
  // (angle 0 or π), where cotangents are not.
  double cosines = 0.0;
  for (int side = 0; side < 2; ++side)
  {
    const int h = 2 * e + side, n = this->Next(h), p = this->Next(n);
    const double a = this->Lengths[e], b = this->Lengths[Edge(n)], c = this->Lengths[Edge(p)];
    cosines += (b * b + c * c - a * a) / (2.0 * b * c);
  }
  return !(cosines < -tolerance); // NaN (zero lengths) counts as Delaunay: nothing sensible to flip
}

bool IntrinsicTriangulation::FlipLength(int e, double& newLength) const
{
  const int h = 2 * e, t = 2 * e + 1;
  if (this->HalfedgeFace[h] < 0 || this->HalfedgeFace[t] < 0 || this->HalfedgeFace[h] == this->HalfedgeFace[t])
  {
    return false;
  }
  const int h1 = this->Next(h), h2 = this->Next(h1), t1 = this->Next(t), t2 = this->Next(t1);
  // Unfold the quad i, l, j, k: i = (0, 0), j = (a, 0), k above the axis, l below.
  const double a = this->Lengths[e];
  const double ki = this->Lengths[Edge(h2)], jk = this->Lengths[Edge(h1)];
  const double il = this->Lengths[Edge(t1)], lj = this->Lengths[Edge(t2)];
  // x = (a² + b² − c²) / 2a with b² − c² as (b − c)(b + c): no cancellation when a ≪ b ≈ c.
  const double kx = (a * a + (ki - jk) * (ki + jk)) / (2.0 * a), ky = 2.0 * TriangleArea(a, jk, ki) / a;
  const double lx = (a * a + (il - lj) * (il + lj)) / (2.0 * a), ly = -2.0 * TriangleArea(a, lj, il) / a;
  if (!(ky >= 0.0) || !(ly <= 0.0) || !(ky - ly > 0.0))
  {
    return false;
  }
  // The new edge kl must cross ij strictly inside it (the quad is convex at i and j).
  const double crossing = kx + (lx - kx) * (ky / (ky - ly));
  if (!(crossing > 0.0 && crossing < a))
  {
    return false;
  }
  newLength = std::hypot(kx - lx, ky - ly);
  return std::isfinite(newLength) && newLength > 0.0;
}

void IntrinsicTriangulation::AppendHalfedgeChain(int h, int sign, std::vector<ChainTerm>& out) const
{
  const int e = Edge(h);
  const int s = (h & 1) ? -sign : sign;
  if (!this->Flipped[e])
  {
    out.emplace_back(e, s);
    return;
  }
  for (const ChainTerm& term : this->Chains[e])
  {
    out.emplace_back(term.first, s * term.second);
  }
}

bool IntrinsicTriangulation::FlipEdge(int e)
{
  double newLength = 0.0;
  if (!this->FlipLength(e, newLength))
  {
    return false;
  }
  this->ReplaceDiagonal(e, newLength);
  return true;
}

bool IntrinsicTriangulation::PtolemyFlip(int e)
{
  const int h = 2 * e, t = 2 * e + 1;
  if (this->HalfedgeFace[h] < 0 || this->HalfedgeFace[t] < 0 || this->HalfedgeFace[h] == this->HalfedgeFace[t])
  {
    return false;
  }
  const int h1 = this->Next(h), h2 = this->Next(h1), t1 = this->Next(t), t2 = this->Next(t1);
  // Quad i, l, j, k with diagonal ij: |kl| |ij| = |ki| |lj| + |jk| |il|.
  const double newLength = (this->Lengths[Edge(h2)] * this->Lengths[Edge(t2)] +
                             this->Lengths[Edge(h1)] * this->Lengths[Edge(t1)]) / this->Lengths[e];
  if (!(std::isfinite(newLength) && newLength > 0.0))
  {
    return false;
  }
  this->ReplaceDiagonal(e, newLength);
  return true;
}

void IntrinsicTriangulation::ReplaceDiagonal(int e, double newLength)
{
  // Triangles (i, j, k) = (h, h1, h2) and (j, i, l) = (t, t1, t2) become (k, l, j) = (h, t2, h1) and
  // (l, k, i) = (t, h2, t1): the flip rotates the edge inside the quad, the orientation of both faces kept.
  const int h = 2 * e, t = 2 * e + 1;
  const int h1 = this->Next(h), h2 = this->Next(h1), t1 = this->Next(t), t2 = this->Next(t1);
  const int faceA = this->HalfedgeFace[h], faceB = this->HalfedgeFace[t];
  const int k = this->Tail(h2), l = this->Tail(t2);

  // k → l is homotopic (in the quad, a disk) to k → i → l.
  std::vector<ChainTerm> chain;
  this->AppendHalfedgeChain(h2, 1, chain);
  this->AppendHalfedgeChain(t1, 1, chain);
  Normalize(chain);

  this->NextHalfedge[h] = t2;
  this->NextHalfedge[t2] = h1;
  this->NextHalfedge[h1] = h;
  this->NextHalfedge[t] = h2;
  this->NextHalfedge[h2] = t1;
  this->NextHalfedge[t1] = t;
  this->HalfedgeFace[t2] = faceA;
  this->HalfedgeFace[h2] = faceB;
  this->FaceHalfedges[faceA] = h;
  this->FaceHalfedges[faceB] = t;
  this->TailVertex[h] = k;
  this->TailVertex[t] = l;
  this->Lengths[e] = newLength;
  this->Flipped[e] = 1;
  this->Chains[e] = std::move(chain);
}

IntrinsicDelaunayReport IntrinsicTriangulation::FlipToDelaunay(const IntrinsicDelaunayOptions& options)
{
  IntrinsicDelaunayReport report;
  const int numEdges = this->NumberOfEdges();
  const long long maxFlips = options.MaxFlips > 0 ? options.MaxFlips : 50LL * numEdges + 1000;
  std::deque<int> queue;
  std::vector<char> queued(numEdges, 0);
  for (int e = 0; e < numEdges; ++e)
  {
    if (!this->IsBoundaryEdge(e))
    {
      queue.push_back(e);
      queued[e] = 1;
    }
  }
  while (!queue.empty())
  {
    const int e = queue.front();
    queue.pop_front();
    queued[e] = 0;
    if (this->IsDelaunay(e, options.Tolerance) || !this->FlipEdge(e))
    {
      continue;
    }
    if (++report.Flips >= maxFlips)
    {
      report.Converged = false;
      break;
    }
    // The four sides of the quad may have lost their Delaunay property.
    const int h = 2 * e, t = 2 * e + 1;
    for (int side : { this->Next(h), this->Next(this->Next(h)), this->Next(t), this->Next(this->Next(t)) })
    {
      const int edge = Edge(side);
      if (!queued[edge] && !this->IsBoundaryEdge(edge))
      {
        queue.push_back(edge);
        queued[edge] = 1;
      }
    }
  }
  for (int e = 0; e < numEdges; ++e)
  {
    if (!this->IsDelaunay(e, options.Tolerance))
    {
      ++report.NonDelaunayEdges;
      double unused = 0.0;
      report.UnflippableEdges += this->FlipLength(e, unused) ? 0 : 1;
    }
    if (this->Flipped[e])
    {
      report.LongestChain = std::max(report.LongestChain, static_cast<int>(this->Chains[e].size()));
    }
  }
  return report;
}

std::vector<IntrinsicTriangulation::ChainTerm> IntrinsicTriangulation::EdgeChain(int e) const
{
  if (!this->Flipped[e])
  {
    return { { e, 1 } };
  }
  return this->Chains[e];
}

Eigen::SparseMatrix<double> IntrinsicTriangulation::TransferMatrix() const
{
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(this->NumberOfEdges());
  for (int e = 0; e < this->NumberOfEdges(); ++e)
  {
    if (!this->Flipped[e])
    {
      entries.emplace_back(e, e, 1.0);
      continue;
    }
    for (const ChainTerm& term : this->Chains[e])
    {
      entries.emplace_back(e, term.first, static_cast<double>(term.second));
    }
  }
  Eigen::SparseMatrix<double> transfer(this->NumberOfEdges(), this->NumInputEdges);
  transfer.setFromTriplets(entries.begin(), entries.end());
  return transfer;
}

Eigen::MatrixXd IntrinsicTriangulation::Transfer(const Eigen::MatrixXd& forms) const
{
  if (forms.rows() != this->NumInputEdges)
  {
    throw std::invalid_argument("Transfer expects one row per input edge");
  }
  Eigen::MatrixXd out(this->NumberOfEdges(), forms.cols());
  for (int e = 0; e < this->NumberOfEdges(); ++e)
  {
    if (!this->Flipped[e])
    {
      out.row(e) = forms.row(e);
      continue;
    }
    out.row(e).setZero();
    for (const ChainTerm& term : this->Chains[e])
    {
      out.row(e) += term.second * forms.row(term.first);
    }
  }
  return out;
}

Eigen::VectorXd IntrinsicTriangulation::CotanWeights() const
{
  Eigen::VectorXd weights(this->NumberOfEdges());
  for (int e = 0; e < this->NumberOfEdges(); ++e)
  {
    weights[e] = 0.5 * (this->OppositeCotan(2 * e) + this->OppositeCotan(2 * e + 1));
  }
  return weights;
}

Eigen::SparseMatrix<double> IntrinsicTriangulation::Laplacian(const Eigen::VectorXd& weights) const
{
  std::vector<int> all(this->NumVertices);
  for (int v = 0; v < this->NumVertices; ++v)
  {
    all[v] = v;
  }
  return this->ReducedLaplacian(weights, all, this->NumVertices);
}

Eigen::SparseMatrix<double> IntrinsicTriangulation::ReducedLaplacian(
  const Eigen::VectorXd& weights, const std::vector<int>& unknown, int numUnknowns) const
{
  // Column by column from a vertex → edge incidence (no triplet sort); several edges joining the same two vertices
  // add up, self-edges are skipped (d f vanishes on them).
  const int numEdges = this->NumberOfEdges();
  std::vector<int> offsets(this->NumVertices + 1, 0);
  for (int e = 0; e < numEdges; ++e)
  {
    const auto ev = this->EdgeVertices(e);
    if (ev[0] != ev[1])
    {
      ++offsets[ev[0] + 1];
      ++offsets[ev[1] + 1];
    }
  }
  for (int v = 0; v < this->NumVertices; ++v)
  {
    offsets[v + 1] += offsets[v];
  }
  std::vector<int> incident(offsets.back());
  {
    std::vector<int> fill(offsets.begin(), offsets.end() - 1);
    for (int e = 0; e < numEdges; ++e)
    {
      const auto ev = this->EdgeVertices(e);
      if (ev[0] != ev[1])
      {
        incident[fill[ev[0]]++] = e;
        incident[fill[ev[1]]++] = e;
      }
    }
  }
  Eigen::SparseMatrix<double> laplacian(numUnknowns, numUnknowns);
  Eigen::VectorXi perColumn = Eigen::VectorXi::Zero(numUnknowns);
  for (int v = 0; v < this->NumVertices; ++v)
  {
    if (unknown[v] >= 0)
    {
      perColumn[unknown[v]] = offsets[v + 1] - offsets[v] + 1;
    }
  }
  laplacian.reserve(perColumn);
  std::vector<std::pair<int, double>> column;
  for (int v = 0; v < this->NumVertices; ++v)
  {
    const int j = unknown[v];
    if (j < 0)
    {
      continue;
    }
    column.clear();
    double diagonal = 0.0;
    for (int i = offsets[v]; i < offsets[v + 1]; ++i)
    {
      const int e = incident[i];
      const auto ev = this->EdgeVertices(e);
      const int row = unknown[ev[0] == v ? ev[1] : ev[0]];
      diagonal += weights[e];
      if (row >= 0)
      {
        column.emplace_back(row, -weights[e]);
      }
    }
    column.emplace_back(j, diagonal);
    std::sort(column.begin(), column.end());
    for (size_t i = 0; i < column.size();)
    {
      const int row = column[i].first;
      double value = 0.0;
      for (; i < column.size() && column[i].first == row; ++i)
      {
        value += column[i].second;
      }
      laplacian.insert(row, j) = value;
    }
  }
  laplacian.makeCompressed();
  return laplacian;
}

Eigen::MatrixXd IntrinsicTriangulation::Codifferential(
  const Eigen::VectorXd& weights, const Eigen::MatrixXd& forms) const
{
  Eigen::MatrixXd divergence = Eigen::MatrixXd::Zero(this->NumVertices, forms.cols());
  for (int e = 0; e < this->NumberOfEdges(); ++e)
  {
    const auto ev = this->EdgeVertices(e);
    divergence.row(ev[1]) += weights[e] * forms.row(e);
    divergence.row(ev[0]) -= weights[e] * forms.row(e);
  }
  return divergence;
}

Eigen::MatrixXd IntrinsicTriangulation::Differential(const Eigen::MatrixXd& functions) const
{
  Eigen::MatrixXd out(this->NumberOfEdges(), functions.cols());
  for (int e = 0; e < this->NumberOfEdges(); ++e)
  {
    const auto ev = this->EdgeVertices(e);
    out.row(e) = functions.row(ev[1]) - functions.row(ev[0]);
  }
  return out;
}

Eigen::MatrixXd IntrinsicTriangulation::InnerProduct(
  const Eigen::VectorXd& weights, const Eigen::MatrixXd& alpha, const Eigen::MatrixXd& beta)
{
  return alpha.transpose() * (weights.asDiagonal() * beta);
}

Eigen::VectorXd IntrinsicTriangulation::MaxFaceCirculation(const Eigen::MatrixXd& forms) const
{
  Eigen::VectorXd worst = Eigen::VectorXd::Zero(forms.cols());
  for (int f = 0; f < this->NumberOfFaces(); ++f)
  {
    Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(forms.cols());
    int h = this->FaceHalfedges[f];
    for (int c = 0; c < 3; ++c, h = this->Next(h))
    {
      sum += ((h & 1) ? -1.0 : 1.0) * forms.row(Edge(h));
    }
    worst = worst.cwiseMax(sum.cwiseAbs().transpose());
  }
  return worst;
}

std::string IntrinsicTriangulation::CheckConsistency() const
{
  std::ostringstream problems;
  std::vector<int> seen(this->NextHalfedge.size(), 0);
  for (int f = 0; f < this->NumberOfFaces(); ++f)
  {
    const int h = this->FaceHalfedges[f];
    const int n = this->Next(h), p = n >= 0 ? this->Next(n) : -1;
    if (n < 0 || p < 0 || this->Next(p) != h)
    {
      problems << "face " << f << " is not a 3-cycle; ";
      continue;
    }
    double sides[3];
    int c = 0;
    for (int g : { h, n, p })
    {
      ++seen[g];
      sides[c++] = this->Lengths[Edge(g)];
      if (this->HalfedgeFace[g] != f)
      {
        problems << "halfedge " << g << " of face " << f << " names face " << this->HalfedgeFace[g] << "; ";
      }
      if (this->Head(g) != this->Tail(this->Next(g)))
      {
        problems << "halfedge " << g << " does not end where the next one starts; ";
      }
    }
    const double largest = std::max({ sides[0], sides[1], sides[2] });
    if (!(2.0 * largest <= (sides[0] + sides[1] + sides[2]) * (1.0 + 1e-12)))
    {
      problems << "face " << f << " violates the triangle inequality; ";
    }
  }
  for (size_t g = 0; g < seen.size(); ++g)
  {
    if ((this->HalfedgeFace[g] >= 0) != (seen[g] == 1))
    {
      problems << "halfedge " << g << " is in " << seen[g] << " face cycles; ";
    }
  }
  return problems.str();
}

} // namespace cm
