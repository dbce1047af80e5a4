// Refinement of the stars of singular vertices (zeros of ω, cones of a cone metric), shared by the Strebel quads
// (QuadMeshing.cxx) and the cone quads (ConeQuads.cxx). A cone of angle Θ multiplies the angles around it by
// Θ / 2π in the charts of a grid map: a star triangle subtending more than π · 2π/Θ there cannot be a straight
// chart triangle (an obtuse corner at a simple zero folds). Every edge of the star's one-ring that subtends more
// than a bound at the vertex (the corner angle for the edges opposite it, else the angle in the tangent plane) is
// split where the bisector of that angle meets it, widest first. The original vertices keep their ids, forms
// given per face chart are refined exactly (linear along the split edge, so closedness and every period are
// kept), and each refined face records the input face it lies in with the input-face barycentric coordinates of
// its corners. Pure C++ (Eigen).
#pragma once

#include "MeshTopology.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <array>
#include <memory>
#include <vector>

namespace cm
{

struct RefinedMesh
{
  SurfaceMesh Mesh;
  std::unique_ptr<MeshTopology> Topology;
  Eigen::VectorXd DU, DV;
  std::vector<int> Parent;
  std::vector<Eigen::Matrix3d> Corners; // row c: barycentric coordinates of corner c in the parent face
  int Splits = 0;
};

// A face of the mesh being refined.
struct RefinedFace
{
  std::array<int, 3> V;
  std::array<Eigen::Vector2d, 3> Chart; // the forms' face chart, consistent across edges up to translation
  Eigen::Matrix3d Bary;
  int Parent;
};

// The faces of the input mesh with their charts of (du, dv) (zero vectors when there are no forms), each its own
// parent.
std::vector<RefinedFace> InitialFaces(const MeshTopology& topology, const Eigen::VectorXd& du, const Eigen::VectorXd& dv);

// The widest angle above `maxAngle` an edge of the star of z's one-ring subtends at z (for an edge opposite z: the
// corner angle, else the angle in the tangent plane at z): its face and the corner opposite it. False when no edge
// is that wide (or z has no tangent plane).
bool WidestStarEdge(const std::vector<Eigen::Vector3d>& points, const std::vector<RefinedFace>& faces, int z,
  double maxAngle, int& widest, int& corner);

// Splits the edge opposite `corner` of face `widest`, from a = V[corner + 1] to b = V[corner + 2], at
// a + t (b − a), with the charts and the barycentric coordinates interpolated linearly (the forms stay exactly
// closed with the same periods). False when the edge has no second face.
bool SplitEdge(std::vector<Eigen::Vector3d>& points, std::vector<RefinedFace>& faces, int widest, int corner, double t);

// Splits the edge opposite `corner` of face `widest` where the bisector of the angle it subtends at z meets it.
bool SplitAtBisector(std::vector<Eigen::Vector3d>& points, std::vector<RefinedFace>& faces, int z, int widest,
  int corner);

// Splits the widest edge of z's star at the bisector until none subtends more than `maxAngle` at z, at most
// `maxSplits` times; returns the number of splits.
int RefineStar(std::vector<Eigen::Vector3d>& points, std::vector<RefinedFace>& faces, int z, double maxAngle,
  int maxSplits);

// Every face of `faces` split into four at its edge midpoints (one new point per edge, shared by its two faces;
// the original points keep their ids): the same polyhedral surface, four times the faces.
void SubdivideAtMidpoints(std::vector<Eigen::Vector3d>& points, std::vector<RefinedFace>& faces);

// Points on the refined mesh's faces (a face and barycentric coordinates each), moved to its parent faces.
void MapToParentFaces(const RefinedMesh& refined, std::vector<int>& pointFace,
  std::vector<Eigen::Vector3d>& pointBarycentric, std::vector<int>& faces);

// The refined mesh, its topology, parents and corner coordinates, and the forms read off the face charts.
void AssembleRefinedMesh(const std::vector<Eigen::Vector3d>& points, const std::vector<RefinedFace>& faces,
  RefinedMesh& refined);

} // namespace cm
