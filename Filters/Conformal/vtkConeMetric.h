/**
 * @class   vtkConeMetric
 * @brief   Flat metric with cone angles kπ/2 (a quad-mesh metric) in the conformal class of a surface.
 *
 * Input: a connected, consistently oriented manifold triangle surface, closed or with boundary, of any genus, and
 * a cone divisor: the point data array `ConeValence` (integers; the valence k of each vertex, angle kπ/2; 0 and
 * the regular values 4 inside, 2 on the boundary mean no cone) and/or the cones added with AddCone (which win
 * over the array). The divisor must satisfy Gauss–Bonnet: Σ_inside (4 − k) + Σ_boundary (2 − k) = 4χ.
 *
 * Output: the input surface with point data `ConformalFactor` (u: the flat metric scales lengths by
 * e^{(u_i + u_j)/2}, normalised to the input's area), `AreaFactor` (e^{2u}) and `ConeValence` (the target valence
 * of every vertex), and field data `CurvatureError` (max |angle sum − kπ/2|, radians), `NewtonIterations`,
 * `PtolemyFlips`, `LogAreaFactorSpread` (ln max/min e^{2u}), and on closed surfaces of genus ≥ 1
 * `HolonomyRotation` (per canonical loop a1..ag, b1..bg: the rotation of parallel transport modulo π/2 in
 * (−π/4, π/4]), `HolonomyLoops` (their names), `MaxHolonomyDeviation`, `AbelJacobiResidual` (|μ(D − 4(φ))|
 * modulo the Jacobian lattice over its shortest vector, with the zeros of φ at vertices), `AbelJacobiValue` (g
 * complex values) and `HolonomyResidual` (the same residual read from the holonomy: exact for the discrete metric,
 * and the figure the refusal message gives).
 *
 * Output 1 (closed surfaces of genus ≥ 1): the canonical loops a1..ag, b1..bg as polylines on the surface, with
 * cell data `LoopName` (string), `LoopIndex` (0..2g−1) and `HolonomyRotation`, so that the loop a refusal names
 * can be seen.
 *
 * Method (Documentation/ConeMetric.md): Newton's method on the convex discrete conformal energy
 * (Springborn–Schröder–Pinkall 2008) from the intrinsic Delaunay triangulation, kept Delaunay by Ptolemy flips
 * (Gillespie–Springborn–Crane 2021), so it converges for every divisor that satisfies Gauss–Bonnet.
 *
 * With PlaceCones on, the filter chooses the divisor itself (closed surfaces; cm::PlaceCones,
 * Documentation/ConeMetric.md): the cones Gauss–Bonnet needs, valence-3/5 pairs where the area factor spreads
 * most (at most MaxSingularities cones, until the spread is within TargetAreaDistortion), then moves towards the
 * Abel–Jacobi condition. The given cones are ignored then; field data adds `AreaSpread` (the placement's
 * percentile spread) and the output's `ConeValence` holds the cones chosen.
 *
 * Errors (empty output, RequestData returns 0): invalid surfaces, several components, an invalid divisor (with
 * the reason: a point id out of range, a valence < 1, Gauss–Bonnet violated with both sides given), and, with
 * RequireQuadHolonomy (default on), a divisor whose holonomy is not in quarter turns: no quad mesh has these
 * singularities (seed 001's holonomy / Abel–Jacobi condition); the message names the loop, its rotation and the
 * Abel–Jacobi residual.
 */
#ifndef vtkConeMetric_h
#define vtkConeMetric_h

#include "cmFiltersConformalModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>
#include <utility>
#include <vector>

namespace cm
{
struct ConeMetric;
struct SurfaceMesh;
class MeshTopology;
}

class CMFILTERSCONFORMAL_EXPORT vtkConeMetric : public vtkPolyDataAlgorithm
{
public:
  static vtkConeMetric* New();
  vtkTypeMacro(vtkConeMetric, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Cones given by point id and valence (in addition to the ConeValence array, and winning over it).
  void AddCone(vtkIdType pointId, int valence);
  void RemoveAllCones();
  int GetNumberOfCones() const { return static_cast<int>(this->Cones.size()); }
  ///@}

  ///@{
  /// Name of the point data array with the valences. Default "ConeValence".
  vtkSetStringMacro(ConeValenceArrayName);
  vtkGetStringMacro(ConeValenceArrayName);
  ///@}

  ///@{
  /// Newton stops when every angle sum is within Tolerance (radians) of its target. Defaults 1e-10, 100.
  vtkSetClampMacro(Tolerance, double, 1e-15, 1.0);
  vtkGetMacro(Tolerance, double);
  vtkSetClampMacro(MaxIterations, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaxIterations, int);
  ///@}

  ///@{
  /// Refuse a divisor whose holonomy on some canonical loop is more than HolonomyTolerance (radians) from a
  /// multiple of π/2. Defaults on, 1e-3. Off: the metric is returned with a warning.
  vtkSetMacro(RequireQuadHolonomy, bool);
  vtkGetMacro(RequireQuadHolonomy, bool);
  vtkBooleanMacro(RequireQuadHolonomy, bool);
  vtkSetClampMacro(HolonomyTolerance, double, 0.0, 0.7854);
  vtkGetMacro(HolonomyTolerance, double);
  ///@}

  ///@{
  /// Choose the cones instead of taking them (default off), with at most MaxSingularities cones (−1: those
  /// Gauss–Bonnet needs and 12 more) and the spread ln(e^{2u} at the 95th / 5th area percentile) to aim for
  /// (default ln 4). The holonomy requirement applies with HolonomyTolerance unless RequireQuadHolonomy is off;
  /// cones at vertices leave a rotation of the order of the edge length, so PlaceCones warns instead of failing.
  vtkSetMacro(PlaceCones, bool);
  vtkGetMacro(PlaceCones, bool);
  vtkBooleanMacro(PlaceCones, bool);
  vtkSetClampMacro(MaxSingularities, int, -1, VTK_INT_MAX);
  vtkGetMacro(MaxSingularities, int);
  vtkSetClampMacro(TargetAreaDistortion, double, 0.0, 1e3);
  vtkGetMacro(TargetAreaDistortion, double);
  ///@}

  /// Whether the last update failed because of its input (surface or divisor) rather than numerically.
  vtkGetMacro(InvalidInput, bool);

#if !defined(__VTK_WRAP__)
  /// Everything the last successful update computed (C++ only).
  const cm::ConeMetric* GetResult() const { return this->Result.get(); }
#endif

protected:
  vtkConeMetric();
  ~vtkConeMetric() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::vector<std::pair<vtkIdType, int>> Cones;
  char* ConeValenceArrayName = nullptr;
  double Tolerance = 1e-10;
  int MaxIterations = 100;
  bool RequireQuadHolonomy = true;
  double HolonomyTolerance = 1e-3;
  bool PlaceCones = false;
  int MaxSingularities = -1;
  double TargetAreaDistortion = 1.3862943611198906;
  double AreaSpread = 0.0;
  bool InvalidInput = false;
  std::unique_ptr<cm::ConeMetric> Result;

  /// The metric of the given cones, or of the cones PlaceCones chooses (then `placed` is set).
  bool ComputeMetric(vtkPolyData* input, const cm::SurfaceMesh& mesh, const cm::MeshTopology& topology,
    cm::ConeMetric& metric, bool& placed, std::string& error);

private:
  vtkConeMetric(const vtkConeMetric&) = delete;
  void operator=(const vtkConeMetric&) = delete;
};

#endif
