// Plain C++ helpers to read and write mesh files, for tools (cmesh) and tests. They never print: every failure
// returns nullptr/false with `error` set to a message naming the file, e.g.
// "cannot read 'x.foo': unknown extension '.foo' (supported: .vtp .vtu .vtk .stl .obj .ply .off .m)" or
// "g.off line 12: expected 3 coordinates, found 2".
#pragma once

#include "cmIOModule.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkDataObject;
class vtkDataSet;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace cm
{

/// Reads any file vtkMeshReader handles (.vtp .vtu .vtk .stl .obj .ply .off .m); the result is detached from
/// the reader. The data object is a vtkPolyData, or the file's own data set type for .vtu and .vtk.
CMIO_EXPORT vtkSmartPointer<vtkDataObject> ReadMeshFile(const std::string& path, std::string& error);

/// Reads a surface: polydata files as they are; a .vtu/.vtk data set made of 2D cells (and possibly vertices
/// and lines) is converted to vtkPolyData with the same points in the same order, so point ids are kept.
/// Fails for a volume mesh (3D cells), nonlinear cells, and non-mesh data.
CMIO_EXPORT vtkSmartPointer<vtkPolyData> ReadSurfaceFile(const std::string& path, std::string& error);

/// Writes `data` by the extension of `path` (case-insensitive):
///   .vtp  a vtkPolyData (or a data set of 2D cells, converted as in ReadSurfaceFile),
///   .vtu  a vtkUnstructuredGrid, or any data set converted to one (e.g. polydata),
///   .vtk  legacy format, binary, any data set.
/// XML files are written binary, appended, raw (not base64) with zlib compression.
CMIO_EXPORT bool WriteMeshFile(vtkDataObject* data, const std::string& path, std::string& error);

/// Extensions ReadMeshFile accepts, lower case with the dot: ".vtp", ".vtu", ".vtk", ".stl", ".obj", ".ply",
/// ".off", ".m".
CMIO_EXPORT std::vector<std::string> SupportedReadExtensions();

/// Extensions WriteMeshFile accepts: ".vtp", ".vtu", ".vtk".
CMIO_EXPORT std::vector<std::string> SupportedWriteExtensions();

/// The polydata view of a data set of 2D cells: same points (shared, same order), point and field data;
/// triangles, quads, polygons and pixels (reordered as quads) become polygons, triangle strips strips,
/// vertices and lines verts and lines; cell data follows the cells (polydata order: verts, lines, polys,
/// strips). Fails with `error` set for 3D and nonlinear cells. `name` starts the messages, e.g. "'x.vtu'" gives
/// "'x.vtu' is a volume mesh (...)". A vtkPolyData input is returned as it is.
CMIO_EXPORT vtkSmartPointer<vtkPolyData> SurfaceFromDataSet(
  vtkDataSet* input, const std::string& name, std::string& error);

/// The unstructured-grid view of a data set: same points in the same order, the same cells with their
/// types, point, cell and field data.
CMIO_EXPORT vtkSmartPointer<vtkUnstructuredGrid> UnstructuredGridFromDataSet(vtkDataSet* input);

} // namespace cm
