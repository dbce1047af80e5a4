// cmesh quad --singularities adaptive: quads whose singular vertices are cones placed where the surface needs
// its resolution to change (vtkQuadFromConeMetric), for closed surfaces of any genus.
#pragma once

#include "CommandLine.h"
#include "SurfaceInput.h"

namespace cmesh
{

/// `cmesh quad --singularities adaptive` on a validated closed surface (any genus): --target-quads / --size,
/// --max-singularities N, --target-distortion X, -o, --cones-out, --no-hausdorff, --json. Exit 1 with the reason
/// when no quads pass the gate.
int RunAdaptiveQuad(const Arguments& args, const SurfaceInput& input, double readMs);

} // namespace cmesh
