#include "ConeGridMap.h"

#include "ConeGridMapSteps.h"
#include "SparseCholesky.h"
#include "Timing.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <numeric>

namespace cm
{

namespace
{

using namespace conegrid;
using i64 = std::int64_t;
using Point = std::array<i64, 2>;
constexpr i64 One = IntegerGridMap::One;
constexpr double Pi = 3.14159265358979323846;

// (x, y) rotated by r quarter turns counter-clockwise, as a 2×2 integer matrix.
Eigen::Matrix2d QuarterRotation(int r)
{
  Eigen::Matrix2d m;
  switch (r & 3)
  {
    case 0:
      m << 1, 0, 0, 1;
      break;
    case 1:
      m << 0, -1, 1, 0;
      break;
    case 2:
      m << -1, 0, 0, -1;
      break;
    default:
      m << 0, 1, -1, 0;
      break;
  }
  return m;
}


// The cut: the edges not crossed by the dual tree, with every path that ends at a vertex that is not a cone
// removed (their matching is 0: the holonomy around such a vertex is 0 and every other edge there is uncut).
std::vector<char> CutGraph(const MeshTopology& topology, const CrossField& field, const std::vector<char>& isCone)
{
  const int numVertices = topology.NumberOfVertices(), numEdges = topology.NumberOfEdges();
  std::vector<char> cut(numEdges, 0);
  std::vector<int> degree(numVertices, 0);
  for (int e = 0; e < numEdges; ++e)
  {
    if (!field.TreeEdge[e])
    {
      cut[e] = 1;
      ++degree[topology.EdgeVertices(e)[0]];
      ++degree[topology.EdgeVertices(e)[1]];
    }
  }
  std::vector<int> leaves;
  for (int v = 0; v < numVertices; ++v)
  {
    if (degree[v] == 1 && !isCone[v])
    {
      leaves.push_back(v);
    }
  }
  while (!leaves.empty())
  {
    const int v = leaves.back();
    leaves.pop_back();
    if (degree[v] != 1)
    {
      continue;
    }
    for (int i = 0; i < topology.VertexDegree(v); ++i)
    {
      const int e = topology.VertexEdge(v, i);
      if (!cut[e])
      {
        continue;
      }
      cut[e] = 0;
      --degree[v];
      const int w = topology.EdgeVertices(e)[0] == v ? topology.EdgeVertices(e)[1] : topology.EdgeVertices(e)[0];
      if (--degree[w] == 1 && !isCone[w])
      {
        leaves.push_back(w);
      }
      break;
    }
  }
  return cut;
}

// Corners (3f + c) joined across uncut edges into wedges; returns the wedge of every corner.
std::vector<int> Wedges(const MeshTopology& topology, const std::vector<char>& cut, int& numWedges)
{
  const int numFaces = topology.NumberOfFaces();
  const FaceList& faces = topology.GetFaces();
  UnionFind sets(3 * numFaces);
  for (int f = 0; f < numFaces; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int e = topology.FaceEdge(f, c);
      const int g = topology.LeftFace(e) == f ? topology.RightFace(e) : topology.LeftFace(e);
      if (cut[e] || g < f)
      {
        continue;
      }
      for (int k = 0; k < 2; ++k)
      {
        const int v = faces.Vertex(f, (c + k) % 3);
        for (int cg = 0; cg < 3; ++cg)
        {
          if (faces.Vertex(g, cg) == v)
          {
            sets.Union(3 * f + (c + k) % 3, 3 * g + cg);
          }
        }
      }
    }
  }
  std::vector<int> wedge(3 * numFaces, -1), index(3 * numFaces, -1);
  numWedges = 0;
  for (int k = 0; k < 3 * numFaces; ++k)
  {
    const int root = sets.Find(k);
    if (index[root] < 0)
    {
      index[root] = numWedges++;
    }
    wedge[k] = index[root];
  }
  return wedge;
}

int CornerOf(const FaceList& faces, int f, int v)
{
  for (int c = 0; c < 3; ++c)
  {
    if (faces.Vertex(f, c) == v)
    {
      return c;
    }
  }
  return -1;
}

// Fixed-point charts: per vertex, its corners counter-clockwise; the first gets its wedge's value
// (exact at a cone, odd fixed point elsewhere), the others follow by the exact transitions. Checks that the walk
// closes.
bool BuildCharts(const MeshTopology& topology, const std::vector<int>& wedge, const Eigen::VectorXd& values,
  const std::vector<char>& isCone, ConeGridMap& result, std::string& error)
{
  const int numFaces = topology.NumberOfFaces(), numVertices = topology.NumberOfVertices();
  const FaceList& faces = topology.GetFaces();
  GridAtlas& atlas = result.Atlas;
  atlas.Charts.assign(numFaces, {});
  std::vector<int> vertexCorner(numVertices, -1);
  for (int k = 0; k < 3 * numFaces; ++k)
  {
    const int v = faces.Vertex(k / 3, k % 3);
    if (vertexCorner[v] < 0)
    {
      vertexCorner[v] = k;
    }
  }
  auto fixedPoint = [&](double x, bool exact) {
    if (exact)
    {
      return static_cast<i64>(std::llround(x)) * One;
    }
    i64 q = static_cast<i64>(std::llround(x * static_cast<double>(One)));
    if ((q & 1) == 0)
    {
      q += (x * static_cast<double>(One) >= static_cast<double>(q)) ? 1 : -1;
    }
    return q;
  };
  for (int v = 0; v < numVertices; ++v)
  {
    if (vertexCorner[v] < 0)
    {
      continue;
    }
    const int f0 = vertexCorner[v] / 3;
    const int w0 = wedge[vertexCorner[v]];
    Point p{ fixedPoint(values[2 * w0], isCone[v]), fixedPoint(values[2 * w0 + 1], isCone[v]) };
    int f = f0;
    for (int guard = 0; guard <= topology.VertexDegree(v); ++guard)
    {
      const int c = CornerOf(faces, f, v);
      atlas.Charts[f][c] = p;
      // Next face counter-clockwise around v: across the edge of corner c + 2 → c.
      const int e = topology.FaceEdge(f, (c + 2) % 3);
      const int g = topology.LeftFace(e) == f ? topology.RightFace(e) : topology.LeftFace(e);
      p = ApplyTransition(atlas.Across[f][(c + 2) % 3], p);
      f = g;
      if (f == f0)
      {
        break;
      }
    }
    if (f != f0 || p != atlas.Charts[f0][CornerOf(faces, f0, v)])
    {
      error = "the transitions around vertex " + std::to_string(v) + " do not close";
      return false;
    }
  }
  result.InvertedFaces = 0;
  result.GridArea = 0.0;
  for (int f = 0; f < numFaces; ++f)
  {
    const auto& c = atlas.Charts[f];
    const __int128 cross = static_cast<__int128>(c[1][0] - c[0][0]) * (c[2][1] - c[0][1]) -
      static_cast<__int128>(c[1][1] - c[0][1]) * (c[2][0] - c[0][0]);
    if (cross <= 0)
    {
      ++result.InvertedFaces;
    }
    result.GridArea += 0.5 * static_cast<double>(cross) / (static_cast<double>(One) * static_cast<double>(One));
  }
  return true;
}

// The divisor: κ_v = (4 − k_v)π/2 and the cone flags; valence-4 entries are dropped. False on an invalid cone or
// a divisor that violates Gauss–Bonnet.
bool ReadDivisor(const MeshTopology& topology, const std::vector<Cone>& cones, Eigen::VectorXd& kappa,
  std::vector<char>& isCone, ConeGridMap& result, std::string& error)
{
  const int numVertices = topology.NumberOfVertices();
  kappa = Eigen::VectorXd::Zero(numVertices);
  isCone.assign(numVertices, 0);
  result.Atlas.SingularIndex.assign(numVertices, -1);
  int divisor = 0;
  for (const Cone& cone : cones)
  {
    if (cone.Vertex < 0 || cone.Vertex >= numVertices || !topology.IsVertexUsed(cone.Vertex) || cone.Valence < 1)
    {
      error = "invalid cone (vertex " + std::to_string(cone.Vertex) + ", valence " +
        std::to_string(cone.Valence) + ")";
      return false;
    }
    if (isCone[cone.Vertex])
    {
      error = "vertex " + std::to_string(cone.Vertex) + " has two cones";
      return false;
    }
    if (cone.Valence == 4)
    {
      continue;
    }
    isCone[cone.Vertex] = 1;
    kappa[cone.Vertex] = (4 - cone.Valence) * Pi / 2.0;
    result.Atlas.SingularIndex[cone.Vertex] = static_cast<int>(result.Cones.size());
    result.Cones.push_back(cone);
    divisor += 4 - cone.Valence;
  }
  result.Atlas.NumberOfSingular = static_cast<int>(result.Cones.size());
  if (divisor != 4 * topology.EulerCharacteristic())
  {
    error = "the cones violate Gauss-Bonnet: sum of (4 - valence) is " + std::to_string(divisor) + ", 4 chi is " +
      std::to_string(4 * topology.EulerCharacteristic());
    return false;
  }
  return true;
}

// The cut, the wedges and the numbering of the unknowns: wedge w has 2w, 2w + 1; cut edge e has the translation
// 2W + 2 CutIndex[e] (+ 1).
struct Seams
{
  std::vector<char> Cut;
  std::vector<int> Wedge, CutIndex;
  int NumCut = 0, NumWedgeVariables = 0;
};

bool BuildSeams(const MeshTopology& topology, const CrossField& field, const std::vector<char>& isCone,
  ConeGridMap& result, Seams& seams, std::string& error)
{
  const int numEdges = topology.NumberOfEdges();
  seams.Cut = CutGraph(topology, field, isCone);
  seams.CutIndex.assign(numEdges, -1);
  for (int e = 0; e < numEdges; ++e)
  {
    if (!seams.Cut[e] && (field.Matching[e] & 3) != 0)
    {
      error = "the cross field has a quarter-turn matching off the cut graph at edge (" +
        std::to_string(topology.EdgeVertices(e)[0]) + ", " + std::to_string(topology.EdgeVertices(e)[1]) +
        "): its holonomy does not match the cones";
      return false;
    }
    if (seams.Cut[e])
    {
      seams.CutIndex[e] = seams.NumCut++;
    }
  }
  result.CutEdges = seams.NumCut;
  seams.Wedge = Wedges(topology, seams.Cut, result.Wedges);
  seams.NumWedgeVariables = 2 * result.Wedges;
  return true;
}

// The transitions P_right = R^r P_left + t of every cut edge at both its ends, and the first cone's wedge (or
// vertex 0's) pinned at the origin. Ordinary wedges are eliminated first, then translations, then cone wedges.
std::unique_ptr<AffineElimination> TransitionConstraints(const MeshTopology& topology, const CrossField& field,
  const Seams& seams, const std::vector<char>& isCone, const ConeGridMap& result, std::string& error)
{
  const FaceList& faces = topology.GetFaces();
  std::vector<int> priority(seams.NumWedgeVariables + 2 * seams.NumCut, 1);
  for (int k = 0; k < 3 * topology.NumberOfFaces(); ++k)
  {
    const int w = seams.Wedge[k];
    priority[2 * w] = priority[2 * w + 1] = isCone[faces.Vertex(k / 3, k % 3)] ? 2 : 0;
  }
  auto elimination = std::make_unique<AffineElimination>(priority);
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    if (!seams.Cut[e])
    {
      continue;
    }
    const int left = topology.LeftFace(e), right = topology.RightFace(e);
    const Eigen::Matrix2d R = QuarterRotation(field.Matching[e]);
    const int t = seams.NumWedgeVariables + 2 * seams.CutIndex[e];
    for (int k = 0; k < 2; ++k)
    {
      const int v = topology.EdgeVertices(e)[k];
      const int wl = seams.Wedge[3 * left + CornerOf(faces, left, v)];
      const int wr = seams.Wedge[3 * right + CornerOf(faces, right, v)];
      for (int row = 0; row < 2; ++row)
      {
        std::vector<AffineElimination::Term> terms{ { 2 * wr + row, 1.0 }, { t + row, -1.0 } };
        for (int col = 0; col < 2; ++col)
        {
          if (R(row, col) != 0.0)
          {
            terms.push_back({ 2 * wl + col, -R(row, col) });
          }
        }
        if (!elimination->Add(terms, 0.0))
        {
          error = "inconsistent transition constraints";
          return nullptr;
        }
      }
    }
  }
  const int v = result.Cones.empty() ? faces.Vertex(0, 0) : result.Cones[0].Vertex;
  int k = 0;
  while (faces.Vertex(k / 3, k % 3) != v)
  {
    ++k;
  }
  elimination->Add({ { 2 * seams.Wedge[k], 1.0 } }, 0.0);
  elimination->Add({ { 2 * seams.Wedge[k] + 1, 1.0 } }, 0.0);
  return elimination;
}

