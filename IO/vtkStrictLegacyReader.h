/**
 * @class   vtkStrictLegacyReader
 * @brief   reads legacy .vtk files holding polydata or an unstructured grid, strictly
 *
 * Reads what VTK's vtkPolyDataWriter and vtkUnstructuredGridWriter write, ASCII or BINARY (big-endian), file
 * versions 2.0 to 5.1: the header, POINTS of any numeric type, VERTICES, LINES, POLYGONS and TRIANGLE_STRIPS
 * (polydata) or CELLS and CELL_TYPES (unstructured grid), in the legacy "n size" layout with per-cell counts
 * (versions below 5) and the OFFSETS/CONNECTIVITY layout (5.x); a FIELD block at data set level; POINT_DATA and
 * CELL_DATA with SCALARS (and their LOOKUP_TABLE line), COLOR_SCALARS, VECTORS, NORMALS, TEXTURE_COORDINATES,
 * TENSORS, TENSORS6, GLOBAL_IDS, PEDIGREE_IDS and FIELD arrays (numeric, bit and string types). LOOKUP_TABLE data
 * blocks and METADATA blocks are skipped. Keywords are case-insensitive, as in VTK; they must match whole.
 *
 * The output is a vtkPolyData or a vtkUnstructuredGrid, as the file's DATASET line says; other data set types
 * (STRUCTURED_POINTS, STRUCTURED_GRID, RECTILINEAR_GRID), polyhedron cells and variant arrays are refused.
 * Every count is checked against the bytes left in the file before anything is allocated, every point id
 * against the points, every cell size against its list and its cell type, offsets must rise from 0 to the
 * connectivity size; NaN, infinite and overflowing coordinates, malformed numbers and a truncated file are
 * errors. Numbers are parsed with std::from_chars. On failure the output is empty, GetErrorCode() is nonzero and
 * GetLastError() names the file and the line, e.g.
 *   "cannot read 't.vtk': line 7: coordinate 'nan' of point 1 (POINTS) is not finite (NaN or infinity)"
 */

#ifndef vtkStrictLegacyReader_h
#define vtkStrictLegacyReader_h

#include "cmIOModule.h" // for export macro
#include "vtkAlgorithm.h"

#include <string> // for std::string

class vtkDataSet;

class CMIO_EXPORT vtkStrictLegacyReader : public vtkAlgorithm
{
public:
  static vtkStrictLegacyReader* New();
  vtkTypeMacro(vtkStrictLegacyReader, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The file to read.
   */
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  /**
   * The message of the last failed read, or "" when the last read succeeded.
   */
  const char* GetLastError() const { return this->LastError.c_str(); }

  /**
   * The output: a vtkPolyData or a vtkUnstructuredGrid.
   */
  vtkDataSet* GetOutput();

  /**
   * The data set type of a legacy file from its header: VTK_POLY_DATA or VTK_UNSTRUCTURED_GRID; otherwise -1
   * with `error` (naming the file) and `code` (a vtkErrorCode) set.
   */
  static int ReadDataSetType(const std::string& fileName, std::string& error, unsigned long& code);

  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

protected:
  vtkStrictLegacyReader();
  ~vtkStrictLegacyReader() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  virtual int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  virtual int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  char* FileName = nullptr;

private:
  vtkStrictLegacyReader(const vtkStrictLegacyReader&) = delete;
  void operator=(const vtkStrictLegacyReader&) = delete;

  std::string LastError;
};

#endif
