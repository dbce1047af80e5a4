#include "QuadMetricSolver.h"

#include "EdgeKey.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_map>

namespace cm
{

Eigen::VectorXcd TranslationForm(const MeshTopology& topology)
{
  // Develop the quads face by face: face f's side at corner c (from corner c to c+1) is dz = d·i^c for the
  // value d of its corner-0 side (counterclockwise unit square). A neighbour across a side inherits that side's
  // value reversed; any disagreement is a rotation (holonomy ≠ 1). Values are exact (±1, ±i).
  const int nf = topology.NumberOfFaces();
  const int ne = topology.NumberOfEdges();
  Eigen::VectorXcd dz = Eigen::VectorXcd::Zero(ne);
  if (nf == 0)
  {
    return Eigen::VectorXcd();
  }
  const std::complex<double> turns[4] = { { 1, 0 }, { 0, 1 }, { -1, 0 }, { 0, -1 } };
  std::vector<char> known(ne, 0), placed(nf, 0);
  std::vector<int> faceTurn(nf, 0); // side at corner 0 of the face has dz = turns[faceTurn]
  std::queue<int> queue;
  auto place = [&](int f, int turn)
  {
    placed[f] = 1;
    faceTurn[f] = turn;
    for (int c = 0; c < 4; ++c)
    {
      const int e = topology.FaceEdge(f, c);
      const std::complex<double> value = double(topology.FaceEdgeSign(f, c)) * turns[(turn + c) % 4];
      if (!known[e])
      {
        known[e] = 1;
        dz[e] = value;
      }
      else if (dz[e] != value)
      {
        return false;
      }
    }
    queue.push(f);
    return true;
  };
  for (int start = 0; start < nf; ++start)
  {
    if (placed[start])
    {
      continue;
    }
    if (start > 0)
    {
      return Eigen::VectorXcd(); // several components
    }
    place(start, 0);
    while (!queue.empty())
    {
      const int f = queue.front();
      queue.pop();
      for (int c = 0; c < 4; ++c)
      {
        const int e = topology.FaceEdge(f, c);
        for (int s = 0; s < topology.NumberOfEdgeSides(e); ++s)
        {
          const EdgeSide& side = topology.GetEdgeSide(e, s);
          if (placed[side.Face])
          {
            continue;
          }
          // In the neighbour the side is at corner side.Corner with dz = sign · dz[e] = turns[turn + corner].
          const std::complex<double> along = double(topology.FaceEdgeSign(side.Face, side.Corner)) * dz[e];
          int turn = 0;
          while (turns[turn] != along)
          {
            ++turn;
          }
          if (!place(side.Face, (turn - side.Corner + 4) % 4))
          {
            return Eigen::VectorXcd();
          }
        }
      }
    }
  }
  // Every face must see its own turn on every side (faces placed early could disagree with later ones).
  for (int f = 0; f < nf; ++f)
  {
    for (int c = 0; c < 4; ++c)
    {
      const int e = topology.FaceEdge(f, c);
      if (double(topology.FaceEdgeSign(f, c)) * dz[e] != turns[(faceTurn[f] + c) % 4])
      {
        return Eigen::VectorXcd();
      }
    }
  }
  return dz;
}

namespace
{

const std::complex<double> UnitSquare[4] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };

struct SolverTriangle
{
  int V[3];                  // V[0] is the newest vertex, V[1]–V[2] the refinement edge
  std::complex<double> Z[3]; // positions in the quad's frame (quad edge = 1)
  int Face;
};

// Uniform subdivision: n − 1 points inside every edge (from EdgeVertices[0] to [1], the first one's id in
// `edgeFirst`), (n − 1)² inside every quad, appended to `points`; every small square cut along its diagonal.
std::vector<SolverTriangle> SubdivideQuads(const SurfaceMesh& quads, const MeshTopology& topology, int n,
  std::vector<Eigen::Vector3d>& points, std::vector<int>& edgeFirst)
{
  const FaceList& faces = quads.Faces;
  const std::complex<double> I(0.0, 1.0);
  edgeFirst.assign(topology.NumberOfEdges(), 0);
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    edgeFirst[e] = static_cast<int>(points.size());
    const auto& ends = topology.EdgeVertices(e);
    for (int j = 1; j < n; ++j)
    {
      const double t = double(j) / n;
      points.push_back((1.0 - t) * quads.Points[ends[0]] + t * quads.Points[ends[1]]);
    }
  }
  std::vector<SolverTriangle> triangles;
  std::vector<int> grid((n + 1) * (n + 1));
  for (int f = 0; f < faces.Size(); ++f)
  {
    const Eigen::Vector3d p[4] = { quads.Points[faces.Vertex(f, 0)], quads.Points[faces.Vertex(f, 1)],
      quads.Points[faces.Vertex(f, 2)], quads.Points[faces.Vertex(f, 3)] };
    auto id = [&](int i, int j) -> int& { return grid[j * (n + 1) + i]; };
    for (int c = 0; c < 4; ++c)
    {
      // Side c runs from corner c to c+1; position k = 0..n along it in grid coordinates.
      const int e = topology.FaceEdge(f, c);
      const bool forward = topology.FaceEdgeSign(f, c) > 0;
      for (int k = 0; k <= n; ++k)
      {
        int vertex;
        if (k == 0)
        {
          vertex = faces.Vertex(f, c);
        }
        else if (k == n)
        {
          vertex = faces.Vertex(f, (c + 1) % 4);
        }
        else
        {
          vertex = edgeFirst[e] + (forward ? k : n - k) - 1;
        }
        const int i = c == 0 ? k : (c == 1 ? n : (c == 2 ? n - k : 0));
        const int j = c == 0 ? 0 : (c == 1 ? k : (c == 2 ? n : n - k));
        id(i, j) = vertex;
      }
    }
    for (int j = 1; j < n; ++j)
    {
      for (int i = 1; i < n; ++i)
      {
        const double u = double(i) / n, v = double(j) / n;
        id(i, j) = static_cast<int>(points.size());
        points.push_back((1 - u) * (1 - v) * p[0] + u * (1 - v) * p[1] + u * v * p[2] + (1 - u) * v * p[3]);
      }
    }
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const std::complex<double> za = (double(i) + I * double(j)) / double(n);
        const std::complex<double> zb = za + 1.0 / n, zc = za + (1.0 + I) / double(n), zd = za + I / double(n);
        const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
        triangles.push_back({ { b, c, a }, { zb, zc, za }, f });
        triangles.push_back({ { d, a, c }, { zd, za, zc }, f });
      }
    }
  }
  return triangles;
}