// Local stiffening (Bommes et al. 2009): with the rounded integers fixed, every face's weight is multiplied by
// 1 + its distortion (at most 5, the factor of a folded face) and the fit is solved again, while it folds.
bool Stiffen(const MeshTopology& topology, const std::vector<FaceFrame>& frames, const CrossField& field,
  const ConeGridMapOptions& options, const Seams& seams,
  const std::vector<std::pair<AffineElimination::Expression, double>>& rounded, AffineElimination& elimination,
  std::vector<double>& weight, FitProblem& fit, Eigen::VectorXd& values, ConeGridMap& result, std::string& error)
{
  std::vector<double> distortion;
  result.FoldedBeforeStiffening = FoldsAndDistortion(topology, fit, seams.Wedge, values, distortion);
  if (result.FoldedBeforeStiffening == 0)
  {
    return true;
  }
  for (const auto& [x, n] : rounded)
  {
    elimination.Add(x.Terms, n - x.Constant);
  }
  ReducedFit stiff; // one factorization object: the weights change, the pattern and so its ordering do not
  for (int iteration = 0; iteration < options.StiffeningIterations; ++iteration)
  {
    for (size_t f = 0; f < weight.size(); ++f)
    {
      weight[f] *= 1.0 + std::min(distortion[f], 4.0);
    }
    fit = BuildFit(topology, frames, field, result.Scale, seams.Wedge, result.Wedges, weight);
    if (!ReduceFit(fit, elimination, seams.NumWedgeVariables, stiff, error))
    {
      return false;
    }
    ++result.Solves;
    ++result.StiffeningIterations;
    values = VariableValues(stiff, stiff.Y0);
    if (FoldsAndDistortion(topology, fit, seams.Wedge, values, distortion) == 0)
    {
      break;
    }
  }
  return true;
}

