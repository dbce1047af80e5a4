// Moving the points of a quad mesh on the triangle surface they lie on, connectivity kept: a point moves in the
// tangent plane of its triangle and is projected back to the closest surface point near it, never across a thin
// part to its other side. Shared by the cube-map quads (which untangle their folds with it) and the cone quads
// (which raise their worst corners). Pure C++ (Eigen), no VTK.
#pragma once

#include <Eigen/Core>

#include <array>
#include <functional>
#include <utility>
#include <vector>

namespace cm
{

/// Closest point of the triangle (a, b, c) to p, and its barycentric coordinates there.
Eigen::Vector3d ClosestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
  const Eigen::Vector3d& c, Eigen::Vector3d& bary);

class QuadSurfaceRelaxation
{
public:
  /// The surface (a closed or open oriented manifold triangle mesh) and the quads on it: every point lies in
  /// triangle pointFace[p] at barycentric coordinates pointBarycentric[p]. Points, faces and barycentrics are
  /// updated in place by Sweep.
  QuadSurfaceRelaxation(const std::vector<Eigen::Vector3d>& surfacePoints,
    const std::vector<std::array<int, 3>>& triangles, const std::vector<std::array<int, 4>>& quads,
    std::vector<Eigen::Vector3d>& points, std::vector<int>& pointFace, std::vector<Eigen::Vector3d>& pointBarycentric);

  /// Scaled Jacobian of corner c of quad q against the unit normal of the triangle under the corner's point.
  double SurfaceCorner(int q, int c) const;
  /// The worst SurfaceCorner that moving point p changes: its own corners and the two next to each.
  double WorstSurfaceCornerAround(int p) const;
  /// The scaled Jacobian of quad q (cm::QuadScaledJacobian, Verdict's measure), and the worst among the quads at p.
  double QuadJacobian(int q) const;
  double WorstQuadAround(int p) const;
  /// Quads with a corner whose SurfaceCorner is ≤ 0.
  int FoldedQuads() const;
  /// The points of the quads for which `selected(q)` holds, and their edge neighbours.
  std::vector<char> PointsAround(const std::function<bool(int)>& selected) const;

  /// One Gauss–Seidel sweep over the `active` points: candidates towards the mean of the edge neighbours and of the
  /// quads' centroids, at full, half and quarter step, in the tangent plane, at most one mean edge of the point,
  /// projected to the surface. The candidate with the largest objective(p) is kept if that is above the objective
  /// before and accept(before, after) holds; otherwise the point stays. Returns the number of points moved.
  int Sweep(const std::vector<char>& active, const std::function<double(int)>& objective,
    const std::function<bool(double, double)>& accept);

  /// The sweep that unfolds quads (the cube-map, boundary and Strebel quads use it): over the points of quads with
  /// a corner folded against the surface and their edge neighbours, except those with fixed[p] (boundary points,
  /// zeros; empty: none), a move kept when it raises the worst SurfaceCorner it changes where one was folded, or
  /// keeps it ≥ min(before, 0.2) elsewhere. Only the folded quads' neighbourhoods move: relaxing every point
  /// pulls a grid out of protrusions (GenusZero.md). With `quadJacobian` the quads' own scaled Jacobians
  /// (WorstQuadAround) count too: non-convex quads are moved like folded ones, and no move makes a quad
  /// non-convex. Returns the number of points moved.
  int UnfoldSweep(const std::vector<char>& fixed, bool quadJacobian);
  /// UnfoldSweep at most maxSweeps times, while a quad folds (or, with quadJacobian, is non-convex) and
  /// a sweep still moves a point. Returns the sweeps made.
  int Unfold(const std::vector<char>& fixed, int maxSweeps, bool quadJacobian);
  /// Quality sweeps: the points of the quads whose QuadJacobian is below `target`, and their edge neighbours, move
  /// to the candidate that raises the worst quad at them (WorstQuadAround), never to one that folds a corner against
  /// the surface; at most maxSweeps sweeps, while a quad is below target and a sweep moves a point. A quad next to
  /// two close singular vertices or on a sharp bend can come out of its layout with a corner of a few degrees
  /// although its neighbours would let it open. Returns the sweeps made.
  int RaiseWorstQuads(double target, int maxSweeps);

  const Eigen::Vector3d& FaceNormal(int f) const { return this->Normal[f]; }
  /// (quad, corner) pairs at each point.
  const std::vector<std::vector<std::pair<int, int>>>& CornersAt() const { return this->Corners; }
  /// Each point's outgoing edge neighbours (each quad edge once per point).
  const std::vector<std::vector<int>>& Adjacent() const { return this->Neighbours; }

private:
  Eigen::Vector3d Project(const Eigen::Vector3d& x, double radius, int& face, Eigen::Vector3d& bary);

  const std::vector<Eigen::Vector3d>& P;
  const std::vector<std::array<int, 3>>& Triangles;
  const std::vector<std::array<int, 4>>& Quads;
  std::vector<Eigen::Vector3d>& X;
  std::vector<int>& Face;
  std::vector<Eigen::Vector3d>& Bary;
  std::vector<Eigen::Vector3d> Normal;
  std::vector<std::array<int, 3>> FaceNeighbour;
  std::vector<unsigned> Stamp;
  unsigned Query = 0;
  std::vector<int> Queue;
  std::vector<std::vector<std::pair<int, int>>> Corners;
  std::vector<std::vector<int>> Neighbours;
};

} // namespace cm