struct ConeInFrame
{
  std::complex<double> Position;
  double Exponent;
};

// Cones (interior vertices of valence k > 4, angle kπ/2 > 2π): positions in the frames of the quads within
// GradingRadius, by developing the quads outward from the cone. Per quad.
std::vector<std::vector<ConeInFrame>> ConesInQuadFrames(const SurfaceMesh& quads, const MeshTopology& topology,
  const std::vector<std::vector<int>>& vertexFaces, double gradingRadius)
{
  const FaceList& faces = quads.Faces;
  const int nf = faces.Size();
  const std::complex<double> I(0.0, 1.0);
  const std::complex<double>* square = UnitSquare;
  std::vector<std::vector<ConeInFrame>> faceCones(nf);
  std::vector<int> seen(nf, -1);
  std::vector<std::array<std::complex<double>, 4>> developed(nf);
  for (int v = 0; v < quads.NumberOfPoints(); ++v)
  {
    const int k = topology.VertexDegree(v);
    if (k <= 4 || vertexFaces[v].size() != static_cast<size_t>(k))
    {
      continue;
    }
    const double exponent = 1.0 - 0.8 * 4.0 / k;
    std::queue<int> queue;
    for (int f : vertexFaces[v])
    {
      int c0 = 0;
      while (faces.Vertex(f, c0) != v)
      {
        ++c0;
      }
      seen[f] = v;
      for (int c = 0; c < 4; ++c)
      {
        developed[f][(c0 + c) % 4] = square[c];
      }
      queue.push(f);
    }
    while (!queue.empty())
    {
      const int f = queue.front();
      queue.pop();
      // The isometry taking the developed corners onto the frame's unit square maps the cone (0) to its
      // position in the frame.
      const std::complex<double> rotation = (square[1] - square[0]) / (developed[f][1] - developed[f][0]);
      faceCones[f].push_back({ square[0] - rotation * developed[f][0], exponent });
      for (int c = 0; c < 4; ++c)
      {
        const int e = topology.FaceEdge(f, c);
        for (int s = 0; s < topology.NumberOfEdgeSides(e); ++s)
        {
          const EdgeSide& side = topology.GetEdgeSide(e, s);
          const int g = side.Face;
          if (seen[g] == v)
          {
            continue;
          }
          const int kc = side.Corner;
          const int p = faces.Vertex(g, kc), q = faces.Vertex(g, (kc + 1) % 4);
          std::complex<double> zp, zq;
          for (int i = 0; i < 4; ++i)
          {
            zp = faces.Vertex(f, i) == p ? developed[f][i] : zp;
            zq = faces.Vertex(f, i) == q ? developed[f][i] : zq;
          }
          const std::complex<double> step = I * (zq - zp);
          std::array<std::complex<double>, 4> z;
          z[kc] = zp;
          z[(kc + 1) % 4] = zq;
          z[(kc + 2) % 4] = zq + step;
          z[(kc + 3) % 4] = zp + step;
          double nearest = std::numeric_limits<double>::infinity();
          for (const auto& corner : z)
          {
            nearest = std::min(nearest, std::abs(corner));
          }
          if (nearest > gradingRadius)
          {
            continue;
          }
          seen[g] = v;
          developed[g] = z;
          queue.push(g);
        }
      }
    }
  }
  return faceCones;
}

