// Closed quad meshes for the Abel–Jacobi tests that need no files: square-tiled surfaces (origamis), and a search
// for the automorphisms of a translation surface that explain when the residual vanishes by symmetry alone.
#pragma once

#include "MeshTopology.h"
#include "QuadMeshAnalysis.h"
#include "SurfaceMesh.h"

#include <complex>
#include <functional>
#include <numeric>
#include <queue>
#include <vector>

namespace cmtest
{

/// Square-tiled surface (origami): unit squares 0..N−1, square s glued on its right side to the left side of
/// right[s] and on its top side to the bottom of top[s], every square split k × k (k ≥ 3, so no two quads share
/// two edges). The quads are glued by translations; the cone points are the corners whose class has more than 4
/// corners (the cycles of the commutator). Vertex positions are deterministic pseudo-random points: only the
/// combinatorics matter (the quad-mesh metric makes every quad a unit square), the positions only have to give
/// non-degenerate quads for the validator.
inline cm::SurfaceMesh Origami(const std::vector<int>& right, const std::vector<int>& top, int k)
{
  const int n = static_cast<int>(right.size());
  auto local = [&](int s, int i, int j) { return (s * (k + 1) + j) * (k + 1) + i; };
  std::vector<int> parent(static_cast<size_t>(n) * (k + 1) * (k + 1));
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int a) { return parent[a] == a ? a : parent[a] = find(parent[a]); };
  for (int s = 0; s < n; ++s)
  {
    for (int t = 0; t <= k; ++t)
    {
      parent[find(local(s, k, t))] = find(local(right[s], 0, t));
      parent[find(local(s, t, k))] = find(local(top[s], t, 0));
    }
  }
  cm::SurfaceMesh mesh;
  std::vector<int> id(parent.size(), -1);
  unsigned state = 12345u;
  auto random = [&]()
  {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / static_cast<double>(1u << 24);
  };
  auto vertex = [&](int a)
  {
    int& v = id[find(a)];
    if (v < 0)
    {
      v = static_cast<int>(mesh.Points.size());
      mesh.Points.emplace_back(random(), random(), random());
    }
    return v;
  };
  for (int s = 0; s < n; ++s)
  {
    for (int j = 0; j < k; ++j)
    {
      for (int i = 0; i < k; ++i)
      {
        mesh.Faces.Add({ vertex(local(s, i, j)), vertex(local(s, i + 1, j)), vertex(local(s, i + 1, j + 1)),
          vertex(local(s, i, j + 1)) });
      }
    }
  }
  return mesh;
}

/// Number of orientation-preserving combinatorial automorphisms σ of a translation-surface quad mesh with
/// σ*(dz) = factor · dz (factor ∈ {1, −1, i, −i}; the identity is not counted for factor 1). Such a σ maps cones
/// to cones, so it is found by mapping one quad at a cone onto every quad at a cone, in every rotation, and
/// propagating across the edges. In genus 2 the hyperelliptic involution of M_Q is one with factor −1.
inline int CountAutomorphisms(const cm::SurfaceMesh& mesh, std::complex<double> factor)
{
  const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
  const Eigen::VectorXcd dz = cm::TranslationForm(topology);
  if (dz.size() == 0)
  {
    return 0;
  }
  const cm::FaceList& faces = mesh.Faces;
  const int nf = faces.Size();
  auto side = [&](int f, int c) { return double(topology.FaceEdgeSign(f, c)) * dz(topology.FaceEdge(f, c)); };
  std::vector<int> coneFaces;
  int seed = -1;
  for (int f = 0; f < nf; ++f)
  {
    for (int c = 0; c < 4; ++c)
    {
      if (topology.VertexDegree(faces.Vertex(f, c)) != 4)
      {
        coneFaces.push_back(f);
        seed = seed < 0 ? f : seed;
        break;
      }
    }
  }
  if (seed < 0)
  {
    return 0;
  }
  int count = 0;
  for (int image : coneFaces)
  {
    for (int offset = 0; offset < 4; ++offset)
    {
      std::vector<int> faceImage(nf, -1), faceOffset(nf, 0), vertexImage(mesh.NumberOfPoints(), -1);
      bool ok = true;
      auto assign = [&](int f, int g, int o)
      {
        faceImage[f] = g;
        faceOffset[f] = o;
        for (int c = 0; c < 4 && ok; ++c)
        {
          const int v = faces.Vertex(f, c), w = faces.Vertex(g, (c + o) % 4);
          if (vertexImage[v] < 0)
          {
            vertexImage[v] = w;
          }
          ok = ok && vertexImage[v] == w && std::abs(side(g, (c + o) % 4) - factor * side(f, c)) < 1e-12;
        }
      };
      assign(seed, image, offset);
      std::queue<int> queue;
      queue.push(seed);
      while (ok && !queue.empty())
      {
        const int f = queue.front();
        queue.pop();
        for (int c = 0; c < 4 && ok; ++c)
        {
          const int e = topology.FaceEdge(f, c), g = faceImage[f], o = faceOffset[f];
          const int eImage = topology.FaceEdge(g, (c + o) % 4);
          int h = -1, kh = 0, hImage = -1, kImage = 0;
          for (int s = 0; s < topology.NumberOfEdgeSides(e); ++s)
          {
            if (topology.GetEdgeSide(e, s).Face != f)
            {
              h = topology.GetEdgeSide(e, s).Face;
              kh = topology.GetEdgeSide(e, s).Corner;
            }
          }
          for (int s = 0; s < topology.NumberOfEdgeSides(eImage); ++s)
          {
            if (topology.GetEdgeSide(eImage, s).Face != g)
            {
              hImage = topology.GetEdgeSide(eImage, s).Face;
              kImage = topology.GetEdgeSide(eImage, s).Corner;
            }
          }
          if (h < 0 || hImage < 0)
          {
            ok = false;
            break;
          }
          const int o2 = ((kImage - kh) % 4 + 4) % 4;
          if (faceImage[h] < 0)
          {
            assign(h, hImage, o2);
            queue.push(h);
          }
          else
          {
            ok = faceImage[h] == hImage && faceOffset[h] == o2;
          }
        }
      }
      if (!ok)
      {
        continue;
      }
      bool identity = true;
      for (int f = 0; f < nf; ++f)
      {
        identity = identity && faceImage[f] == f && faceOffset[f] == 0;
      }
      if (!(identity && factor == std::complex<double>(1.0, 0.0)))
      {
        ++count;
      }
    }
  }
  return count;
}

} // namespace cmtest
