// cmesh quad on surfaces with boundary: boundary-aligned quads of disks and annuli (vtkQuadFromBoundaryMap),
// held to a validation gate, and their JSON report ("method": "boundary_map").
#pragma once

#include "CommandLine.h"
#include "SurfaceInput.h"

#include <string>

class vtkPolyData;

namespace cmesh
{

/// Why the boundary quads fail the gate (every input boundary loop one closed quad loop, the boundary formula
/// Σ_int (4 − k) + Σ_bdry (3 − k) = 4χ, no interior singular vertex, every boundary point on the input boundary,
/// no corner folded against the surface), empty when they pass.
std::string BoundaryQuadsGateFailure(vtkPolyData* quads);

/// `cmesh quad` on a validated surface with boundary (a disk or an annulus).
int RunBoundaryQuad(const Arguments& args, const SurfaceInput& input, double readMs);

} // namespace cmesh
