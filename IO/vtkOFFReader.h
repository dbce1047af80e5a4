/**
 * @class   vtkOFFReader
 * @brief   reads Object File Format (.off) surface meshes into vtkPolyData
 *
 * Reads the ASCII OFF format: an `OFF` header line (the counts may follow on the same line), a counts line
 * `V F E` (the edge count is optional and ignored), V vertex lines `x y z`, then F face lines
 * `n i0 i1 ... i(n-1)` with 0-based vertex indices. `#` starts a comment that runs to the end of the line;
 * blank lines are skipped. The COFF/NOFF/STOFF variants are accepted: extra per-vertex values (colours,
 * normals, texture coordinates) and per-face colour values after the indices are ignored. 4OFF, nOFF and
 * binary OFF are rejected with an error.
 *
 * Points are stored in double precision, in file order; faces become polygons in file order.
 *
 * Malformed input (empty file, bad header, missing or negative counts, counts the file cannot hold,
 * non-numeric tokens, too few coordinates or indices, faces with fewer than 3 vertices, indices out of range,
 * truncated files) gives an empty output, a nonzero GetErrorCode() and a message naming the file and line,
 * e.g. "g.off line 12: expected 3 coordinates, found 2", available from GetLastError().
 */

#ifndef vtkOFFReader_h
#define vtkOFFReader_h

#include "cmIOModule.h" // for export macro
#include "vtkAbstractPolyDataReader.h"

#include <string> // for std::string

class CMIO_EXPORT vtkOFFReader : public vtkAbstractPolyDataReader
{
public:
  static vtkOFFReader* New();
  vtkTypeMacro(vtkOFFReader, vtkAbstractPolyDataReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The message of the last failed read, or "" when the last read succeeded.
   */
  const char* GetLastError() const { return this->LastError.c_str(); }

protected:
  vtkOFFReader();
  ~vtkOFFReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkOFFReader(const vtkOFFReader&) = delete;
  void operator=(const vtkOFFReader&) = delete;

  std::string LastError;
};

#endif
