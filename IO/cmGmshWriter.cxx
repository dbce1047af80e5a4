#include "cmGmshWriter.h"

#include <vtkCell.h>
#include <vtkCellType.h>
#include <vtkDataSet.h>
#include <vtkIdList.h>
#include <vtkNew.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <map>
#include <vector>

namespace cm
{

namespace
{

struct GmshType
{
  int Type;      // Gmsh element type
  int Dimension; // of the entity it belongs to
};

// VTK linear cell type -> Gmsh element type (node orders coincide).
const std::map<int, GmshType>& CellTypes()
{
  static const std::map<int, GmshType> types = { { VTK_VERTEX, { 15, 0 } }, { VTK_LINE, { 1, 1 } },
    { VTK_TRIANGLE, { 2, 2 } }, { VTK_QUAD, { 3, 2 } }, { VTK_TETRA, { 4, 3 } }, { VTK_HEXAHEDRON, { 5, 3 } } };
  return types;
}

} // namespace

bool WriteGmsh41(vtkDataSet* mesh, const std::string& path, std::string& error)
{
  if (!mesh || mesh->GetNumberOfPoints() == 0 || mesh->GetNumberOfCells() == 0)
  {
    error = "cannot write '" + path + "': the mesh is empty";
    return false;
  }
  // Cells grouped by Gmsh type, in VTK order within each type.
  std::map<int, std::vector<vtkIdType>> byType;
  std::array<bool, 4> hasDimension{ false, false, false, false };
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    const int vtkType = mesh->GetCellType(c);
    const auto it = CellTypes().find(vtkType);
    if (it == CellTypes().end())
    {
      error = "cannot write '" + path + "' as Gmsh: cell " + std::to_string(c) + " has VTK cell type " +
        std::to_string(vtkType) + " (supported: vertex, line, triangle, quad, tetrahedron, hexahedron)";
      return false;
    }
    byType[it->second.Type].push_back(c);
    hasDimension[it->second.Dimension] = true;
  }
  std::ofstream out(path);
  if (!out)
  {
    error = "cannot write '" + path + "': cannot open the file for writing";
    return false;
  }
  out.precision(17);
  double bounds[6];
  mesh->GetBounds(bounds);
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  // One entity (tag 1) per dimension present; the nodes belong to the highest-dimensional one.
  out << "$Entities\n"
      << (hasDimension[0] ? 1 : 0) << " " << (hasDimension[1] ? 1 : 0) << " " << (hasDimension[2] ? 1 : 0) << " "
      << (hasDimension[3] ? 1 : 0) << "\n";
  if (hasDimension[0])
  {
    out << "1 " << bounds[0] << " " << bounds[2] << " " << bounds[4] << " 0\n";
  }
  for (int d = 1; d <= 3; ++d)
  {
    if (hasDimension[d])
    {
      out << "1 " << bounds[0] << " " << bounds[2] << " " << bounds[4] << " " << bounds[1] << " " << bounds[3]
          << " " << bounds[5] << " 0 0\n";
    }
  }
  out << "$EndEntities\n";
  int top = 3;
  while (!hasDimension[top])
  {
    --top;
  }
  const vtkIdType numPoints = mesh->GetNumberOfPoints();
  out << "$Nodes\n1 " << numPoints << " 1 " << numPoints << "\n" << top << " 1 0 " << numPoints << "\n";
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    out << p + 1 << "\n";
  }
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    double x[3];
    mesh->GetPoint(p, x);
    out << x[0] << " " << x[1] << " " << x[2] << "\n";
  }
  out << "$EndNodes\n";
  const vtkIdType numCells = mesh->GetNumberOfCells();
  out << "$Elements\n" << byType.size() << " " << numCells << " 1 " << numCells << "\n";
  vtkNew<vtkIdList> ids;
  vtkIdType tag = 1;
  for (const auto& [gmshType, cells] : byType)
  {
    int dimension = 0;
    for (const auto& [vtkType, info] : CellTypes())
    {
      dimension = info.Type == gmshType ? info.Dimension : dimension;
    }
    out << dimension << " 1 " << gmshType << " " << cells.size() << "\n";
    for (vtkIdType c : cells)
    {
      mesh->GetCellPoints(c, ids);
      out << tag++;
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        out << " " << ids->GetId(k) + 1;
      }
      out << "\n";
    }
  }
  out << "$EndElements\n";
  out.close();
  if (!out)
  {
    error = "cannot write '" + path + "': writing failed (disk full?)";
    return false;
  }
  return true;
}

} // namespace cm
