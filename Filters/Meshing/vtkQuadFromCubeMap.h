/**
 * @class   vtkQuadFromCubeMap
 * @brief   Box-type quad mesh of a closed genus-0 surface: 8 valence-3 corners, every other vertex valence 4.
 *
 * Input: a closed, connected, oriented manifold triangle surface of genus 0, e.g. the output of
 * vtkSphericalConformalMap (its point array `SphereCoordinates` is then used when UseInputSphere is on); otherwise
 * the spherical conformal map is computed here.
 *
 * The quads are the surface of the integer box [0, n_x] × [0, n_y] × [0, n_z] (box axes = the surface's principal
 * axes, counts ∝ its extents, or given), carried to the sphere by the equiangular cubed-sphere projection with
 * per-axis area balancing and back to the surface by point location in the spherical image (barycentric
 * interpolation). See Documentation/GenusZero.md.
 *
 * Output: vtkPolyData of quads, outward oriented like the input; point data `Valence`, `SphereCoordinates`,
 * `Lattice` (i, j, k), `InputFace`; cell data `Patch` (0 −x, 1 +x, 2 −y, 3 +y, 4 −z, 5 +z of the box) and
 * `ScaledJacobian` (vtkMeshQuality); field data `Genus` (0), `Method` ("cube_map"), `QuadCount`, `Counts`
 * (n_x, n_y, n_z), `IrregularVertices`, `Valence3Vertices`, `ClosedManifold`, `FoldedQuads`,
 * `MinScaledJacobian`, `MeanScaledJacobian`, `PatchQuadAreaSpread`, `HausdorffRelative` (symmetric, over the
 * input's bounding-box diagonal; −1 when not computed), `HausdorffQuadToInputRelative`,
 * `HausdorffInputToQuadRelative`, `SphereMapBijective`, `SphereMapFlippedFaces`, `SphereMapMs`, `QuadsMs`, `RelaxationIterations`,
 * `FoldedQuadsBeforeRelaxation`, `RelaxationMs`.
 *
 * Errors (empty output, RequestData returns 0): invalid surfaces, genus ≠ 0 (vtkQuadFromFoliation meshes those),
 * a `SphereCoordinates` array of the wrong shape.
 */
#ifndef vtkQuadFromCubeMap_h
#define vtkQuadFromCubeMap_h

#include "cmFiltersMeshingModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>

namespace cm
{
struct CubeMapQuadMesh;
}

class CMFILTERSMESHING_EXPORT vtkQuadFromCubeMap : public vtkPolyDataAlgorithm
{
public:
  static vtkQuadFromCubeMap* New();
  vtkTypeMacro(vtkQuadFromCubeMap, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Quads wanted (2(n_x n_y + n_y n_z + n_z n_x) is made close to it). Default 6000.
  vtkSetClampMacro(TargetQuadCount, int, 6, VTK_INT_MAX);
  vtkGetMacro(TargetQuadCount, int);
  ///@}

  ///@{
  /// Subdivision counts along the box axes (largest extent first); all three > 0 override TargetQuadCount.
  vtkSetVector3Macro(Counts, int);
  vtkGetVector3Macro(Counts, int);
  ///@}

  ///@{
  /// 0: the plain equiangular cubed sphere; 1 (default): grid lines placed by cumulative surface area along
  /// each box axis, so that protrusions get their share of quads.
  vtkSetClampMacro(AreaBalance, double, 0.0, 1.0);
  vtkGetMacro(AreaBalance, double);
  ///@}

  ///@{
  /// Lay the grid out on the area-equalized image of the spherical map (cm::DensityEqualizingMap's zonal speck
  /// steps), so that protrusions the conformal map shrinks to specks get grid points. Default on; off: the
  /// layout on the conformal map itself.
  vtkSetMacro(AreaEqualizing, bool);
  vtkGetMacro(AreaEqualizing, bool);
  vtkBooleanMacro(AreaEqualizing, bool);
  ///@}

  ///@{
  /// Sweeps of the post-layout untangling of the quad points near folds on the input surface (connectivity kept;
  /// a move is kept only if it improves the worst corner); 0: off. Default 10
  /// (cm::CubeMapOptions::SurfaceRelaxation). Nothing moves when no quad folds.
  vtkSetClampMacro(SurfaceRelaxation, int, 0, VTK_INT_MAX);
  vtkGetMacro(SurfaceRelaxation, int);
  ///@}

  ///@{
  /// Use the input's `SphereCoordinates` point array (vtkSphericalConformalMap) when present. Default on.
  vtkSetMacro(UseInputSphere, bool);
  vtkGetMacro(UseInputSphere, bool);
  vtkBooleanMacro(UseInputSphere, bool);
  ///@}

  ///@{
  /// Compute the Hausdorff distance to the input (field data). Default on.
  vtkSetMacro(ComputeHausdorff, bool);
  vtkGetMacro(ComputeHausdorff, bool);
  vtkBooleanMacro(ComputeHausdorff, bool);
  ///@}

  /// Whether the last update failed because of its input (invalid surface, genus ≠ 0, bad arrays) rather than
  /// a numerical failure (cmesh maps the first to exit code 2).
  vtkGetMacro(InvalidInput, bool);

#if !defined(__VTK_WRAP__)
  /// Everything the last successful update computed (C++ only).
  const cm::CubeMapQuadMesh* GetResult() const { return this->Result.get(); }
#endif

protected:
  vtkQuadFromCubeMap();
  ~vtkQuadFromCubeMap() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int TargetQuadCount = 6000;
  int Counts[3] = { 0, 0, 0 };
  double AreaBalance = 1.0;
  bool AreaEqualizing = true;
  int SurfaceRelaxation = 10;
  bool UseInputSphere = true;
  bool ComputeHausdorff = true;
  bool InvalidInput = false;
  std::unique_ptr<cm::CubeMapQuadMesh> Result;

private:
  vtkQuadFromCubeMap(const vtkQuadFromCubeMap&) = delete;
  void operator=(const vtkQuadFromCubeMap&) = delete;
};

#endif
