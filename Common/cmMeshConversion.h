// Conversion between VTK data and the math core's SurfaceMesh, and small helpers for the filters' field data.
// Every filter converts vtkPolyData -> SurfaceMesh once, runs the core, and writes arrays with these helpers.
#pragma once

#include "MeshTopology.h"
#include "MeshValidation.h"
#include "NormalizedFrame.h"
#include "SurfaceMesh.h"
#include "cmCommonModule.h"

#include <vtkSmartPointer.h>

#include <string>
#include <utility>
#include <vector>

class vtkDataObject;
class vtkPolyData;
class vtkFieldData;

namespace cm
{

/// Copies the points and the polygons of `input` into `mesh`. Fails (false, with `error` set) on an empty or
/// missing input, on triangle strips (run vtkTriangleFilter) and on vertices or lines mixed with polygons.
CMCOMMON_EXPORT bool FromPolyData(vtkPolyData* input, SurfaceMesh& mesh, std::string& error);

/// FromPolyData followed by ValidateSurface(mesh, options): false with `error` set ("invalid input surface: "
/// followed by every error found) when either fails. Warnings stay in report.Problems (IsError false).
/// With `frame`, the mesh is returned in its normalized frame (NormalizedFrame.h: centroid at the origin, unit
/// bounding-box diagonal) and `frame` maps it back: the core then computes on numbers near 1 at any input scale.
CMCOMMON_EXPORT bool ToValidSurface(vtkPolyData* input, const ValidationOptions& options, SurfaceMesh& mesh,
  ValidationReport& report, std::string& error, NormalizedFrame* frame = nullptr);

/// The cones of a point-data valence array `arrayName` (one integer per point, e.g. vtkConeMetric's
/// `ConeValence`): every point whose value is not 0 and not the regular valence (4 inside, 2 on the boundary), as
/// (point, valence), in point order. No array (or no name): no cones. False with `error` naming the point on a
/// wrong shape or a value that is not an integer.
CMCOMMON_EXPORT bool ReadValenceArray(vtkPolyData* input, const char* arrayName, const MeshTopology& topology,
  std::vector<std::pair<int, int>>& cones, std::string& error);

/// A vtkPolyData with the mesh's points and polygons.
CMCOMMON_EXPORT vtkSmartPointer<vtkPolyData> ToPolyData(const SurfaceMesh& mesh);

/// Field-data helpers: one array per global result, complex values as 2 components (re, im).
CMCOMMON_EXPORT void SetFieldValue(vtkFieldData* fd, const char* name, double value);
CMCOMMON_EXPORT void SetFieldValue(vtkFieldData* fd, const char* name, int value);
CMCOMMON_EXPORT void SetFieldString(vtkFieldData* fd, const char* name, const std::string& value);
/// `values` has tuples × components entries, row-major.
CMCOMMON_EXPORT void SetFieldArray(
  vtkFieldData* fd, const char* name, int components, const std::vector<double>& values);

} // namespace cm
