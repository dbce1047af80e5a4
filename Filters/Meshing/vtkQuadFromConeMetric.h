/**
 * @class   vtkQuadFromConeMetric
 * @brief   Quad mesh of a closed surface whose singular vertices are cones placed where the surface needs its
 *          resolution to change (or given): a vertex of valence k for each cone of angle kπ/2.
 *
 * Input: a closed, connected, oriented manifold triangle surface of any genus. When it has the point array
 * `ConeValence` (vtkConeMetric's output, or set by the user: one integer per point, 0 or 4 for a regular point)
 * and UseInputCones is on, those cones are used; otherwise they are placed (cm::PlaceCones: the cones
 * Gauss–Bonnet needs at the extremes of a constant-curvature metric, valence-3/5 pairs where the area factor of
 * the flat metric spreads, Abel–Jacobi moves). The quads are the integer iso-lines of the seamless grid map of the
 * cones' flat metric (cm::ComputeConeGridMap), checked by the same gate as the Strebel quads (closed oriented
 * manifold, Euler characteristic, Gauss–Bonnet, irregular exactly at the cones with their valences, no corner
 * folded against the surface). See Documentation/ConeMetric.md.
 *
 * Output 0: vtkPolyData of quads, oriented like the input; point data `Valence`, `Cone` (index of the cone at the
 * point, or −1), `InputFace`; cell data `ScaledJacobian` (vtkMeshQuality); field data `Method` ("cone_metric"),
 * `QuadCount`, `Cones`, `IrregularVertices`, `ClosedManifold`, `GaussBonnetResidual`, `FoldedQuads`,
 * `MinScaledJacobian`, `MeanScaledJacobian`, `HausdorffRelative` (symmetric, over the input's bounding-box
 * diagonal; −1 when not computed), `HausdorffQuadToInputRelative`, `HausdorffInputToQuadRelative`,
 * `ConesPlaced`, `MaxHolonomyDeviation` and `AreaSpread` (placed cones), `FitResidual`, `RoundedFitResidual`,
 * `RefinedFaces`, `StiffeningIterations`, `GridMapAttempts`, `WorkUsed` (cm::ConeQuadsOptions::WorkPerVertex),
 * `MinScaledJacobianBeforeQuality`, `QualitySweeps`,
 * `QualityMovedPoints` (cm::ConeQuadsOptions::QualityTarget), `PlacementMs`, `GridMapMs`, `ExtractionMs`,
 * `HausdorffMs` (the measurement's own time).
 * Output 1: the cones as vertices (point data `Valence`, `InputPoint`).
 * Output 2: the T-mesh patch layout: the motorcycle graph traced from the irregular vertices (cm::QuadLayout) as
 * polylines through the quad points (cell data `Trace`, `TraceEnd`: 0 at a cone, 1 on the boundary, 2 at a
 * T-junction, 3 head-on with another trace); output 0 gets cell data `PatchId` and field data `Patches`,
 * `RectangularPatches` (disks with 4 corners, none concave), `TJunctions`, `LayoutTraces`.
 *
 * Errors (empty output, RequestData returns 0): invalid or open surfaces, a malformed `ConeValence` array, a
 * divisor that violates Gauss–Bonnet (InvalidInput); a grid map that folds after refinement and stiffening, or
 * quads that fail the gate (the reason is given).
 */
#ifndef vtkQuadFromConeMetric_h
#define vtkQuadFromConeMetric_h

#include "cmFiltersMeshingModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>

namespace cm
{
struct ConeQuadsResult;
}

class CMFILTERSMESHING_EXPORT vtkQuadFromConeMetric : public vtkPolyDataAlgorithm
{
public:
  static vtkQuadFromConeMetric* New();
  vtkTypeMacro(vtkQuadFromConeMetric, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Target number of quads (default 4000).
  vtkSetClampMacro(TargetQuadCount, int, 1, VTK_INT_MAX);
  vtkGetMacro(TargetQuadCount, int);
  ///@}

  ///@{
  /// Placement: largest number of cones (−1, the default: the cones Gauss–Bonnet needs and 12 more) and the spread
  /// of the area factor at which the valence-3/5 pairs stop (default ln 4; cm::ConePlacementOptions).
  vtkSetClampMacro(MaxSingularities, int, -1, VTK_INT_MAX);
  vtkGetMacro(MaxSingularities, int);
  vtkSetClampMacro(TargetAreaDistortion, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TargetAreaDistortion, double);
  ///@}

  ///@{
  /// Placement on genus ≥ 1: cones first kept this many target quad edges apart, then, if no grid map of those
  /// passes, 0.08 √area apart (default 3; 0: only the latter;
  /// cm::ConeQuadsOptions::SeparationInTargetEdges).
  vtkSetClampMacro(ConeSeparation, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ConeSeparation, double);
  ///@}

  ///@{
  /// In [0, 1] (default 0): the grid map's target scale is the flat metric's to the power 1 − AreaBalance, so quads
  /// are more even in size where the cones leave the area factor uneven (cm::ConeGridMapOptions::AreaBalance).
  vtkSetClampMacro(AreaBalance, double, 0.0, 1.0);
  vtkGetMacro(AreaBalance, double);
  ///@}

  ///@{
  /// Use the input's `ConeValence` point array when present (default on).
  vtkSetMacro(UseInputCones, bool);
  vtkGetMacro(UseInputCones, bool);
  vtkBooleanMacro(UseInputCones, bool);
  ///@}

  ///@{
  /// Compute the Hausdorff distance to the input (field data). Default on.
  vtkSetMacro(ComputeHausdorff, bool);
  vtkGetMacro(ComputeHausdorff, bool);
  vtkBooleanMacro(ComputeHausdorff, bool);
  ///@}

  /// Whether the last update failed because of its input rather than a numerical failure.
  vtkGetMacro(InvalidInput, bool);

#if !defined(__VTK_WRAP__)
  /// Everything the last successful update computed (C++ only; points in the input's units).
  const cm::ConeQuadsResult* GetResult() const { return this->Result.get(); }
#endif

protected:
  vtkQuadFromConeMetric();
  ~vtkQuadFromConeMetric() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int TargetQuadCount = 4000;
  int MaxSingularities = -1;
  double TargetAreaDistortion = 1.3862943611198906;
  double ConeSeparation = 3.0;
  double AreaBalance = 0.0;
  bool UseInputCones = true;
  bool ComputeHausdorff = true;
  bool InvalidInput = false;
  std::unique_ptr<cm::ConeQuadsResult> Result;

private:
  vtkQuadFromConeMetric(const vtkQuadFromConeMetric&) = delete;
  void operator=(const vtkQuadFromConeMetric&) = delete;
};

#endif
