/**
 * @class   vtkStrebelDifferential
 * @brief   Strebel differential Φ = ω² of a closed surface: a foliation by closed leaves, cut into cylinders.
 *
 * Orientable mode (the only one so far): Im ω = h is the harmonic 1-form with integer periods c on a canonical
 * homology basis, ω = −*h + i h, so every horizontal leaf of Φ is a closed curve — a level set of the
 * circle-valued harmonic function s = ∫ h mod 1 (the leaf coordinate). The critical leaves through the zeros of ω
 * cut the surface into cylinders. The class c is
 * - MERIDIANS (default): c = 0 on the loops that bound inside the solid the surface encloses (a_1..a_g) and 1 on
 *   each b_i, so every leaf is a meridian-type curve — what hex sweeping needs;
 * - LONGITUDES: c = 0 on the loops that bound outside (b_1..b_g) and 1 on each a_i;
 * - EXPLICIT_PERIODS: the 2g integers given with SetPeriod (on a_1..a_g, b_1..b_g).
 * The canonical basis is adapted to the solid (a_i bound inside, b_i outside; linking numbers of pushed-off
 * loops) whenever the surface bounds one; output 3 shows the cycles used.
 *
 * Input: a closed, connected, consistently oriented manifold triangle surface of genus g ≥ 1.
 *
 * Output 0: the surface with cell arrays `OmegaReal` and `OmegaImag` (per-triangle vectors of Re ω = −*h and
 * Im ω = h; Φ = ω²) and `Cylinder` (the cylinder holding most of the triangle), point arrays `LeafCoordinate`
 * (s in [0, 1)) and `ZeroOrder` (order of ω's zero, 0 elsewhere; Φ has twice the order), and field data
 * `Genus`, `StrebelMode`, `StrebelClass`, `Periods` (the class on a_1..a_g, b_1..b_g), `CycleBasis` ("solid" or
 * "tree-cotree"), `BoundsSolid`, `Scale`, `ZeroCount`, `Zeros` (tuples vertex, order of ω, order of Φ),
 * `CriticalValues`, `NumberOfCylinders`, `CylinderHeights`, `CylinderCircumferences`, `CylinderAreas`,
 * `CylinderStarPeriods` (|∮ *h| on each core leaf), `CylinderCoreCrossings` (per cylinder, 2g tuples: how often
 * a_1..a_g, b_1..b_g cross its core leaf towards increasing s), `TotalArea` (lengths × Scale, areas × Scale², in the |Φ|
 * metric), `MergedCriticalLevels`, `ContinuityError`, `PeriodError`, `ClosednessError`, and the foliation itself,
 * exactly, as edge cochains: `FoliationH` (h = Im ω) and `FoliationStarH` (*h; Re ω = −*h), one double per edge.
 * Edge order (canonical, it depends only on the triangle connectivity, as cm::MeshTopology numbers edges): every
 * unordered pair {p, q} of point ids joined by a side of a polygon is one edge, oriented from the lower id to the
 * higher one, and the edges are sorted lexicographically by (lower id, higher id); the value on an edge is the
 * integral of the form from its lower-id end to its higher-id end. vtkQuadFromFoliation builds its quads from these
 * arrays (and `Zeros`) instead of recomputing the forms.
 * Output 1: the critical graph — critical horizontal trajectories from zero to zero — as polylines (cell data
 * `Level`, `CriticalValue`, `StartZero`, `EndZero`; point data `LeafCoordinate`).
 * Output 2: a picture of the two foliations: horizontal leaves at s = (j + ½)/n, n = LeavesPerUnit, and vertical
 * trajectories spaced 1/n in the |Φ| metric across each cylinder (cell data `Kind` = 1 horizontal / 2 vertical,
 * `Cylinder`, `Value`; point data `LeafCoordinate`).
 * Output 3: the canonical cycles as closed polylines (point data `VertexId`; cell data `CycleKind` 0 = a, 1 = b,
 * `CycleIndex`, `CycleBounds` 1 inside / 2 outside / 0 unknown, `Period` = c on the cycle), in the format of
 * vtkHolomorphicOneForm's output 1.
 *
 * Errors (empty outputs, RequestData returns 0): invalid surface, genus 0, wrong number of periods, non-integer
 * or zero class, meridians/longitudes on a surface that does not bound a solid (self-intersecting) unless
 * FallBackToTreeCotree is on.
 * See Documentation/StrebelDifferential.md.
 */
