/**
 * @class   vtkBallHexMesh
 * @brief   Hex mesh of the solid bounded by a closed genus-0 surface, from its box-type cube-map quads.
 *
 * Input 0: a closed, connected, oriented manifold triangle surface of genus 0 (a topological sphere). The filter
 * computes its spherical conformal map and the cube-map quads (as vtkQuadFromCubeMap does), then the hexes: the
 * n_x × n_y × n_z lattice of the solid box pulled back into the solid through the volumetric harmonic map of a
 * TetGen tetrahedralization with the cube map as boundary values, by point location; then untangled and improved
 * with the boundary fixed. With Padding (default on) one layer of hexes joins each surface quad to a box shrunk
 * inside, so no hex has two faces on the surface. See Filters/Meshing/BallHexMesh.h and
 * Documentation/GenusZero.md ("Ball hex mesh").
 *
 * Input 1 (optional): the quads, already computed, as the output port of a vtkQuadFromCubeMap run on the same
 * surface: `ball->SetInputConnection(1, cubeMap->GetOutputPort())` (or SetQuadsConnection). The filter then computes
 * neither the spherical map nor the quads (TargetQuadCount, Counts and AreaBalance are ignored) and meshes the solid
 * those quads bound: output 1 is that very polydata and the hex mesh's first points are its points, bit for bit.
 * The layout the hexes need beyond the polydata (the box frame on the sphere and the grid angles) is read from the
 * producing filter's GetResult(), so port 1 must be connected to a vtkQuadFromCubeMap (not SetInputData), directly
 * or through at most three single-input filters that pass the polydata on unchanged (ParaView's post filter);
 * anything else, or quads of another surface, is refused (InvalidInput).
 *
 * Output 0: vtkUnstructuredGrid of VTK_HEXAHEDRON cells whose first points are the quad points (output 1's, same
 * ids, same coordinates); cell data `ScaledJacobian` (vtkMeshQuality), `Padding` (1 for the padding layer);
 * point data `OnBoundary`; field data `Genus` (0), `Method` ("cube_map"), `HexCount`, `QuadCount`,
 * `PaddingHexes`, `Counts`, `MinScaledJacobian`, `MeanScaledJacobian`, `InvertedHexes` (scaled Jacobian ≤ 0),
 * `Volume` (Σ exact trilinear volumes), `EnclosedVolume` (of the bilinear quads), `BoundaryMatchesQuads`,
 * `FoldedQuads` (of the cube-map quads), `InvertedBeforeImprovement`, `ImprovementReverted`, `NotLocated`,
 * `Tetrahedra`, `TetPoints`, `TetrahedralizedQuads`,
 * `QuadsGiven` (1: the quads came from input 1; SphereMapMs and QuadsMs are then 0), `SphereMapMs`, `QuadsMs`,
 * `HexMs`.
 * Output 1: the boundary quads (vtkPolyData, point data `Lattice`; with input 1, that polydata itself).
 *
 * Errors (empty output, RequestData returns 0): invalid surfaces; genus ≠ 0 (vtkHexSweep meshes solid tori, from
 * vtkQuadFromFoliation's quads); TetGen refusing the surface.
 */
#ifndef vtkBallHexMesh_h
#define vtkBallHexMesh_h

#include "cmFiltersMeshingModule.h"

#include <vtkUnstructuredGridAlgorithm.h>

#include <memory>

#include <string>

class vtkPolyData;

namespace cm
{
struct BallHexResult;
struct CubeMapQuadMesh;
struct NormalizedFrame;
struct SurfaceMesh;
struct ValidationReport;
}

