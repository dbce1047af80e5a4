/**
 * @class   vtkSphericalConformalMap
 * @brief   Bijective, Möbius-normalized conformal map of a closed genus-0 surface onto the unit sphere.
 *
 * Input: a closed, connected, consistently oriented manifold triangle surface of genus 0.
 *
 * Output: the input surface with point data `SphereCoordinates` (3 components, unit vectors: the image of each
 * vertex; the map is linear on each triangle onto the chord triangle of its image), cell data
 * `ConformalDistortion` (σ₁/σ₂ ≥ 1 of each triangle's map, 1 = angles kept) and `AreaRatio` (image area over
 * surface area, both relative to their totals), and field data `Genus` (0), `Bijective`, `FlippedFaces`,
 * `Degree`, `MeanConformalDistortion` (area-weighted), `MaxConformalDistortion`, `MinAreaRatio`,
 * `MaxAreaRatio`, `CentroidNorm` (after the Möbius centring), `CentringIterations`, `NegativeCotanWeights`,
 * `WeightFloor` (0: cotan weights; else the positive floor that was needed for a bijective map), `PunctureFace`,
 * `AnchorFace`.
 *
 * Method: Documentation/GenusZero.md (two Dirichlet cotan solves into the plane, inverse stereographic
 * projection, Möbius centring so that the surface-area-weighted centroid of the image is the origin).
 *
 * Errors (empty output, RequestData returns 0): invalid surfaces (open, non-manifold, non-orientable,
 * degenerate, several components, non-triangles) and genus ≠ 0 (those are handled by vtkHolomorphicOneForm and
 * vtkQuadFromFoliation). A map that stays non-bijective is returned with a warning and `Bijective` 0.
 */
#ifndef vtkSphericalConformalMap_h
#define vtkSphericalConformalMap_h

#include "cmFiltersConformalModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>

namespace cm
{
struct SphericalMap;
}

class CMFILTERSCONFORMAL_EXPORT vtkSphericalConformalMap : public vtkPolyDataAlgorithm
{
public:
  static vtkSphericalConformalMap* New();
  vtkTypeMacro(vtkSphericalConformalMap, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// When the cotan map flips triangles (negative cotan weights), recompute it with the weights clamped to a
  /// small positive floor, which makes it a Tutte embedding (bijective). Default on.
  vtkSetMacro(ClampWeightsOnFlips, bool);
  vtkGetMacro(ClampWeightsOnFlips, bool);
  vtkBooleanMacro(ClampWeightsOnFlips, bool);
  ///@}

  ///@{
  /// Newton iterations of the Möbius centring stop when |centroid| < CentringTolerance. Default 1e-12.
  vtkSetClampMacro(CentringTolerance, double, 0.0, 1.0);
  vtkGetMacro(CentringTolerance, double);
  ///@}

  /// The genus of the last input that passed validation (-1 before).
  vtkGetMacro(Genus, int);

  /// Whether the last update failed because of its input (invalid surface, genus ≠ 0, bad arrays) rather than
  /// a numerical failure (cmesh maps the first to exit code 2).
  vtkGetMacro(InvalidInput, bool);

#if !defined(__VTK_WRAP__)
  /// Everything the last successful update computed (C++ only).
  const cm::SphericalMap* GetResult() const { return this->Result.get(); }
#endif

protected:
  vtkSphericalConformalMap();
  ~vtkSphericalConformalMap() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool ClampWeightsOnFlips = true;
  double CentringTolerance = 1e-12;
  int Genus = -1;
  bool InvalidInput = false;
  std::unique_ptr<cm::SphericalMap> Result;

private:
  vtkSphericalConformalMap(const vtkSphericalConformalMap&) = delete;
  void operator=(const vtkSphericalConformalMap&) = delete;
};

#endif
