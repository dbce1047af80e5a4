/**
 * @class   vtkHexSweep
 * @brief   Hex mesh of a solid torus: the quad-meshed meridian disk swept around the longitude.
 *
 * Input: a closed, manifold, outward-oriented quad surface of genus 1 whose vertices all have valence 4 and
 * whose quad edges run along meridians (loops bounding disks inside the solid, recognised by linking numbers)
 * with 4k edges per meridian and a twist of a multiple of k edges once around the longitude — the output of
 * vtkQuadFromFoliation with the Meridians class and its Sweepable option.
 *
 * The meridian disk is an O-grid (inner k × k block, Rings rings of 4k quads out to the boundary loop), swept
 * with one hex layer per quad row; the quarter-turn symmetry of the O-grid absorbs the twist. Interior vertices
 * are placed by the volumetric harmonic map of a TetGen tetrahedralization of the solid onto D × S¹ (DESIGN.md
 * §4.7; Placement VOLUMETRIC_HARMONIC, the default) or by the discrete harmonic map of the structured grid
 * (GRID_HARMONIC), then untangled and smoothed with the boundary fixed. See Documentation/HexSweep.md and
 * Filters/Meshing/HexSweep.h.
 *
 * Optional input 1: a tetrahedral mesh of the solid (vtkUnstructuredGrid of VTK_TETRA) whose boundary is the quads
 * split into triangles, with a point at exactly each quad vertex; used by the volumetric placement instead of
 * TetGen's.
 *
 * Output: a vtkUnstructuredGrid of VTK_HEXAHEDRON cells whose first points are the input's points (same ids,
 * same coordinates), with cell data `ScaledJacobian` (vtkMeshQuality), `Layer` (the quad row swept) and
 * `DiskQuad`; point data `OnBoundary`; field data `HexCount`, `MinScaledJacobian`, `MeanScaledJacobian`,
 * `InvertedHexes` (scaled Jacobian ≤ 0), `BoundaryMatchesInput` (its boundary faces are exactly the input quads),
 * `Volume`, `QuadSurfaceVolume` (enclosed by the input's bilinear quads), `LeafEdges`, `Rows`, `Twist`,
 * `BlockSize`, `Rings`, `InvertedBeforeUntangling`, `UntangledVertices`, `Tetrahedra` and `TetPoints` (of the
 * helper tet mesh, 0 for GRID_HARMONIC), `NotLocated` (hex vertices the volumetric map could not place, left to
 * the grid map).
 *
 * Errors (empty output, RequestData returns 0): input that is not a closed manifold quad surface, genus ≠ 1,
 * valences ≠ 4, no meridian family, meridians whose edge count is not a multiple of 4 or a twist that is not a
 * multiple of k — each message says what to change upstream, and adds the hex-existence verdict
 * (vtkHexExistenceCheck) when no hex mesh at all has this boundary.
 */
#ifndef vtkHexSweep_h
#define vtkHexSweep_h

#include "cmFiltersMeshingModule.h"

#include <vtkUnstructuredGridAlgorithm.h>

#include <memory>

namespace cm
{
struct HexSweepResult;
}

class CMFILTERSMESHING_EXPORT vtkHexSweep : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkHexSweep* New();
  vtkTypeMacro(vtkHexSweep, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum PlacementMethod
  {
    VOLUMETRIC_HARMONIC = 0,
    GRID_HARMONIC = 1,
  };

  ///@{
  /// How interior vertices are placed before untangling (default VOLUMETRIC_HARMONIC).
  vtkSetClampMacro(Placement, int, VOLUMETRIC_HARMONIC, GRID_HARMONIC);
  vtkGetMacro(Placement, int);
  void SetPlacementToVolumetricHarmonic() { this->SetPlacement(VOLUMETRIC_HARMONIC); }
  void SetPlacementToGridHarmonic() { this->SetPlacement(GRID_HARMONIC); }
  ///@}

  ///@{
  /// TetGen switches of the volumetric placement (default "pYq1.5Q"); they must keep the boundary ("Y"). "q"
  /// sets the radius-edge quality bound, "a" a volume bound.
  vtkSetStringMacro(TetGenSwitches);
  vtkGetStringMacro(TetGenSwitches);
  ///@}

  ///@{
  /// Guarded Laplacian smoothing passes after untangling (default 10; 0 disables).
  vtkSetClampMacro(SmoothingIterations, int, 0, VTK_INT_MAX);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /// Rings of quads between the O-grid's inner block and the boundary; 0 (default) chooses about 0.45 k.
  vtkSetClampMacro(Rings, int, 0, VTK_INT_MAX);
  vtkGetMacro(Rings, int);
  ///@}

  ///@{
  /// Untangling: hexes whose smallest corner scaled Jacobian is below this target have their interior vertices
  /// moved (default 0.2), for at most UntangleSweeps sweeps (default 100; 0 disables untangling).
  vtkSetClampMacro(UntangleTarget, double, 0.0, 1.0);
  vtkGetMacro(UntangleTarget, double);
  vtkSetClampMacro(UntangleSweeps, int, 0, VTK_INT_MAX);
  vtkGetMacro(UntangleSweeps, int);
  ///@}

  ///@{
  /// The optional tetrahedral mesh of the solid (input port 1).
  void SetTetrahedraConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetTetrahedraData(vtkDataObject* data) { this->SetInputData(1, data); }
  ///@}

  /// Whether the last update failed because of its input rather than a numerical failure.
  vtkGetMacro(InvalidInput, bool);

#if !defined(__VTK_WRAP__)
  /// Everything the last successful update computed (C++ only).
  const cm::HexSweepResult* GetResult() const { return this->Result.get(); }
#endif

protected:
  vtkHexSweep();
  ~vtkHexSweep() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Placement = VOLUMETRIC_HARMONIC;
  char* TetGenSwitches = nullptr;
  int SmoothingIterations = 10;
  int Rings = 0;
  double UntangleTarget = 0.2;
  int UntangleSweeps = 100;
  bool InvalidInput = false;
  std::unique_ptr<cm::HexSweepResult> Result;

private:
  vtkHexSweep(const vtkHexSweep&) = delete;
  void operator=(const vtkHexSweep&) = delete;
};

#endif