class CMFILTERSMESHING_EXPORT vtkBallHexMesh : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkBallHexMesh* New();
  vtkTypeMacro(vtkBallHexMesh, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Boundary quads wanted (2(n_x n_y + n_y n_z + n_z n_x) is made close to it). Default 6000.
  vtkSetClampMacro(TargetQuadCount, int, 6, VTK_INT_MAX);
  vtkGetMacro(TargetQuadCount, int);
  ///@}

  ///@{
  /// Subdivision counts along the box axes (largest extent first); all three > 0 override TargetQuadCount.
  vtkSetVector3Macro(Counts, int);
  vtkGetVector3Macro(Counts, int);
  ///@}

  ///@{
  /// The cube map's per-axis area balancing, 0..1 (default 1; see vtkQuadFromCubeMap).
  vtkSetClampMacro(AreaBalance, double, 0.0, 1.0);
  vtkGetMacro(AreaBalance, double);
  ///@}

  ///@{
  /// One layer of hexes along the boundary (default on), PaddingThickness cells thick (default 1).
  vtkSetMacro(Padding, bool);
  vtkGetMacro(Padding, bool);
  vtkBooleanMacro(Padding, bool);
  vtkSetClampMacro(PaddingThickness, double, 0.05, 8.0);
  vtkGetMacro(PaddingThickness, double);
  ///@}

  enum ParameterDomainType
  {
    BOX = 0,
    BALL = 1,
  };
  ///@{
  /// The volumetric harmonic map's target: BOX, the solid box with the cube map as boundary values (the lattice
  /// is the box's), or BALL, the unit ball with the spherical map (the lattice is the cube that made the quads,
  /// an O-grid when padded; the default). See Filters/Meshing/BallHexMesh.h.
  vtkSetClampMacro(ParameterDomain, int, BOX, BALL);
  vtkGetMacro(ParameterDomain, int);
  void SetParameterDomainToBox() { this->SetParameterDomain(BOX); }
  void SetParameterDomainToBall() { this->SetParameterDomain(BALL); }
  ///@}

  ///@{
  /// TetGen switches of the solid's tetrahedralization (default "pYq1.5Q"); must keep the boundary ("pY").
  vtkSetStringMacro(TetGenSwitches);
  vtkGetStringMacro(TetGenSwitches);
  ///@}

  ///@{
  /// Improvement: at most ImprovementSweeps sweeps (default 100; 0 disables) towards corner scaled Jacobian
  /// ImprovementTarget (default 0.55, just below the O-grid's 1/√3), SmoothingIterations guarded smoothing passes (default 10).
  vtkSetClampMacro(ImprovementSweeps, int, 0, VTK_INT_MAX);
  vtkGetMacro(ImprovementSweeps, int);
  vtkSetClampMacro(ImprovementTarget, double, 0.0, 1.0);
  vtkGetMacro(ImprovementTarget, double);
  vtkSetClampMacro(SmoothingIterations, int, 0, VTK_INT_MAX);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  /// Input 1: the quads of vtkQuadFromCubeMap on the same surface (see above); nullptr disconnects them and the
  /// filter computes the quads itself again.
  void SetQuadsConnection(vtkAlgorithmOutput* quads) { this->SetInputConnection(1, quads); }

  /// Whether the last update used the quads of input 1 rather than computing its own.
  vtkGetMacro(QuadsGiven, bool);

  /// Whether the last update failed because of its input rather than a numerical failure.
  vtkGetMacro(InvalidInput, bool);

#if !defined(__VTK_WRAP__)
  /// Everything the last successful update computed, in the input's normalized frame (C++ only).
  const cm::BallHexResult* GetResult() const { return this->Result.get(); }
  const cm::CubeMapQuadMesh* GetQuads() const { return this->Quads.get(); }
#endif

protected:
  vtkBallHexMesh();
  ~vtkBallHexMesh() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The quads of input 1 (a copy of the producing vtkQuadFromCubeMap's result), checked against its polydata and
  /// the surface; false with `error` when they cannot be used.
  bool GivenQuads(vtkPolyData* quads, const cm::SurfaceMesh& surface, const cm::NormalizedFrame& frame,
    std::string& error);
  /// Spherical map and cube-map quads of `mesh` computed here (no input 1); false with the error reported.
  bool ComputeQuads(const cm::SurfaceMesh& mesh, const cm::ValidationReport& report, double& sphereMs,
    double& quadsMs);

  int TargetQuadCount = 6000;
  int Counts[3] = { 0, 0, 0 };
  double AreaBalance = 1.0;
  bool Padding = true;
  double PaddingThickness = 1.0;
  int ParameterDomain = BALL;
  char* TetGenSwitches = nullptr;
  int ImprovementSweeps = 100;
  double ImprovementTarget = 0.55;
  int SmoothingIterations = 10;
  bool InvalidInput = false;
  bool QuadsGiven = false;
  std::unique_ptr<cm::BallHexResult> Result;
  std::unique_ptr<cm::CubeMapQuadMesh> Quads;

private:
  vtkBallHexMesh(const vtkBallHexMesh&) = delete;
  void operator=(const vtkBallHexMesh&) = delete;
};

#endif