// Newest-vertex bisection of the triangles of the quads near cones, until each triangle's hypotenuse is at most
// max(GradingMinimumSize, uniform · (r / GradingRadius)^γ). Every edge has two triangles (closed surface). New
// points (edge midpoints, shared by the two triangles of the edge) are appended to `points` and recorded in
// `midpoints` by the edge they split.
class NewestVertexBisection
{
public:
  NewestVertexBisection(std::vector<SolverTriangle>& triangles, std::vector<Eigen::Vector3d>& points,
    std::unordered_map<std::uint64_t, int>& midpoints)
    : Triangles(triangles)
    , Points(points)
    , Midpoints(midpoints)
    , Alive(triangles.size(), 1)
  {
    for (int t = 0; t < static_cast<int>(this->Triangles.size()); ++t)
    {
      this->Link(t);
    }
  }

  void RefineTowardCones(const std::vector<std::vector<ConeInFrame>>& faceCones, int n,
    const QuadAnalysisOptions& options)
  {
    std::vector<int> candidates;
    for (int t = 0; t < static_cast<int>(this->Triangles.size()); ++t)
    {
      if (!faceCones[this->Triangles[t].Face].empty())
      {
        candidates.push_back(t);
      }
    }
    const double uniform = std::sqrt(2.0) / n; // hypotenuse of the uniform triangles
    while (!candidates.empty())
    {
      this->Children.clear();
      for (int t : candidates)
      {
        if (!this->Alive[t])
        {
          continue;
        }
        const SolverTriangle& tri = this->Triangles[t];
        const double hypotenuse = std::abs(tri.Z[1] - tri.Z[2]);
        double target = std::numeric_limits<double>::infinity();
        for (const ConeInFrame& cone : faceCones[tri.Face])
        {
          double r = std::numeric_limits<double>::infinity();
          for (int c = 0; c < 3; ++c)
          {
            r = std::min(r, std::abs(tri.Z[c] - cone.Position));
          }
          const double size = uniform * std::pow(r / options.GradingRadius, cone.Exponent);
          target = std::min(target, std::max(options.GradingMinimumSize, size));
        }
        if (hypotenuse > target * (1.0 + 1e-9))
        {
          this->Refine(t);
        }
      }
      candidates.clear();
      for (int t : this->Children)
      {
        if (this->Alive[t] && !faceCones[this->Triangles[t].Face].empty())
        {
          candidates.push_back(t);
        }
      }
    }
  }

