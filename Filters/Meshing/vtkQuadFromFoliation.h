/**
 * @class   vtkQuadFromFoliation
 * @brief   Quad mesh of a closed surface of genus g ≥ 1 from the foliation of an orientable Strebel differential.
 *
 * Input: a closed, connected, oriented manifold triangle surface — typically output 0 of vtkStrebelDifferential.
 * The foliation comes from one of two sources (field data `FoliationSource`):
 * - "strebel": the input carries vtkStrebelDifferential's edge cochains `FoliationH` (h = Im ω) and
 *   `FoliationStarH` (*h) in the canonical edge order (lexicographic (lower, higher) point ids, oriented low →
 *   high; see vtkStrebelDifferential), one value per edge of the input, closed on its faces, and its zeros
 *   (`Zeros`, else `ZeroOrder`). The filter then builds the grid map from du = −*h, dv = h directly and computes
 *   no holomorphic forms (the class is the Strebel one, e.g. meridians; ClassPeriods is ignored);
 * - "computed" (input without those arrays, arrays of the wrong length, or UseInputFoliation off): the filter
 *   computes the foliation itself through the math core (holomorphic forms, then the harmonic form h with
 *   integer periods c = ClassPeriods on the tree-cotree canonical cycles a_1..a_g, b_1..b_g; default c = 0 on
 *   every a_i and 1 on every b_i, so on a torus the leaves are the a-curves).
 * It builds the integer grid map of ζ = ∫ω, ω = −*h + i h (DESIGN.md §4.5), and extracts the quads along the
 * integer iso-lines (Documentation/QuadFromFoliation.md). The input's cell array `CylinderId` or `Cylinder`
 * (vtkStrebelDifferential's), if present, becomes the quads' `CylinderId`.
 *
 * Output 0: the quad mesh (vtkPolyData of VTK_QUAD, counter-clockwise like the input), point data `Valence`
 * (quad edges at the vertex) and `Singular` (1 where the valence is not 4: exactly the zeros of ω), cell data
 * `CylinderId` and `ScaledJacobian`, field data `QuadCount`, `SingularVertexCounts` (tuples valence, count),
 * `GaussBonnetResidual` (Σ(4 − k) − 4χ, 0 for every closed quad mesh), `ClosedManifold`, `Colorable`,
 * `MinScaledJacobian`, `MeanScaledJacobian` (vtkMeshQuality), `FoldedQuads` (scaled Jacobian ≤ 0),
 * `HausdorffRelative` (symmetric Hausdorff distance to the input / its bounding-box diagonal) with its two
 * directions `HausdorffQuadToInputRelative` (quad edge midpoints and centroids to the input) and
 * `HausdorffInputToQuadRelative` (input vertices to the quads) and the samples where they occur
 * (`HausdorffQuadToInputPoint`, `HausdorffInputToQuadPoint`), `MaxQuadDiameterRelative` (largest quad diagonal /
 * the input's diagonal), `OversizedQuads` (quads whose larger diagonal exceeds 5 target edge lengths),
 * `GridScale` (grid steps per unit of ∫−*h and ∫h), `ClassPeriods` (c on a_1..a_g, b_1..b_g of the basis named by
 * `CycleBasis`: "solid" or "tree-cotree"), `FoliationSource` ("strebel" or "computed"), and with Sweepable
 * `LeafEdges` (quad edges per leaf loop, 4k), `Rows` (rows of quads once around) and `Twist` (a multiple of k).
 * Output 1: the quad edges as lines with cell data `Color`: 0 (red) along the leaves (V constant), 1 (blue)
 * across them (U constant).
 *
 * Errors (empty outputs, RequestData returns 0): invalid or genus-0 input, no target size, a grid map that folds.
 */
#ifndef vtkQuadFromFoliation_h
#define vtkQuadFromFoliation_h

#include "cmFiltersMeshingModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>
#include <vector>

namespace cm
{
struct QuadMeshingResult;
}