#ifndef vtkStrebelDifferential_h
#define vtkStrebelDifferential_h

#include "cmFiltersConformalModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>
#include <vector>

namespace cm
{
struct HolomorphicForms;
struct StrebelResult;
struct SurfaceSummary;
}

class CMFILTERSCONFORMAL_EXPORT vtkStrebelDifferential : public vtkPolyDataAlgorithm
{
public:
  static vtkStrebelDifferential* New();
  vtkTypeMacro(vtkStrebelDifferential, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Which Strebel differential: ORIENTABLE (Φ = ω², the only mode so far; the pants-decomposition mode with
  /// 3g − 3 cylinders is planned).
  enum Modes
  {
    ORIENTABLE = 0
  };
  vtkSetClampMacro(Mode, int, ORIENTABLE, ORIENTABLE);
  vtkGetMacro(Mode, int);
  ///@}

  ///@{
  /// The integral cohomology class c of h = Im ω: MERIDIANS (default), LONGITUDES or EXPLICIT_PERIODS.
  enum CohomologyClasses
  {
    MERIDIANS = 0,
    LONGITUDES = 1,
    EXPLICIT_PERIODS = 2
  };
  vtkSetClampMacro(CohomologyClass, int, MERIDIANS, EXPLICIT_PERIODS);
  vtkGetMacro(CohomologyClass, int);
  void SetCohomologyClassToMeridians() { this->SetCohomologyClass(MERIDIANS); }
  void SetCohomologyClassToLongitudes() { this->SetCohomologyClass(LONGITUDES); }
  void SetCohomologyClassToExplicitPeriods() { this->SetCohomologyClass(EXPLICIT_PERIODS); }
  ///@}

  ///@{
  /// The explicit class: 2g integer periods on a_1..a_g, b_1..b_g (used with EXPLICIT_PERIODS). Given as reals so
  /// that a non-integer is reported rather than rounded.
  void SetNumberOfPeriods(int n);
  int GetNumberOfPeriods() const { return static_cast<int>(this->Periods.size()); }
  void SetPeriod(int i, double value);
  double GetPeriod(int i) const;
  void ClearPeriods() { this->SetNumberOfPeriods(0); }
  ///@}

  ///@{
  /// Leaf rows per unit of the class (the resolution used downstream): heights, circumferences and areas are
  /// reported in the |Φ| metric times Scale (areas Scale²). Default 1.
  vtkSetClampMacro(Scale, double, 1e-12, VTK_DOUBLE_MAX);
  vtkGetMacro(Scale, double);
  ///@}

  ///@{
  /// Estimate of the Hodge star giving *h (as in vtkHolomorphicOneForm): GALERKIN or SYMMETRIZED (default).
  enum HodgeStarEstimates
  {
    GALERKIN = 0,
    SYMMETRIZED = 1
  };
  vtkSetClampMacro(HodgeStar, int, GALERKIN, SYMMETRIZED);
  vtkGetMacro(HodgeStar, int);
  ///@}

  ///@{
  /// Use the canonical basis adapted to the solid for explicit periods too (default on). Meridians and longitudes
  /// always use it. When the surface does not bound a solid, explicit periods fall back to the tree-cotree
  /// canonical basis with a warning.
  vtkSetMacro(AdaptCyclesToSolid, vtkTypeBool);
  vtkGetMacro(AdaptCyclesToSolid, vtkTypeBool);
  vtkBooleanMacro(AdaptCyclesToSolid, vtkTypeBool);
  ///@}

  ///@{
  /// MERIDIANS or LONGITUDES on a surface that does not bound a solid (self-intersecting, loops that cannot be
  /// pushed off, inconsistent linking numbers): off (default) fails with the reason; on uses the same periods
  /// (0 on a_i and 1 on b_i, resp. 1 on a_i and 0 on b_i) on the tree-cotree canonical basis of
  /// vtkHolomorphicOneForm instead, with a warning (StrebelClass "explicit", CycleBasis "tree-cotree"). One run
  /// either way: when the surface bounds a solid the result is exactly that of the class.
  vtkSetMacro(FallBackToTreeCotree, vtkTypeBool);
  vtkGetMacro(FallBackToTreeCotree, vtkTypeBool);
  vtkBooleanMacro(FallBackToTreeCotree, vtkTypeBool);
  ///@}

  ///@{
  /// Critical levels closer than their zeros' resolution (the variation of s over the zeros' 1-rings, summed, ×
  /// this factor) form one thick critical level, so that a saddle connection split by the discretization does not
  /// become a spurious sliver cylinder. 0: the exact cylinders of the piecewise-linear leaf coordinate. Default 1.
  vtkSetClampMacro(CriticalLevelTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(CriticalLevelTolerance, double);
  ///@}

  ///@{
  /// Density of the foliation picture (output 2): horizontal leaves per unit of s, and vertical trajectories per
  /// unit of |Φ| length along each cylinder. 0: no picture. Default 16.
  vtkSetClampMacro(LeavesPerUnit, int, 0, 100000);
  vtkGetMacro(LeavesPerUnit, int);
  ///@}

  /// The genus found by the last successful update (or -1), and its number of cylinders (or -1).
  vtkGetMacro(Genus, int);
  vtkGetMacro(NumberOfCylinders, int);

  /// Whether the last successful update used the tree-cotree fallback (FallBackToTreeCotree).
  vtkGetMacro(FellBackToTreeCotree, bool);

  /// Whether the last update failed because of its input (invalid surface, genus 0, bad class, no solid for
  /// meridians/longitudes) rather than a numerical failure.
  vtkGetMacro(InvalidInput, bool);

#if !defined(__VTK_WRAP__)
  /// Everything the last successful update computed (C++ only).
  const cm::StrebelResult* GetResult() const { return this->Result.get(); }
  /// Counts of the last input that passed validation (null before).
  const cm::SurfaceSummary* GetInputSummary() const { return this->Summary.get(); }
  /// Holomorphic forms of the same input computed upstream with the same HodgeStar (e.g.
  /// vtkHolomorphicOneForm::GetResult() with its default cycles), used instead of computing them again (one
  /// factorization less); not owned: they must outlive the updates. Ignored when they do not fit the input.
  void SetPrecomputedForms(const cm::HolomorphicForms* forms)
  {
    this->PrecomputedForms = forms;
    this->Modified();
  }
#endif

protected:
  vtkStrebelDifferential();
  ~vtkStrebelDifferential() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Mode = ORIENTABLE;
  int CohomologyClass = MERIDIANS;
  std::vector<double> Periods;
  double Scale = 1.0;
  int HodgeStar = SYMMETRIZED;
  vtkTypeBool AdaptCyclesToSolid = 1;
  vtkTypeBool FallBackToTreeCotree = 0;
  bool FellBackToTreeCotree = false;
  double CriticalLevelTolerance = 1.0;
  int LeavesPerUnit = 16;
  int Genus = -1;
  int NumberOfCylinders = -1;
  bool InvalidInput = false;
  std::unique_ptr<cm::StrebelResult> Result;
  std::unique_ptr<cm::SurfaceSummary> Summary;
  const cm::HolomorphicForms* PrecomputedForms = nullptr;

private:
  vtkStrebelDifferential(const vtkStrebelDifferential&) = delete;
  void operator=(const vtkStrebelDifferential&) = delete;
};

#endif