  /// Removes the bisected triangles from the list.
  void DropBisected()
  {
    std::vector<SolverTriangle> kept;
    for (size_t t = 0; t < this->Triangles.size(); ++t)
    {
      if (this->Alive[t])
      {
        kept.push_back(this->Triangles[t]);
      }
    }
    this->Triangles.swap(kept);
  }

private:
  std::uint64_t Key(int t, int c) const
  {
    return EdgeKey(this->Triangles[t].V[c], this->Triangles[t].V[(c + 1) % 3]);
  }

  void Link(int t)
  {
    for (int c = 0; c < 3; ++c)
    {
      auto& pair = this->EdgeTriangles.try_emplace(this->Key(t, c), std::array<int, 2>{ -1, -1 }).first->second;
      (pair[0] < 0 ? pair[0] : pair[1]) = t;
    }
  }

  void Unlink(int t)
  {
    for (int c = 0; c < 3; ++c)
    {
      auto& pair = this->EdgeTriangles.at(this->Key(t, c));
      (pair[0] == t ? pair[0] : pair[1]) = -1;
      if (pair[0] < 0)
      {
        std::swap(pair[0], pair[1]);
      }
    }
  }

  void Bisect(int t)
  {
    const SolverTriangle parent = this->Triangles[t];
    const std::uint64_t key = EdgeKey(parent.V[1], parent.V[2]);
    auto [it, inserted] = this->Midpoints.try_emplace(key, static_cast<int>(this->Points.size()));
    if (inserted)
    {
      this->Points.push_back(0.5 * (this->Points[parent.V[1]] + this->Points[parent.V[2]]));
    }
    const int m = it->second;
    const std::complex<double> zm = 0.5 * (parent.Z[1] + parent.Z[2]);
    this->Unlink(t);
    this->Alive[t] = 0;
    for (const SolverTriangle& child : { SolverTriangle{ { m, parent.V[0], parent.V[1] }, { zm, parent.Z[0], parent.Z[1] },
                                     parent.Face },
           SolverTriangle{ { m, parent.V[2], parent.V[0] }, { zm, parent.Z[2], parent.Z[0] }, parent.Face } })
    {
      this->Triangles.push_back(child);
      this->Alive.push_back(1);
      this->Link(static_cast<int>(this->Triangles.size()) - 1);
      this->Children.push_back(static_cast<int>(this->Triangles.size()) - 1);
    }
  }

  // The triangle across t's refinement edge `key`, or −1.
  int Neighbour(int t, std::uint64_t key) const
  {
    const auto& pair = this->EdgeTriangles.at(key);
    return pair[0] == t ? pair[1] : pair[0];
  }

  void Refine(int t)
  {
    const std::uint64_t key = EdgeKey(this->Triangles[t].V[1], this->Triangles[t].V[2]);
    int other = this->Neighbour(t, key);
    if (other >= 0 && EdgeKey(this->Triangles[other].V[1], this->Triangles[other].V[2]) != key)
    {
      this->Refine(other); // its refinement edge is not ours: bisect it first, then a child shares our edge
      other = this->Neighbour(t, key);
    }
    this->Bisect(t);
    if (other >= 0)
    {
      this->Bisect(other);
    }
  }

  std::vector<SolverTriangle>& Triangles;
  std::vector<Eigen::Vector3d>& Points;
  std::unordered_map<std::uint64_t, int>& Midpoints;
  std::unordered_map<std::uint64_t, std::array<int, 2>> EdgeTriangles;
  std::vector<char> Alive;
  std::vector<int> Children; // triangles made by the current pass
};

// The exact cotan weights of the flat metric, from the triangles' positions in their quads' frames.
Eigen::VectorXd FlatCotanWeights(const std::vector<SolverTriangle>& triangles, const MeshTopology& fine)
{
  Eigen::VectorXd weights = Eigen::VectorXd::Zero(fine.NumberOfEdges());
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      // cot of the angle at corner c, added (halved) to the opposite side (corner c+1 → c+2).
      const std::complex<double> u = triangles[t].Z[(c + 1) % 3] - triangles[t].Z[c];
      const std::complex<double> w = triangles[t].Z[(c + 2) % 3] - triangles[t].Z[c];
      const std::complex<double> product = std::conj(u) * w;
      weights[fine.FaceEdge(t, (c + 1) % 3)] += 0.5 * product.real() / product.imag();
    }
  }
  return weights;
}