// The fit, the rigid disks, the rounding of the cones and the translations, the stiffening: every variable's
// value, the translations integers.
bool SolveSeamless(const MeshTopology& topology, const std::vector<FaceFrame>& frames, const CrossField& field,
  const ConeGridMapOptions& options, const Seams& seams, const std::vector<char>& isCone,
  AffineElimination& elimination, Eigen::VectorXd& values, ConeGridMap& result, std::string& error)
{
  const int numFaces = topology.NumberOfFaces();
  const FaceList& faces = topology.GetFaces();
  std::vector<double> weight(numFaces, 1.0);
  FitProblem fit = BuildFit(topology, frames, field, result.Scale, seams.Wedge, result.Wedges, weight);
  ReducedFit reduced;
  if (!ReduceFit(fit, elimination, seams.NumWedgeVariables, reduced, error))
  {
    return false;
  }
  result.Solves = 1;
  result.FitResidual = FitResidual(topology, frames, fit, seams.Wedge, VariableValues(reduced, reduced.Y0));
  // Rigid disks: rounding moves a cone by up to half a grid step, and a point constraint in a Dirichlet energy
  // makes a logarithmic dent, steep at the scale of the mesh (it folds the cone's star on a fine mesh). Faces
  // within ConeDiskRadius grid steps of a cone get ConeDiskWeight, so that the disk moves almost rigidly with
  // its cone and the change is spread over the grid's scale around it.
  if (options.ConeDiskWeight > 1.0 && !result.Cones.empty())
  {
    result.DiskFaces = MarkConeDisks(topology, seams.Wedge, VariableValues(reduced, reduced.Y0), result.Cones,
      options.ConeDiskRadius, options.ConeDiskWeight, weight);
    if (result.DiskFaces > 0)
    {
      fit = BuildFit(topology, frames, field, result.Scale, seams.Wedge, result.Wedges, weight);
      if (!ReduceFit(fit, elimination, seams.NumWedgeVariables, reduced, error))
      {
        return false;
      }
      ++result.Solves;
    }
  }
  std::vector<int> coneVariables, translationVariables;
  for (int k = 0; k < 3 * numFaces; ++k)
  {
    if (isCone[faces.Vertex(k / 3, k % 3)])
    {
      coneVariables.push_back(2 * seams.Wedge[k]);
      coneVariables.push_back(2 * seams.Wedge[k] + 1);
    }
  }
  std::sort(coneVariables.begin(), coneVariables.end());
  coneVariables.erase(std::unique(coneVariables.begin(), coneVariables.end()), coneVariables.end());
  for (int i = 0; i < 2 * seams.NumCut; ++i)
  {
    translationVariables.push_back(seams.NumWedgeVariables + i);
  }
  Eigen::VectorXd y;
  std::vector<std::pair<AffineElimination::Expression, double>> rounded;
  if (!RoundGreedily({ coneVariables, translationVariables }, elimination, reduced, y, rounded, result, error))
  {
    return false;
  }
  values = VariableValues(reduced, y);
  result.RoundedFitResidual = FitResidual(topology, frames, fit, seams.Wedge, values);
  if (!Stiffen(topology, frames, field, options, seams, rounded, elimination, weight, fit, values, result, error))
  {
    return false;
  }
  for (int v : translationVariables)
  {
    if (std::abs(values[v] - std::round(values[v])) > 1e-6)
    {
      error = "a translation of the seamless map is not an integer after the rounding (" +
        std::to_string(values[v]) + ")";
      return false;
    }
  }
  return true;
}

