/**
 * @class   vtkGenusSurfaceSource
 * @brief   A smooth closed surface of genus g, triangulated by contouring an implicit function.
 *
 * The surface is the boundary of a tube around a planar chain of g loops: with
 * q(x, y) = y² + x (x − g) Π_{k=1}^{g−1} (x − k)², whose zero set is a chain of g loops touching at x = 1..g−1,
 * and d = q / |∇q| (about the signed distance to the chain), the surface is d² + (z / Flatness)² = Thickness².
 * Genus 1 gives a ring. The implicit function is
 * sampled on a regular grid with `Resolution` samples per unit length and contoured with vtkFlyingEdges3D,
 * which yields a closed, consistently oriented (outward) manifold triangle mesh.
 */
#ifndef vtkGenusSurfaceSource_h
#define vtkGenusSurfaceSource_h

#include "cmSourcesModule.h"

#include <vtkPolyDataAlgorithm.h>

class CMSOURCES_EXPORT vtkGenusSurfaceSource : public vtkPolyDataAlgorithm
{
public:
  static vtkGenusSurfaceSource* New();
  vtkTypeMacro(vtkGenusSurfaceSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Genus of the surface (1..8). Default 2.
  vtkSetClampMacro(Genus, int, 1, 8);
  vtkGetMacro(Genus, int);
  ///@}

  ///@{
  /// Grid samples per unit length (the chain is g units long). Default 60.
  vtkSetClampMacro(Resolution, int, 8, 2000);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /// Tube radius in the plane of the chain (smaller: thinner tubes, bigger holes). Default 0.12.
  vtkSetClampMacro(Thickness, double, 1e-3, 1.0);
  vtkGetMacro(Thickness, double);
  ///@}

  ///@{
  /// Tube radius across the plane of the chain, relative to Thickness. Default 1.5.
  vtkSetClampMacro(Flatness, double, 1e-2, 100.0);
  vtkGetMacro(Flatness, double);
  ///@}

protected:
  vtkGenusSurfaceSource();
  ~vtkGenusSurfaceSource() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Genus = 2;
  int Resolution = 60;
  double Thickness = 0.12;
  double Flatness = 1.5;

private:
  vtkGenusSurfaceSource(const vtkGenusSurfaceSource&) = delete;
  void operator=(const vtkGenusSurfaceSource&) = delete;
};

#endif
