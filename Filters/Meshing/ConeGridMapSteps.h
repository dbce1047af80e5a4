// Internal steps of ConeGridMap.cxx: the cross field of a cone divisor and the affine elimination of the seamless
// map's transition constraints. Not installed.
#pragma once

#include "MeshTopology.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace cm
{
namespace conegrid
{

/// Orthonormal frame of a face (x along its first edge, y = n × x) and its corners in that frame.
struct FaceFrame
{
  Eigen::Vector3d X, Y;
  std::array<Eigen::Vector2d, 3> Q;
  double Area = 0.0;
};

std::vector<FaceFrame> FaceFrames(const SurfaceMesh& mesh, const MeshTopology& topology);

/// Angle of the 3D vector `v` in the frame of a face.
double AngleInFrame(const FaceFrame& frame, const Eigen::Vector3d& v);

/// The cross field of a cone divisor (ConeGridMap.h step 1).
struct CrossField
{
  std::vector<double> Theta;     // per face
  std::vector<int> Matching;     // per edge: the right face's chart is i^r × the left face's
  std::vector<char> TreeEdge;    // per edge: crossed by the dual spanning tree
  Eigen::VectorXd LogScale;      // u per vertex
  double VertexHolonomyError = 0.0;
  double MaxFrameMismatch = 0.0;
};

/// `kappa` per vertex: (4 − k)π/2 at a cone of valence k, 0 elsewhere (Σ κ = 2πχ).
bool ComputeCrossField(const SurfaceMesh& mesh, const MeshTopology& topology, const std::vector<FaceFrame>& frames,
  const Eigen::VectorXd& kappa, CrossField& field, std::string& error);

/// Linear equality constraints Σ a_j x_j = b eliminated one at a time: each eliminated variable is stored as an
/// affine expression in the others and expanded lazily in the variables still free.
class AffineElimination
{
public:
  struct Term
  {
    int Var;
    double Coef;
  };
  struct Expression
  {
    std::vector<Term> Terms; // free variables only after Expand
    double Constant = 0.0;
  };

  /// `priority` per variable: among the variables of a constraint the one with the lowest priority is eliminated.
  explicit AffineElimination(std::vector<int> priority);

  /// Adds Σ terms = rhs. Returns false when it contradicts the constraints before it (0 = c ≠ 0); a redundant
  /// constraint (0 = 0) is ignored.
  bool Add(const std::vector<Term>& terms, double rhs);
  /// var in the free variables.
  Expression Expand(int var);
  bool IsFree(int var) const { return this->Definition[var] < 0; }
  int PriorityOf(int var) const { return this->Priority[var]; }
  int NumberOfVariables() const { return static_cast<int>(this->Priority.size()); }

private:
  std::vector<int> Priority;
  std::vector<int> Definition; // index into Definitions or -1 (free)
  std::vector<Expression> Definitions;
};

} // namespace conegrid
} // namespace cm
