// cmesh on closed genus-0 surfaces: box-type cube-map quads (vtkQuadFromCubeMap) held to the same validation
// gate as the foliation quads, and their JSON report. `cmesh quad`, `hex` and `pipeline` dispatch here by genus.
#pragma once

#include "CommandLine.h"
#include "SurfaceInput.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;
class vtkQuadFromCubeMap;

namespace cmesh
{

/// Why the cube-map quads fail the gate (closed oriented manifold, χ = V − F = 2, exactly 8 vertices of valence 3
/// and all others 4 — Gauss–Bonnet Σ(4 − k) = 4χ —, no corner folded against the surface), empty when they pass.
std::string CubeMapGateFailure(vtkPolyData* quads);

/// vtkQuadFromCubeMap on a validated genus-0 surface with the target of `args` (--target-quads, default
/// `defaultTarget`, or --size H: area / H² quads) and --area-balance when given. Throws Failure when the filter
/// fails or the quads fail the gate (no quads leave), BadInput for arguments that apply to genus ≥ 1 only.
vtkSmartPointer<vtkQuadFromCubeMap> CubeMapQuads(
  const SurfaceInput& input, const Arguments& args, int defaultTarget, const std::string& command);

/// The figures of the cube-map quads for the JSON report ("method": "cube_map").
Json CubeMapQuadsJson(vtkQuadFromCubeMap* filter);

/// vtkQuadFromCubeMap on `surface` (areaBalance < 0: the filter's default), null with `failure` set when the filter
/// fails (`invalidInput` then says whether it blamed its input) or the quads fail the gate.
vtkSmartPointer<vtkQuadFromCubeMap> GatedCubeMapQuads(
  vtkPolyData* surface, int targetQuads, double areaBalance, bool hausdorff, std::string& failure, bool& invalidInput);

/// `cmesh pipeline` on a genus-0 surface: cube-map quads → hex-existence verdict → ball hex mesh on those quads
/// (vtkBallHexMesh's input 1), the same report layout as for genus ≥ 1 (steps.quad, steps.hexcheck, steps.hex;
/// "method": "cube_map").
/// With `pictures`: <prefix>-quads.png (the quads, the 8 corners marked) and, when made, <prefix>-hex.png (the hex
/// mesh clipped through its centre).
Json RunGenusZeroPipelineSteps(vtkPolyData* surface, const std::string& prefix, int targetQuads, bool targetGiven,
  double areaBalance, bool pictures, int pictureWidth, int pictureHeight, bool progress);

/// `cmesh quad` on a genus-0 surface.
int RunGenusZeroQuad(const Arguments& args, const SurfaceInput& input, double readMs);

/// `cmesh hex` on a genus-0 triangle surface: the gated cube-map quads, then vtkBallHexMesh on those very quads
/// (its input 1: they are not computed again; padded O-grid of the ball); exit 1 with the reason unless the hexes
/// are all positive and their boundary is exactly the quads.
int RunGenusZeroHex(const Arguments& args, const SurfaceInput& input, double readMs);

} // namespace cmesh
