/**
 * @class   vtkHolomorphicOneForm
 * @brief   Holomorphic 1-form basis, Riemann (period) matrix and zeros of a closed surface of genus g ≥ 1, or of
 *          the Schottky double of a surface with boundary.
 *
 * Input 0: a connected, consistently oriented manifold triangle surface (either orientation). A surface with
 * boundary (genus g, b loops) gets the forms of its Schottky double (cm::BuildDoubleCover, genus 2g + b − 1): the
 * outputs are on the surface (the double's first sheet), `Genus` and the matrices are the double's, field data
 * `DoubleCover` = 1 and `BoundaryLoops`; the cycles are folded onto the surface and the zeros are those of the first
 * sheet. A disk doubles to a sphere and is refused.
 * Optional input 1: canonical cycles to use instead of computing them, as closed polylines whose points carry a
 * `VertexId` point array (input 0's point ids) and whose cells carry `CycleKind` (0 = a, 1 = b) and
 * `CycleIndex` (0..g-1) — exactly what output 1 of this filter produces, so two meshes with the same
 * connectivity can be compared in the same basis.
 *
 * Output 0: the input surface with cell arrays `HolomorphicFormReal` / `HolomorphicFormImag` (the selected form
 * ζ's constant vectors per triangle: ζ = Re + i Im, Im ≈ n × Re), point array `ZeroOrder` (order of the selected
 * form's zero at each vertex, 0 almost everywhere; with boundary the forms are chosen by BoundaryAlignment), and
 * field data `Genus`, `PeriodMatrixA`, `PeriodMatrixB`,
 * `RiemannMatrix` (complex g×g, row-major tuples of (re, im)), `Tau` (genus 1, reduced to the fundamental
 * domain), `SymmetryError`, `ImagMinEigenvalue`, `ClosednessError`, `CoclosednessError`, and `Zeros`
 * (tuples form, vertex, order for every form).
 * Output 1: the canonical cycles a_1..a_g, b_1..b_g as closed polylines (cell data `CycleKind`, `CycleIndex`;
 * point data `VertexId`).
 *
 * Errors (empty outputs, RequestData returns 0): non-manifold, non-orientable, degenerate or non-triangle input;
 * more than one component; genus 0 (closed) or a disk; given cycles that are not a canonical basis, or given cycles
 * on a surface with boundary.
 */
#ifndef vtkHolomorphicOneForm_h
#define vtkHolomorphicOneForm_h

#include "cmFiltersConformalModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>

namespace cm
{
struct HolomorphicForms;
struct SurfaceSummary;
struct SymmetricForms;
}

class CMFILTERSCONFORMAL_EXPORT vtkHolomorphicOneForm : public vtkPolyDataAlgorithm
{
public:
  static vtkHolomorphicOneForm* New();
  vtkTypeMacro(vtkHolomorphicOneForm, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Which normalised form ζ_i (0..g-1) to write per cell and whose zeros to mark per point. Default 0.
  vtkSetClampMacro(SelectedForm, int, 0, VTK_INT_MAX);
  vtkGetMacro(SelectedForm, int);
  ///@}

  ///@{
  /// Estimate of the Hodge star on harmonic forms: SYMMETRIZED (default, ½(W⁻¹G − G⁻¹W)) or GALERKIN (W⁻¹G,
  /// the plain cotan discretization). See Documentation/HolomorphicOneForm.md.
  enum HodgeStarEstimates
  {
    GALERKIN = 0,
    SYMMETRIZED = 1
  };
  vtkSetClampMacro(HodgeStar, int, GALERKIN, SYMMETRIZED);
  vtkGetMacro(HodgeStar, int);
  ///@}

  ///@{
  /// Which forms a surface with boundary gets (ignored on closed surfaces): LEAF (default) the forms of the double
  /// symmetric under its involution, σ*ζ = conj ζ (cm::ComputeSymmetricForms): Im ∫ζ is constant on every boundary
  /// loop, which is a leaf of the horizontal foliation; ORTHOGONAL their multiples i ζ (the boundary orthogonal to
  /// the leaves); CANONICAL the normalised basis of the double (∮_{a_j} ζ_i = δ_ij), which has neither property.
  /// SelectedForm picks among them; the period matrices are always the canonical basis's.
  enum BoundaryAlignments
  {
    CANONICAL = 0,
    LEAF = 1,
    ORTHOGONAL = 2
  };
  vtkSetClampMacro(BoundaryAlignment, int, CANONICAL, ORTHOGONAL);
  vtkGetMacro(BoundaryAlignment, int);
  ///@}
  /// Canonical cycles to use (the optional input 1), e.g. output 1 of another vtkHolomorphicOneForm.
  void SetCyclesConnection(vtkAlgorithmOutput* cycles) { this->SetInputConnection(1, cycles); }
  void SetCyclesData(vtkPolyData* cycles);

  /// The genus found by the last successful update (or -1).
  vtkGetMacro(Genus, int);

  /// Whether the last update failed because of its input (invalid surface, genus 0, bad cycles, bad
  /// SelectedForm) rather than a numerical failure.
  vtkGetMacro(InvalidInput, bool);

#if !defined(__VTK_WRAP__)
  /// Everything the last successful update computed (C++ only).
  const cm::HolomorphicForms* GetResult() const { return this->Result.get(); }
  /// The symmetric forms of the last update on a surface with boundary (null otherwise; zeros on the surface).
  const cm::SymmetricForms* GetSymmetricForms() const { return this->Symmetric.get(); }
  /// Counts of the last input that passed validation (null before).
  const cm::SurfaceSummary* GetInputSummary() const { return this->Summary.get(); }
#endif

protected:
  vtkHolomorphicOneForm();
  ~vtkHolomorphicOneForm() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SelectedForm = 0;
  int HodgeStar = SYMMETRIZED;
  int BoundaryAlignment = LEAF;
  int Genus = -1;
  bool InvalidInput = false;
  std::unique_ptr<cm::HolomorphicForms> Result;
  std::unique_ptr<cm::SymmetricForms> Symmetric;
  std::unique_ptr<cm::SurfaceSummary> Summary;

private:
  vtkHolomorphicOneForm(const vtkHolomorphicOneForm&) = delete;
  void operator=(const vtkHolomorphicOneForm&) = delete;
};

#endif