// Per quad edge, the solver vertices along it: the uniform subdivision points, then every bisection midpoint.
std::vector<std::vector<int>> QuadEdgePaths(const MeshTopology& topology, int n, const std::vector<int>& edgeFirst,
  const std::unordered_map<std::uint64_t, int>& midpoints)
{
  std::vector<std::vector<int>> paths(topology.NumberOfEdges());
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    std::vector<int> path{ topology.EdgeVertices(e)[0] };
    for (int j = 1; j < n; ++j)
    {
      path.push_back(edgeFirst[e] + j - 1);
    }
    path.push_back(topology.EdgeVertices(e)[1]);
    for (bool split = true; split;)
    {
      split = false;
      std::vector<int> longer{ path.front() };
      for (size_t i = 1; i < path.size(); ++i)
      {
        auto it = midpoints.find(EdgeKey(path[i - 1], path[i]));
        if (it != midpoints.end())
        {
          longer.push_back(it->second);
          split = true;
        }
        longer.push_back(path[i]);
      }
      path.swap(longer);
    }
    paths[e] = std::move(path);
  }
  return paths;
}

} // namespace

SolverMesh BuildSolverMesh(const SurfaceMesh& quads, const MeshTopology& topology,
  const std::vector<std::vector<int>>& vertexFaces, const QuadAnalysisOptions& options)
{
  const int n = std::max(1, options.Subdivision);
  SolverMesh solver;
  std::vector<Eigen::Vector3d>& points = solver.Triangles.Points;
  points = quads.Points;
  std::vector<int> edgeFirst;
  std::vector<SolverTriangle> triangles = SubdivideQuads(quads, topology, n, points, edgeFirst);
  std::unordered_map<std::uint64_t, int> midpoints;
  if (options.GradeCones)
  {
    const std::vector<std::vector<ConeInFrame>> faceCones =
      ConesInQuadFrames(quads, topology, vertexFaces, options.GradingRadius);
    NewestVertexBisection bisection(triangles, points, midpoints);
    bisection.RefineTowardCones(faceCones, n, options);
    bisection.DropBisected();
  }
  for (const SolverTriangle& t : triangles)
  {
    solver.Triangles.Faces.Add({ t.V[0], t.V[1], t.V[2] });
  }
  const MeshTopology fine(static_cast<int>(points.size()), solver.Triangles.Faces);
  solver.Weights = FlatCotanWeights(triangles, fine);
  solver.EdgePaths = QuadEdgePaths(topology, n, edgeFirst, midpoints);
  return solver;
}

