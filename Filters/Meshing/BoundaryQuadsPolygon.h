// Internal to the polygon map of the boundary-aligned quads (BoundaryQuadsPolygon.cxx, BoundaryQuadsPolygonMetric.cxx):
// the loops as rectilinear polygons and what the flat metric shares. Pure C++ (Eigen).
#pragma once

#include "BoundaryQuadsSteps.h"

#include "ConeGridMapSteps.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>
#include <string>
#include <vector>

namespace cm
{
namespace boundaryquads
{

/// One boundary loop as a rectilinear polygon.
struct LoopPolygon
{
  int Loop = 0;                         // index in topology.BoundaryLoops()
  std::vector<int> Vertices;            // the loop, surface on the left
  std::vector<double> Arc;              // LoopArc of Vertices: arc length to each vertex, Arc.back() the length
  std::vector<PolygonCorner> Corners;   // positions in Vertices
  int Index = 0;                        // #convex − #reflex: 4 for the outer loop, −4 for a hole
  int Start = 0;                        // direction of side 0 (0 +x, 1 +y, 2 −x, 3 −y)
  std::vector<int> Direction;           // per side
  std::vector<double> Length;           // flat length per side
  std::vector<Eigen::Vector2i> Q;       // integer corner positions
  std::vector<std::vector<int>> Sides;  // the vertex path of each side, corner to corner
  /// A smooth hole (no right-angle turn): 4 reflex corners chosen at quarters of its length from arc length
  /// Offset, turned until its sides are parallel to the outer loop's in the flat metric.
  bool Chosen = false;
  double Offset = 0.0;
  double Rotation = 0.0; // signed deviation of the hole's sides from a quarter turn (OrientHoles)

  int Size() const { return static_cast<int>(this->Corners.size()); }
  Eigen::Vector2i End(int k) const { return this->Q[(k + 1) % this->Size()]; }
  bool Vertical(int k) const { return this->Direction[k] % 2 == 1; }
};

/// What the flat metric, the transport and the fit share, computed once: the face frames, the cotan weights, −K
/// (Σθ − 2π inside, Σθ − π on the boundary) and the Laplacian with one vertex pinned, factored once for every
/// choice of corners.
struct MetricContext
{
  MetricContext(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::VectorXd& weights,
    const Eigen::SparseMatrix<double>& laplacian, int pinned)
    : Frames(conegrid::FaceFrames(mesh, topology))
    , Weights(weights)
    , MinusK(-conegrid::AngleDefects(mesh, topology))
    , Fixed(topology.NumberOfVertices(), 0)
  {
    for (const auto& loop : topology.BoundaryLoops())
    {
      for (int w : loop)
      {
        this->MinusK[w] += 3.14159265358979323846; // π
      }
    }
    MarkUnused(topology, this->Fixed);
    this->Fixed[pinned] = 1;
    this->Solver = std::make_unique<DirichletSolver>(laplacian, this->Fixed);
  }

  std::vector<conegrid::FaceFrame> Frames;
  const Eigen::VectorXd& Weights;
  Eigen::VectorXd MinusK;
  std::vector<char> Fixed;
  std::unique_ptr<DirichletSolver> Solver;
};

/// Every loop as a rectilinear polygon with its corners (sharp right-angle turns, chosen reflex corners on smooth
/// holes, chosen convex ones on a smooth outer loop); the outer loop first. Empty, with `reason`, when the loops do
/// not make rectilinear polygons (see the definition).
std::vector<LoopPolygon> LoopPolygons(const SurfaceMesh& mesh, const MeshTopology& topology, double tolerance,
  double gridStep, std::string* reason = nullptr);

/// The flat metric of the corners and the holes' orientation, the chosen corners of smooth holes turned until the
/// holes' sides are parallel to the outer loop's: `u` the log conformal factor, `theta` per face the angle of the
/// metric's parallel field (+x of the developing map) in the face's frame.
bool TurnChosenHoles(const SurfaceMesh& mesh, const MeshTopology& topology, const MetricContext& context,
  std::vector<LoopPolygon>& loops, Eigen::VectorXd& u, std::vector<double>& theta, std::string& error);

} // namespace boundaryquads
} // namespace cm
