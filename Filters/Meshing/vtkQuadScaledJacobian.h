// The scaled Jacobian of quad meshes as the quad filters report it (vtkMeshQuality, the Verdict definition): the
// cell array `ScaledJacobian` and its minimum and mean. A helper of the vtk* filters (not a class), private to the
// FiltersMeshing module.
#pragma once

#include <vector>

class vtkPolyData;

namespace cm
{

/// Adds the cell array `ScaledJacobian` to `quads` and returns its minimum and mean (0 for no quads). Where
/// vtkMeshQuality gives no value, `fallback` (one per quad) is used when given, else 0.
void AddQuadScaledJacobian(
  vtkPolyData* quads, double& minimum, double& mean, const std::vector<double>* fallback = nullptr);

} // namespace cm
