/**
 * @class   vtkQuadFromBoundaryMap
 * @brief   Boundary-aligned quads of an open disk (a rectangle's grid, 4 corners, or the grid of the rectilinear
 *          polygon its sharp corners make: an L, a U, a staircase) or annulus (a flat cylinder's grid, no singular
 *          vertex) from the conformal map onto the rectangle / polygon / cylinder (cm::ComputeBoundaryQuads).
 *
 * Input: an open, connected, oriented manifold triangle surface of genus 0 with 1 boundary loop (a disk) or 2 (an
 * annulus), or more when the right-angle turns of every loop make rectilinear polygons (a plate with rectangular
 * holes). Every other connected surface with boundary (genus >= 1, or a planar domain with no convex or rectilinear
 * outer loop) gets the quads of a symmetric holomorphic form of its Schottky double (Domain "general", Map
 * "symmetric_form"): with corners at the sharp boundary turns when they alone satisfy Gauss–Bonnet on the double (the
 * symmetric part of a cone grid map there, `CornerCones` 1), else from a symmetric holomorphic form, every boundary
 * loop a leaf and the singular vertices at the form's zeros (interior valence 4(m + 1), on the boundary 2(m + 1)
 * quads; `CornerConeFallback` says why the corners were not used). Closed surfaces are refused (vtkQuadFromFoliation
 * meshes genus >= 1, vtkQuadFromCubeMap genus 0). The map is computed in the
 * normalized frame (cm::NormalizedFrame) and the quads are mapped back to the input's units.
 *
 * Output: vtkPolyData of quads oriented like the input; point data `Valence` (edge valence), `Corner` (1 at the
 * boundary corners: valence 2 convex, 4 reflex), `Lattice` (i, j), `InputFace`, `BoundaryLoop` (input loop index, -1 inside); cell
 * data `ScaledJacobian` (vtkMeshQuality); field data `Method` ("boundary_map"), `Domain` ("disk", "annulus",
 * "planar"), `Map` ("rectangle", "polygon", "cylinder"), `HoleRotationResidual` (radians),
 * `BoundaryLoops`, `Corners` (tuples (input vertex id, edge valence: 2 convex, 4 reflex); none on an annulus),
 * `SharpCorners`, `ConformalModulus` (disk: rectangle width/height, a polygon's bounding box's; annulus:
 * height/circumference), `QuadCount`, `Counts`
 * (n_u, n_v), `ClosedBoundaryLoops`, `FoldedQuads` (after the fold relaxation; before it
 * `FoldedQuadsBeforeRelaxation`, its sweeps `RelaxationIterations`), `MapFlippedTriangles`, `InteriorSingularVertices`,
 * `BoundaryFormulaSum` (Σ_int (4 − k) + Σ_bdry (3 − k)), `EulerCharacteristic`, `BoundaryFormula` (1 when the sum
 * is 4χ), `MinScaledJacobian`, `MeanScaledJacobian`, `MaxBoundaryDistanceRelative`, `HausdorffRelative` (over the
 * input's bounding-box diagonal; −1 when not computed), `QuadsMs`; general domains also `FormsGenus` (the double's
 * genus), `SymmetricForm` (the candidate form used), `FormZeros` (tuples (vertex, order) on the surface), `SingularAtZeros`
 * (1 when the singular points are exactly the zeros, with the valences their orders give), `SharpTurns`
 * (convex, reflex boundary turns of about ±90°, which these quads do not make corners; a warning names them) and
 * `BoundarySnapRelative` (the largest move of a boundary point onto the input boundary).
 */
#ifndef vtkQuadFromBoundaryMap_h
#define vtkQuadFromBoundaryMap_h

#include "cmFiltersMeshingModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>

namespace cm
{
struct BoundaryQuadMesh;
}

class CMFILTERSMESHING_EXPORT vtkQuadFromBoundaryMap : public vtkPolyDataAlgorithm
{
public:
  static vtkQuadFromBoundaryMap* New();
  vtkTypeMacro(vtkQuadFromBoundaryMap, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Quads wanted (n_u n_v is made close to it, n_u / n_v ≈ the conformal modulus). Default 4000.
  vtkSetClampMacro(TargetQuadCount, int, 1, VTK_INT_MAX);
  vtkGetMacro(TargetQuadCount, int);
  ///@}

  ///@{
  /// (n_u, n_v); both > 0 override TargetQuadCount.
  vtkSetVector2Macro(Counts, int);
  vtkGetVector2Macro(Counts, int);
  ///@}

  ///@{
  /// Tolerance (degrees) around a 90° boundary turn for a vertex to be a sharp corner. Default 45.
  vtkSetClampMacro(SharpToleranceDegrees, double, 0.0, 90.0);
  vtkGetMacro(SharpToleranceDegrees, double);
  ///@}

  ///@{
  /// Area balancing in [0, 1] (0, the default: conformal; 1: towards quads of equal surface area, so protrusions
  /// such as a head on its shoulders get their share): a disk's or an annulus's lattice is pulled back through the
  /// density-equalizing flow of its rectangle or cylinder, a symmetric form's grid map is balanced as the closed
  /// surfaces'; polygon maps are not balanced. Corners, sides and counts are unchanged. Field data `AreaBalance`
  /// (the value used, 0 on a polygon map). cmesh retries a poor conformal rectangle or cylinder with 1 and 0.5.
  vtkSetClampMacro(AreaBalance, double, 0.0, 1.0);
  vtkGetMacro(AreaBalance, double);
  ///@}

  ///@{
  /// Compute the Hausdorff distance to the input (field data). Default on.
  vtkSetMacro(ComputeHausdorff, bool);
  vtkGetMacro(ComputeHausdorff, bool);
  vtkBooleanMacro(ComputeHausdorff, bool);
  ///@}

  /// Whether the last update failed because of its input (invalid or unsupported surface).
  vtkGetMacro(InvalidInput, bool);

#if !defined(__VTK_WRAP__)
  /// Everything the last successful update computed (C++ only; points in the normalized frame's units mapped back).
  const cm::BoundaryQuadMesh* GetResult() const { return this->Result.get(); }
#endif

protected:
  vtkQuadFromBoundaryMap();
  ~vtkQuadFromBoundaryMap() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int TargetQuadCount = 4000;
  int Counts[2] = { 0, 0 };
  double SharpToleranceDegrees = 45.0;
  double AreaBalance = 0.0;
  bool ComputeHausdorff = true;
  bool InvalidInput = false;
  std::unique_ptr<cm::BoundaryQuadMesh> Result;

private:
  vtkQuadFromBoundaryMap(const vtkQuadFromBoundaryMap&) = delete;
  void operator=(const vtkQuadFromBoundaryMap&) = delete;
};

#endif
