/**
 * @class   vtkStrictPLYReader
 * @brief   reads the geometry of Stanford .ply files (ASCII and binary) into vtkPolyData, strictly
 *
 * Reads the `vertex` element's x, y, z properties (any PLY number type) and the `face` element's
 * `vertex_indices` (or `vertex_index`) list; every other element and property (colours, normals, texture
 * coordinates, edges, materials) is read past and ignored. Formats: `ascii 1.0`, `binary_little_endian 1.0`,
 * `binary_big_endian 1.0`. Points are stored in double precision, in file order; faces become polygons.
 *
 * The header is checked against the file before any element is read: the counts must fit in the bytes that
 * follow the header (an ASCII value needs at least 2 bytes, a binary one its size), so a header that declares
 * 10^9 vertices over an empty body fails at once instead of reading for minutes. Malformed input (no `ply`
 * magic, unknown format or type, a vertex element without x, y or z, counts the file cannot hold, values
 * that are not numbers, NaN or infinite coordinates, list lengths past the end of the file, faces with fewer
 * than 3 vertices, indices out of range) gives an empty output, a nonzero GetErrorCode() and a message naming
 * the file and the line (ASCII, header) or byte offset (binary body), available from GetLastError(), e.g.
 *   "m.ply: the header declares 3 vertices, 0 faces; their values need at least 17 bytes but the file has
 *    4 bytes after the header (truncated file, or wrong counts)"
 *   "m.ply line 4: the vertex element has no property y (x, y and z are required)"
 *
 * vtkMeshReader uses this reader for .ply instead of vtkPLYReader, which crashes on some malformed files.
 */

#ifndef vtkStrictPLYReader_h
#define vtkStrictPLYReader_h

#include "cmIOModule.h" // for export macro
#include "vtkAbstractPolyDataReader.h"

#include <string> // for std::string

class CMIO_EXPORT vtkStrictPLYReader : public vtkAbstractPolyDataReader
{
public:
  static vtkStrictPLYReader* New();
  vtkTypeMacro(vtkStrictPLYReader, vtkAbstractPolyDataReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The message of the last failed read, or "" when the last read succeeded.
   */
  const char* GetLastError() const { return this->LastError.c_str(); }

protected:
  vtkStrictPLYReader();
  ~vtkStrictPLYReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkStrictPLYReader(const vtkStrictPLYReader&) = delete;
  void operator=(const vtkStrictPLYReader&) = delete;

  std::string LastError;
};

#endif