bool SolveQuadMetricForms(const SurfaceMesh& quads, const MeshTopology& topology,
  const std::vector<std::vector<int>>& vertexFaces, const std::vector<std::vector<int>>& cycles,
  const QuadAnalysisOptions& options, QuadMetricForms& out, std::string& reason)
{
  HolomorphicFormsOptions formOptions;
  formOptions.HodgeStar = options.HodgeStar;
  HolomorphicForms& forms = out.Forms;
  std::string formError;
  const std::complex<double> I(0.0, 1.0);
  if (options.Subdivision <= 1 && !options.GradeCones)
  {
    // The quad graph itself, unit weights (the unit squares cut along either diagonal, which gets weight 0).
    formOptions.EdgeWeights = Eigen::VectorXd::Ones(topology.NumberOfEdges());
    formOptions.CanonicalCycles = cycles;
    if (!ComputeHolomorphicForms(quads, topology, formOptions, forms, formError))
    {
      reason = "holomorphic forms failed: " + formError;
      return false;
    }
    out.Zeta =
      forms.HolomorphicReal.cast<std::complex<double>>() + I * forms.HolomorphicImag.cast<std::complex<double>>();
    out.SolverVertices = topology.NumberOfUsedVertices();
    out.SolverTriangles = 2 * topology.NumberOfFaces();
    return true;
  }
  const SolverMesh solver = BuildSolverMesh(quads, topology, vertexFaces, options);
  const MeshTopology fine(solver.Triangles.NumberOfPoints(), solver.Triangles.Faces);
  formOptions.EdgeWeights = solver.Weights;
  // The canonical basis of the quad mesh (as the plain quad-graph solve would choose it), walked through the
  // solver mesh.
  for (const std::vector<int>& walk : cycles)
  {
    std::vector<int> path;
    for (size_t i = 0; i < walk.size(); ++i)
    {
      const int e = topology.FindEdge(walk[i], walk[(i + 1) % walk.size()]);
      if (e < 0)
      {
        reason = "canonical cycle: vertices " + std::to_string(walk[i]) + " and " +
          std::to_string(walk[(i + 1) % walk.size()]) + " are not joined by an edge";
        return false;
      }
      std::vector<int> piece = solver.EdgePaths[e];
      if (piece.front() != walk[i])
      {
        std::reverse(piece.begin(), piece.end());
      }
      path.insert(path.end(), piece.begin(), piece.end() - 1);
    }
    formOptions.CanonicalCycles.push_back(std::move(path));
  }
  if (!ComputeHolomorphicForms(solver.Triangles, fine, formOptions, forms, formError))
  {
    reason = "holomorphic forms failed: " + formError;
    return false;
  }
  out.SolverVertices = fine.NumberOfUsedVertices();
  out.SolverTriangles = fine.NumberOfFaces();
  // ∫ ζ along each quad edge: the sum over its pieces in the solver mesh (the forms are closed).
  out.Zeta = Eigen::MatrixXcd::Zero(topology.NumberOfEdges(), forms.Genus);
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    const std::vector<int>& path = solver.EdgePaths[e];
    for (size_t i = 1; i < path.size(); ++i)
    {
      const int piece = fine.FindEdge(path[i - 1], path[i]);
      const double sign = fine.EdgeVertices(piece)[0] == path[i - 1] ? 1.0 : -1.0;
      out.Zeta.row(e) += sign *
        (forms.HolomorphicReal.row(piece).cast<std::complex<double>>() +
          I * forms.HolomorphicImag.row(piece).cast<std::complex<double>>());
    }
  }
  return true;
}

SurfaceMesh RefineQuads(const SurfaceMesh& quads)
{
  const MeshTopology topology(quads.NumberOfPoints(), quads.Faces);
  SurfaceMesh fine;
  fine.Points = quads.Points;
  const int n = quads.NumberOfPoints();
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    const auto& ends = topology.EdgeVertices(e);
    fine.Points.push_back(0.5 * (quads.Points[ends[0]] + quads.Points[ends[1]]));
  }
  for (int f = 0; f < quads.NumberOfFaces(); ++f)
  {
    const int degree = quads.Faces.Degree(f);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int c = 0; c < degree; ++c)
    {
      centre += quads.Points[quads.Faces.Vertex(f, c)];
    }
    const int centreId = static_cast<int>(fine.Points.size());
    fine.Points.push_back(centre / degree);
    for (int c = 0; c < degree; ++c)
    {
      const int v = quads.Faces.Vertex(f, c);
      const int next = n + topology.FaceEdge(f, c);
      const int prev = n + topology.FaceEdge(f, (c + degree - 1) % degree);
      fine.Faces.Add({ v, next, centreId, prev });
    }
  }
  return fine;
}

std::vector<std::vector<int>> RefineWalks(const SurfaceMesh& quads, const std::vector<std::vector<int>>& walks)
{
  const MeshTopology topology(quads.NumberOfPoints(), quads.Faces);
  std::vector<std::vector<int>> refined;
  for (const std::vector<int>& walk : walks)
  {
    std::vector<int> longer;
    for (size_t i = 0; i < walk.size(); ++i)
    {
      const int e = topology.FindEdge(walk[i], walk[(i + 1) % walk.size()]);
      longer.push_back(walk[i]);
      if (e >= 0)
      {
        longer.push_back(quads.NumberOfPoints() + e);
      }
    }
    refined.push_back(std::move(longer));
  }
  return refined;
}

} // namespace cm
