// Internal steps of ConeGridMap.cxx: the cross field of a cone divisor and the affine elimination of the seamless
// map's transition constraints. Not installed.
#pragma once

#include "ConeGridMap.h"
#include "MeshTopology.h"
#include "SparseCholesky.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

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

/// 2π − the angle sum at every vertex (on the boundary this is π more than the geodesic turning π − Σθ).
Eigen::VectorXd AngleDefects(const SurfaceMesh& mesh, const MeshTopology& topology);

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
  /// The rotation given to the whole field so that the cones' offsets lie along the grid's axes (radians).
  double AlignmentAngle = 0.0;
  /// |Σ ℓ e^{4iψ}| / Σ ℓ over the cones' nearest-cone offsets (length ℓ, direction ψ): 1 when they all lie along
  /// two perpendicular directions (computed with at least 3 cones; 0 otherwise).
  double AlignmentConcentration = 0.0;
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

// The least-squares problem: per face A_f (|∇U − a_f|² + |∇V − b_f|²) over the wedge values (variable 2w + k).
struct FitProblem
{
  Eigen::SparseMatrix<double> Stiffness; // 2W × 2W
  Eigen::VectorXd Load;                  // 2W
  double TargetNorm = 0.0;               // Σ A_f |target|²
  std::vector<std::array<Eigen::Vector2d, 3>> Gradients; // ∇φ_c per face (face frame)
  std::vector<std::array<Eigen::Vector2d, 2>> Targets;   // target ∇U, ∇V per face
};

// The fit in the variables left free by the transition constraints: z = M y + c for the wedge values, and
// H y = g with H = Mᵀ K M, factored once.
struct ReducedFit
{
  std::vector<int> Column; // per variable: its column if free, else -1
  int NumFree = 0;
  std::vector<AffineElimination::Expression> Expansion; // per variable, in the free variables
  SparseCholesky Cholesky;
  Eigen::VectorXd Y0; // the unconstrained minimizer
};

// The fit of ∇(U, V) to the frame scaled by s e^u, per face weighted by weight[f].
FitProblem BuildFit(const MeshTopology& topology, const std::vector<FaceFrame>& frames, const CrossField& field,
  double scale, const std::vector<int>& wedge, int numWedges, const std::vector<double>& weight);

// Eliminates the constraints of `elimination` from the fit, factors H once and solves for y0.
bool ReduceFit(const FitProblem& fit, AffineElimination& elimination, int numWedgeVariables, ReducedFit& reduced,
  std::string& error);

// The value of an expression in the free variables at y, and the value of every variable.
double Evaluate(const ReducedFit& reduced, const AffineElimination::Expression& x, const Eigen::VectorXd& y);

Eigen::VectorXd VariableValues(const ReducedFit& reduced, const Eigen::VectorXd& y);

// Relative least-squares residual ‖∇P − target‖ / ‖target‖ (area-weighted) of the wedge values.
double FitResidual(const MeshTopology& topology, const std::vector<FaceFrame>& frames, const FitProblem& fit,
  const std::vector<int>& wedge, const Eigen::VectorXd& values);

// Greedy rounding (Bommes et al. 2009) of the integer unknowns, one at a time, the closest to an integer first:
// each becomes a constraint a·y = n of the fit, whose minimizer is y = y0 − W μ with W = H⁻¹ Cᵀ (one solve per
// constraint with the single factorization) and (C W) μ = C y0 − n. An unknown that the constraints before it
// already determine is not constrained again: it must be an integer, or no grid map with these cones exists.
// `groups` of integer quantities are rounded in order (the cones, then the translations); `rounded` gets each
// constrained unknown with its integer.
bool RoundGreedily(const std::vector<std::vector<int>>& groups, const AffineElimination& elimination,
  ReducedFit& reduced, Eigen::VectorXd& y, std::vector<std::pair<AffineElimination::Expression, double>>& rounded,
  ConeGridMap& result, std::string& error);

// Multiplies by `factor` the weight of every face whose corners all lie within `radius` (chart length, grid
// steps) of a cone, measured by Dijkstra over the edges with their lengths in the map `values`; returns how many.
int MarkConeDisks(const MeshTopology& topology, const std::vector<int>& wedge, const Eigen::VectorXd& values,
  const std::vector<Cone>& cones, double radius, double factor, std::vector<double>& weight);

// The faces the map folds (its chart not positively oriented) and per face the distortion |J − target| / |target|,
// J the map's Jacobian in the face frame (at least 4 on a folded face).
int FoldsAndDistortion(const MeshTopology& topology, const FitProblem& fit, const std::vector<int>& wedge,
  const Eigen::VectorXd& values, std::vector<double>& distortion);

} // namespace conegrid
} // namespace cm
