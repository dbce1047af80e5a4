// The steps of `cmesh pipeline`, each running one filter, writing its files and returning its figures.
#pragma once

#include "CommandLine.h"

#include "StrebelDifferential.h"

#include <string>

class vtkPolyData;
class vtkStrebelDifferential;

namespace cmesh
{

struct PipelineOptions
{
  double TargetEdgeLength = 0.0; // 0: use TargetQuadCount
  int TargetQuadCount = 2000;
  /// Whether the target (count or size) is the user's: if not and no quad mesh passes the gate at it, the quad
  /// step tries twice and four times as many quads ("more quads help"), reported as steps.quad.target_quads.
  bool TargetGiven = false;
  double AreaBalance = 0.0; // vtkQuadFromFoliation::AreaBalance of the quad step
  bool AreaBalanceGiven = false; // if not, a solid torus's quads get HexAreaBalance
  bool Pictures = true;
  int PictureWidth = 800, PictureHeight = 600;
  bool Progress = false; // one line per step on stderr
};

/// The class of `--class` (cmesh quad): "meridians", "longitudes" or comma-separated integer periods p1,...,p2g;
/// throws BadInput for anything else.
void SetStrebelClass(vtkStrebelDifferential* strebel, const std::string& text);

/// The value of `--area-balance` (cmesh quad, cmesh hex): `fallback` when absent; throws BadInput outside [0, 1].
double AreaBalanceArgument(const Arguments& args, double fallback = 0.0);

/// The area balance the hex step of a solid torus uses when none is given: with the natural coordinate of ω the
/// quads miss thin parts and the swept hexes lose 5–7% of the volume (kitten, Bob); at 0.75 every shared solid
/// torus is within 1.7% at 2000–5000 quads with min scaled Jacobian ≥ 0.19 and mean ≥ 0.87 (1: mean 0.83).
constexpr double HexAreaBalance = 0.75;

/// "meridians", "longitudes" or "explicit" (cmesh links the filter modules, not the Strebel math library).
const char* ClassLabel(cm::StrebelClass c);

/// Runs forms → foliation → quads → hex verdict → hex mesh on `surface`, writing `prefix`-*.vtp/.vtu/.png; returns
/// the report {"steps": {...}, "timings_ms": {...}}. The hex mesh (vtkHexSweep, `prefix`-hex.vtu) is made when the
/// surface bounds a solid torus (genus 1, meridian Strebel class); then the quad step itself is sweepable, so the
/// hex mesh's boundary is the reported quad mesh. Otherwise steps.hex is {made: false, reason}. Throws BadInput for
/// an unusable surface.
Json RunPipelineSteps(vtkPolyData* surface, const std::string& prefix, const PipelineOptions& options);

} // namespace cmesh
