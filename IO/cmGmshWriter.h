// Gmsh MSH 4.1 (ASCII) writer for linear meshes: vertices, lines, triangles, quads, tetrahedra, hexahedra.
#pragma once

#include <string>

class vtkDataSet;

namespace cm
{

/// Writes `mesh` as Gmsh MSH 4.1 ASCII: one elementary entity per dimension present (volume 1, surface 1, ...),
/// one element block per cell type, node tags = point id + 1. VTK's and Gmsh's node orders agree for these
/// linear cells. Fails (false, `error` set) on other cell types, empty data or an unwritable file.
bool WriteGmsh41(vtkDataSet* mesh, const std::string& path, std::string& error);

} // namespace cm
