// The steps of `cmesh pipeline`, each running one filter, writing its files and returning its figures.
#pragma once

#include "CommandLine.h"

#include <string>

class vtkPolyData;

namespace cmesh
{

struct PipelineOptions
{
  double TargetEdgeLength = 0.0; // 0: use TargetQuadCount
  int TargetQuadCount = 2000;
  bool Pictures = true;
  bool Progress = false; // one line per step on stderr
};

/// Runs forms → foliation → quads → hex verdict on `surface`, writing `prefix`-*.vtp/.vtu/.png; returns the
/// report {"steps": {...}, "timings_ms": {...}}. Throws BadInput for an unusable surface.
Json RunPipelineSteps(vtkPolyData* surface, const std::string& prefix, const PipelineOptions& options);

} // namespace cmesh
