/**
 * @class   vtkQuadMeshAnalysis
 * @brief   Valences, curvature, Gauss–Bonnet, colorability, the IMR 2017 boundary formula and the Abel–Jacobi
 *          residual of a quad mesh (DESIGN.md §4.9).
 *
 * Input: a vtkPolyData of quads forming an oriented 2-manifold, closed or with boundary, one or more components.
 *
 * Output: the input (shallow copy) with
 *  - point data `Valence` (edges at the vertex), `IncidentQuads`, `Curvature` (K = (π/2)(4 − k) inside,
 *    (π/2)(2 − q) on the boundary), `Singular` (the singularity index: k − 4 inside, q − n_c on the boundary),
 *    `CornerType` (n_c = round(θ/(π/2)) on the boundary, −1 inside), `VertexColor` (BFS 2-colouring);
 *  - field data `GaussBonnetResidual` (Σ_int (4 − k) + Σ_bd (2 − q) − 4χ, an integer, 0 on valid meshes),
 *    `Colorable` (all interior valences even), `Bipartite`, `ValenceHistogram` (tuples (valence, count)),
 *    `EulerCharacteristic`, `Genus`, `BoundaryFormula` (one tuple per component with boundary: component, χ,
 *    boundary loops, predicted −4χ + Σ(2 − n_c), found Σ_int(k − 4), Σ_bd(q − n_c), holds 0/1),
 *    and for closed connected meshes of genus ≥ 1 `AbelJacobiResidual` (|μ(D_Q − 4(φ))| in J(M_Q) relative to
 *    the shortest lattice vector), `AbelJacobiVertexResidual` (zeros of φ at vertices), `AbelJacobiForm`,
 *    `AbelJacobiReduced` (g tuples (re, im)), `AbelJacobiSolverVertices` (size of the triangulation the forms
 *    were solved on), `AbelJacobiTranslationSurface` (1 when the quads are glued by translations, as
 *    vtkQuadFromFoliation's are); `AbelJacobiStatus` says why it was not computed otherwise.
 *
 * Errors (RequestData returns 0, empty output): non-quad faces, non-manifold, non-orientable or inconsistently
 * oriented input, non-finite coordinates, degenerate quads.
 */
#ifndef vtkQuadMeshAnalysis_h
#define vtkQuadMeshAnalysis_h

#include "cmFiltersTopologyModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>

namespace cm
{
struct QuadMeshAnalysisResult;
}

class CMFILTERSTOPOLOGY_EXPORT vtkQuadMeshAnalysis : public vtkPolyDataAlgorithm
{
public:
  static vtkQuadMeshAnalysis* New();
  vtkTypeMacro(vtkQuadMeshAnalysis, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Compute the Abel–Jacobi residual for closed meshes of genus ≥ 1 (default on).
  vtkSetMacro(ComputeAbelJacobi, vtkTypeBool);
  vtkGetMacro(ComputeAbelJacobi, vtkTypeBool);
  vtkBooleanMacro(ComputeAbelJacobi, vtkTypeBool);
  ///@}

  ///@{
  /// The holomorphic form φ: −1 (default) chooses the candidate whose zeros are best located; k ≥ 0 uses
  /// candidate k (ζ_1..ζ_g, then ζ_i ± ζ_j, ζ_i ± iζ_j).
  vtkSetClampMacro(Form, int, -1, VTK_INT_MAX);
  vtkGetMacro(Form, int);
  ///@}

  ///@{
  /// Locate the zeros of φ inside a flat chart of the vertex neighbourhood (default on).
  vtkSetMacro(RefineZeros, vtkTypeBool);
  vtkGetMacro(RefineZeros, vtkTypeBool);
  vtkBooleanMacro(RefineZeros, vtkTypeBool);
  ///@}

  ///@{
  /// Chart radius in quad rings (default 2) and degree of the fitted polynomials (default 3).
  vtkSetClampMacro(ChartRings, int, 1, 8);
  vtkGetMacro(ChartRings, int);
  vtkSetClampMacro(FitDegree, int, 1, 8);
  vtkGetMacro(FitDegree, int);
  ///@}

  ///@{
  /// The holomorphic forms of the quad-mesh metric are solved on the unit squares split Subdivision ×
  /// Subdivision (default 2) and triangulated, with the triangles near every cone point of valence > 4 bisected
  /// toward it (GradeCones, default on) within GradingRadius quad edges (0, the default: max(4, 0.075 √quads))
  /// down to GradingMinimumSize (default 1/256). Subdivision 1 without grading is the plain quad graph with unit
  /// weights (first-order accurate next to cones; see Documentation/QuadMeshAnalysis.md).
  vtkSetClampMacro(Subdivision, int, 1, 16);
  vtkGetMacro(Subdivision, int);
  vtkSetMacro(GradeCones, vtkTypeBool);
  vtkGetMacro(GradeCones, vtkTypeBool);
  vtkBooleanMacro(GradeCones, vtkTypeBool);
  vtkSetClampMacro(GradingRadius, double, 0.0, 1000.0);
  vtkGetMacro(GradingRadius, double);
  vtkSetClampMacro(GradingMinimumSize, double, 1e-6, 1.0);
  vtkGetMacro(GradingMinimumSize, double);
  ///@}

  ///@{
  /// Results of the last successful update.
  vtkGetMacro(GaussBonnetResidual, int);
  vtkGetMacro(Colorable, int);
  vtkGetMacro(Bipartite, int);
  /// −1 when not computed.
  vtkGetMacro(AbelJacobiResidual, double);
  ///@}

  /// After a failed update: 1 when the input was at fault, 0 for an internal error; −1 after success.
  vtkGetMacro(InputWasInvalid, int);

#if !defined(__VTK_WRAP__)
  /// Everything the last successful update computed (C++ only), or nullptr.
  const cm::QuadMeshAnalysisResult* GetResult() const { return this->Result.get(); }
#endif

protected:
  vtkQuadMeshAnalysis();
  ~vtkQuadMeshAnalysis() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkTypeBool ComputeAbelJacobi = 1;
  int Form = -1;
  vtkTypeBool RefineZeros = 1;
  int ChartRings = 2;
  int FitDegree = 3;
  int Subdivision = 2;
  vtkTypeBool GradeCones = 1;
  double GradingRadius = 0.0;
  double GradingMinimumSize = 1.0 / 256.0;
  int GaussBonnetResidual = 0;
  int Colorable = 0;
  int Bipartite = 0;
  double AbelJacobiResidual = -1.0;
  int InputWasInvalid = -1;
  std::unique_ptr<cm::QuadMeshAnalysisResult> Result;

private:
  vtkQuadMeshAnalysis(const vtkQuadMeshAnalysis&) = delete;
  void operator=(const vtkQuadMeshAnalysis&) = delete;
};

#endif