class CMFILTERSMESHING_EXPORT vtkQuadFromFoliation : public vtkPolyDataAlgorithm
{
public:
  static vtkQuadFromFoliation* New();
  vtkTypeMacro(vtkQuadFromFoliation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Target quad edge length in the input's units; 0 (default) uses TargetQuadCount.
  vtkSetClampMacro(TargetEdgeLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TargetEdgeLength, double);
  ///@}

  ///@{
  /// Target number of quads when TargetEdgeLength is 0 (default 1000).
  vtkSetClampMacro(TargetQuadCount, int, 1, VTK_INT_MAX);
  vtkGetMacro(TargetQuadCount, int);
  ///@}

  ///@{
  /// Force an even number of quad edges on every leaf loop (all periods of the leaf coordinate U even).
  vtkSetMacro(EvenLeaves, bool);
  vtkGetMacro(EvenLeaves, bool);
  vtkBooleanMacro(EvenLeaves, bool);
  ///@}

  ///@{
  /// Genus 1: round the grid map so that the quad mesh can be swept into a hex mesh (cm::QuadMeshingOptions::
  /// Sweepable): 4k quad edges on every leaf loop and a twist of a multiple of k edges once around. Implies
  /// EvenLeaves. Field data LeafEdges, Rows, Twist.
  vtkSetMacro(Sweepable, bool);
  vtkGetMacro(Sweepable, bool);
  vtkBooleanMacro(Sweepable, bool);
  ///@}

  ///@{
  /// Area balancing in [0, 1] (default 0; cm::IntegerGridMapOptions::AreaBalance). 0: the quads are the unit
  /// squares of the natural coordinate of ω, so their size on the surface is proportional to 1/|ω| and they
  /// grow large where |ω| is small (protrusions such as the ears of a kitten). 1: the grid map is deformed, as
  /// rigidly as possible, towards quads of equal surface area; the valences, zeros, quad count and periods (so
  /// Sweepable) are unchanged, the quads are no longer conformal. Field data AreaDistortionBefore/After.
  vtkSetClampMacro(AreaBalance, double, 0.0, 1.0);
  vtkGetMacro(AreaBalance, double);
  ///@}

  ///@{
  /// Sweeps of the fold relaxation (default 10; 0: off; cm::QuadMeshingOptions::FoldRelaxation): quads that pass
  /// every check of the gate but fold against the surface get the points of their folded and non-convex quads moved
  /// on the surface, the zeros fixed; kept when the gate then passes. Field data FoldedQuadsBeforeRelaxation,
  /// RelaxationIterations.
  vtkSetClampMacro(FoldRelaxation, int, 0, 1000);
  vtkGetMacro(FoldRelaxation, int);
  ///@}

  ///@{
  /// Use the foliation the input carries (vtkStrebelDifferential's FoliationH, FoliationStarH and Zeros) when
  /// it fits the input's edges (default on); off: always compute the forms (ClassPeriods).
  vtkSetMacro(UseInputFoliation, bool);
  vtkGetMacro(UseInputFoliation, bool);
  vtkBooleanMacro(UseInputFoliation, bool);
  ///@}

  ///@{
  /// Whether to compute the Hausdorff distance to the input (default on; exact point-triangle distances
  /// through a bucket grid, cm::TriangleGrid).
  vtkSetMacro(ComputeHausdorff, bool);
  vtkGetMacro(ComputeHausdorff, bool);
  vtkBooleanMacro(ComputeHausdorff, bool);
  ///@}

  /// The class c when the filter computes the foliation: 2g integer periods of h on the tree-cotree canonical
  /// cycles a_1..a_g, b_1..b_g; empty (default): 0 on a_i, 1 on b_i. Ignored (with a warning) when the input's
  /// foliation is used.
  void SetClassPeriods(const std::vector<int>& periods);
  const std::vector<int>& GetClassPeriods() const { return this->ClassPeriods; }

  /// Whether the last update failed because of its input rather than a numerical failure.
  vtkGetMacro(InvalidInput, bool);

  /// Whether the last successful update used the input's foliation (FoliationSource "strebel") rather than
  /// computing holomorphic forms ("computed").
  vtkGetMacro(UsedInputFoliation, bool);

#if !defined(__VTK_WRAP__)
  /// Everything the last successful update computed (C++ only).
  const cm::QuadMeshingResult* GetResult() const { return this->Result.get(); }
  /// Milliseconds of the last update: forms (computing them, or reading the input's foliation), grid map,
  /// extraction, quality and Hausdorff.
  double GetFormsMs() const { return this->FormsMs; }
  double GetGridMapMs() const { return this->GridMapMs; }
  double GetExtractionMs() const { return this->ExtractionMs; }
  double GetQualityMs() const { return this->QualityMs; }
#endif

protected:
  vtkQuadFromFoliation();
  ~vtkQuadFromFoliation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double TargetEdgeLength = 0.0;
  int TargetQuadCount = 1000;
  bool EvenLeaves = false;
  bool Sweepable = false;
  double AreaBalance = 0.0;
  int FoldRelaxation = 10;
  bool UseInputFoliation = true;
  bool ComputeHausdorff = true;
  bool InvalidInput = false;
  bool UsedInputFoliation = false;
  std::vector<int> ClassPeriods;
  std::unique_ptr<cm::QuadMeshingResult> Result;
  double FormsMs = 0.0, GridMapMs = 0.0, ExtractionMs = 0.0, QualityMs = 0.0;

private:
  vtkQuadFromFoliation(const vtkQuadFromFoliation&) = delete;
  void operator=(const vtkQuadFromFoliation&) = delete;
};

#endif
