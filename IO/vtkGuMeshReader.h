/**
 * @class   vtkGuMeshReader
 * @brief   reads the .m surface mesh format of David Gu's group into vtkPolyData
 *
 * A .m file is a list of records, one per line:
 *
 *     # comment
 *     Vertex 1 0.0 0.0 1.0 {uv=(0.5 0.5) normal=(0 0 1)}
 *     Face 1 1 2 3
 *     Edge 1 2 {sharp}
 *     Corner 1 1 {...}
 *
 * Vertex ids are arbitrary non-negative integers (usually 1-based, not necessarily contiguous); faces refer to
 * them. Points are numbered 0, 1, 2, ... in the order of the Vertex lines and faces keep the order of the Face
 * lines. Attribute blocks `{...}` and the Edge and Corner records are ignored. The file's ids are kept as the
 * point-data array "GuVertexId" and the cell-data array "GuFaceId".
 *
 * Malformed input (empty file, no Vertex records, unknown record types, missing or non-numeric coordinates or
 * ids, duplicate vertex ids, faces with fewer than 3 vertices or referring to unknown vertex ids) gives an
 * empty output, a nonzero GetErrorCode() and a message naming the file and line, e.g.
 * "torus.m line 7: face 3 refers to unknown vertex id 99", available from GetLastError().
 */

#ifndef vtkGuMeshReader_h
#define vtkGuMeshReader_h

#include "cmIOModule.h" // for export macro
#include "vtkAbstractPolyDataReader.h"

#include <string> // for std::string

class CMIO_EXPORT vtkGuMeshReader : public vtkAbstractPolyDataReader
{
public:
  static vtkGuMeshReader* New();
  vtkTypeMacro(vtkGuMeshReader, vtkAbstractPolyDataReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The message of the last failed read, or "" when the last read succeeded.
   */
  const char* GetLastError() const { return this->LastError.c_str(); }

protected:
  vtkGuMeshReader();
  ~vtkGuMeshReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkGuMeshReader(const vtkGuMeshReader&) = delete;
  void operator=(const vtkGuMeshReader&) = delete;

  std::string LastError;
};

#endif
