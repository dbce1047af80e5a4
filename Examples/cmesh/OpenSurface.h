// cmesh quad and cmesh pipeline on surfaces with boundary: boundary-aligned quads of disks, annuli and rectilinear
// planar domains (vtkQuadFromBoundaryMap), held to a validation gate, and their JSON report ("method":
// "boundary_map").
#pragma once

#include "CommandLine.h"
#include "SurfaceInput.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

namespace cm
{
struct BoundaryQuadMesh;
class MeshTopology;
}
class vtkQuadFromBoundaryMap;

namespace cmesh
{

/// Why the boundary quads fail the gate (every input boundary loop one closed quad loop, the boundary formula
/// Σ_int (4 − k) + Σ_bdry (3 − k) = 4χ, no interior singular vertex, every boundary point on the input boundary,
/// no corner folded against the surface), empty when they pass.
std::string BoundaryQuadsGateFailure(vtkPolyData* quads);

/// The Hausdorff distance (over the bounding-box diagonal) above which a disk's conformal quads are retried with
/// area balancing when the user did not choose it.
constexpr double AutomaticBalanceHausdorff = 0.01;

/// vtkQuadFromBoundaryMap on `surface` held to the gate (BoundaryQuadsGateFailure); null with `failure` set when the
/// filter fails (`invalidInput` then says whether it blamed its input) or the quads fail the gate. Unless
/// `areaBalanceGiven`, a disk's rectangle or an annulus's cylinder quads that fail the gate or lie farther than
/// AutomaticBalanceHausdorff from the surface are retried with area balancing 1 and ½, and the balanced ones kept
/// when they pass and are closer (the output's AreaBalance field says which was used).
vtkSmartPointer<vtkQuadFromBoundaryMap> GatedBoundaryQuads(vtkPolyData* surface, int targetQuads, bool hausdorff,
  std::string& failure, bool& invalidInput, double areaBalance = 0.0, bool areaBalanceGiven = false);

/// The figures of the boundary quads for the JSON reports ("method": "boundary_map", domain, map, corners,
/// boundary_formula, ...).
Json BoundaryQuadsJson(vtkPolyData* quads);

/// The boundary Strebel differential's figures (mode "boundary", domain, quadratic_differential, conformal_modulus,
/// boundary_loops, zeros, poles, corners, boundary_formula, double_genus, cylinders) of a disk's rectangle map or an
/// annulus's cylinder map (Domain Disk or Annulus, not PolygonMap).
Json BoundaryStrebelFigures(const cm::BoundaryQuadMesh& map);

/// The same for a rectilinear domain's polygon map (PolygonMap): its cylinders, poles (convex corners) and zeros
/// (reflex corners), and `total_area`, the flat area the cylinders tile.
Json PolygonStrebelFigures(const cm::BoundaryQuadMesh& map, const cm::MeshTopology& topology);

/// Whether some edge of `mesh` has one face (the surface has boundary).
bool HasBoundaryEdges(const cm::SurfaceMesh& mesh);

/// `cmesh strebel` on a surface with boundary (StrebelBoundary.cxx): q = dz² of the conformal rectangle of a disk
/// (1 cylinder on the double, simple poles at the 4 corners), the flat cylinder of an annulus, or the polygon of a
/// rectilinear domain (its horizontal leaves cut into cylinders at the corners' levels); genus ≥ 1 and planar domains
/// with no rectilinear polygon exit 1 with the reason. Writes the surface with `MapCoordinates`, `LeafCoordinate`,
/// `OmegaReal`, `OmegaImag` (-o).
int RunBoundaryStrebel(const Arguments& args, SurfaceInput& input, double readMs);

/// `cmesh quad` on a validated surface with boundary (a disk or an annulus).
int RunBoundaryQuad(const Arguments& args, const SurfaceInput& input, double readMs);

/// `cmesh pipeline` on a surface with boundary: the gated boundary quads (steps.quad, BoundaryQuadsJson, written
/// to `prefix`-quads.vtu/.vtp and drawn to `prefix`-quads.png when `pictures`); steps.oneform, steps.strebel,
/// steps.hexcheck and steps.hex are {made: false, reason}: these quads do not use holomorphic forms, and a surface
/// with boundary bounds no solid. Throws BadInput when the filter
/// refuses the surface, Failure when the quads fail the gate.
Json RunOpenSurfacePipelineSteps(vtkPolyData* surface, const std::string& prefix, int targetQuads, bool pictures,
  int pictureWidth, int pictureHeight, bool progress, double areaBalance = 0.0, bool areaBalanceGiven = false);

} // namespace cmesh