// Per face side: the identity off the cut, on a cut edge its transition from this face's chart to the other's.
void BuildTransitions(const MeshTopology& topology, const CrossField& field, const Seams& seams,
  const Eigen::VectorXd& values, GridAtlas& atlas)
{
  atlas.Across.assign(topology.NumberOfFaces(), {});
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int e = topology.FaceEdge(f, c);
      if (!seams.Cut[e])
      {
        continue;
      }
      const int r = field.Matching[e] & 3;
      const int tv = seams.NumWedgeVariables + 2 * seams.CutIndex[e];
      const Point t{ static_cast<i64>(std::llround(values[tv])) * One,
        static_cast<i64>(std::llround(values[tv + 1])) * One };
      GridTransition& T = atlas.Across[f][c];
      if (topology.LeftFace(e) == f)
      {
        T.Rotation = r;
        T.Translation = t;
      }
      else
      {
        // Inverse of p ↦ R^r p + t: p ↦ R^{−r} p − R^{−r} t.
        T.Rotation = (4 - r) & 3;
        const Point back = ApplyTransition({ T.Rotation, { 0, 0 } }, t);
        T.Translation = { -back[0], -back[1] };
      }
    }
  }
}

} // namespace

bool ComputeConeGridMap(const SurfaceMesh& mesh, const MeshTopology& topology, const std::vector<Cone>& cones,
  const ConeGridMapOptions& options, ConeGridMap& result, std::string& error)
{
  const auto start = std::chrono::steady_clock::now();
  result = ConeGridMap();
  error.clear();
  const FaceList& faces = topology.GetFaces();
  result.InvalidDivisor = true;
  if (topology.NumberOfFaces() == 0 || topology.NumberOfComponents() != 1 || !topology.BoundaryLoops().empty())
  {
    error = "the cone grid map needs a closed, connected surface";
    return false;
  }
  if (!(options.TargetQuadCount >= 1.0))
  {
    error = "TargetQuadCount must be at least 1";
    return false;
  }
  Eigen::VectorXd kappa;
  std::vector<char> isCone;
  if (!ReadDivisor(topology, cones, kappa, isCone, result, error))
  {
    return false;
  }
  result.InvalidDivisor = false;

  // 1. Cross field and conformal factor, u normalized so that the flat area is the surface's.
  const std::vector<FaceFrame> frames = FaceFrames(mesh, topology);
  CrossField field;
  if (!ComputeCrossField(mesh, topology, frames, kappa, field, error))
  {
    return false;
  }
  if (!(options.AreaBalance >= 0.0 && options.AreaBalance <= 1.0))
  {
    error = "the area balance must be in [0, 1]";
    return false;
  }
  field.LogScale *= 1.0 - options.AreaBalance;
  double area = 0.0, flatArea = 0.0;
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    const double u = (field.LogScale[faces.Vertex(f, 0)] + field.LogScale[faces.Vertex(f, 1)] +
                       field.LogScale[faces.Vertex(f, 2)]) / 3.0;
    area += frames[f].Area;
    flatArea += frames[f].Area * std::exp(2.0 * u);
  }
  field.LogScale.array() -= 0.5 * std::log(flatArea / area);
  result.LogScale = field.LogScale;
  result.FrameAngle = field.Theta;
  result.Matching = field.Matching;
  result.VertexHolonomyError = field.VertexHolonomyError;
  result.MaxFrameMismatch = field.MaxFrameMismatch;
  result.Scale = std::sqrt(options.TargetQuadCount / area);

  // 2. Cut graph, wedges, transitions; the fit and its rounding.
  Seams seams;
  if (!BuildSeams(topology, field, isCone, result, seams, error))
  {
    return false;
  }
  std::unique_ptr<AffineElimination> elimination = TransitionConstraints(topology, field, seams, isCone, result, error);
  Eigen::VectorXd values;
  if (!elimination || !SolveSeamless(topology, frames, field, options, seams, isCone, *elimination, values, result, error))
  {
    return false;
  }

  // 3. The atlas: transitions per face side, then the fixed-point charts.
  BuildTransitions(topology, field, seams, values, result.Atlas);
  if (!BuildCharts(topology, seams.Wedge, values, isCone, result, error))
  {
    return false;
  }
  result.Ms = MillisecondsSince(start);
  return true;
}

} // namespace cm
