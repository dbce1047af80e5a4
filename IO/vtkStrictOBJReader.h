/**
 * @class   vtkStrictOBJReader
 * @brief   reads the geometry of Wavefront .obj files into vtkPolyData, strictly and fast
 *
 * Reads `v x y z [w]` vertices (a 4th value and up to 3 more, e.g. vertex colours, are checked to be numbers
 * and ignored), `f` faces, `l` polylines and `p` points. Face and line corners may be written `i`, `i/t`,
 * `i//n` or `i/t/n`; only the vertex index i is used (texture and normal indices never split vertices).
 * Indices start at 1; a negative index counts back from the last vertex defined before the line (-1 is the
 * latest), as the OBJ format defines. Faces are kept as polygons with the corners in file order (downstream
 * validation triangulates or rejects them). `vt`, `vn`, `vp`, `g`, `o`, `s`, `usemtl`, `mtllib` and the other
 * OBJ statements (free-form curves and surfaces, display attributes) are ignored; `#` starts a comment.
 *
 * Numbers are parsed with std::from_chars (locale-independent). Points are stored in double precision, in file
 * order. Malformed input gives an empty output, a nonzero GetErrorCode() and a message naming the file and the
 * line, available from GetLastError(), e.g.
 *   "t.obj line 1: coordinate 'nan' of vertex 1 is not finite (NaN or infinity)"
 *   "t.obj line 9: face corner '0': vertex indices start at 1 (0 is not a valid OBJ index)"
 *   "t.obj line 9: face corner '12' refers to vertex 12, but the file has 8 vertices"
 *   "t.obj line 3: 'hello' is not an OBJ statement"
 * Coordinates too large for a double (1e400), NaN and infinities, zero and out-of-range indices, faces with
 * fewer than 3 corners, and files without vertices are rejected.
 */

#ifndef vtkStrictOBJReader_h
#define vtkStrictOBJReader_h

#include "cmIOModule.h" // for export macro
#include "vtkAbstractPolyDataReader.h"

#include <string> // for std::string

class CMIO_EXPORT vtkStrictOBJReader : public vtkAbstractPolyDataReader
{
public:
  static vtkStrictOBJReader* New();
  vtkTypeMacro(vtkStrictOBJReader, vtkAbstractPolyDataReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The message of the last failed read, or "" when the last read succeeded.
   */
  const char* GetLastError() const { return this->LastError.c_str(); }

protected:
  vtkStrictOBJReader();
  ~vtkStrictOBJReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkStrictOBJReader(const vtkStrictOBJReader&) = delete;
  void operator=(const vtkStrictOBJReader&) = delete;

  std::string LastError;
};

#endif
