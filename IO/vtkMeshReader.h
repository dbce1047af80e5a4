/**
 * @class   vtkMeshReader
 * @brief   reads a mesh file, choosing the reader by the file's extension
 *
 * Extensions (case-insensitive) and readers:
 *
 * | extension | reader                        | output                                             |
 * |-----------|-------------------------------|----------------------------------------------------|
 * | .vtp      | vtkXMLPolyDataReader          | vtkPolyData                                        |
 * | .vtu      | vtkXMLUnstructuredGridReader  | vtkUnstructuredGrid                                |
 * | .vtk      | vtkStrictLegacyReader         | vtkPolyData or vtkUnstructuredGrid, as its DATASET |
 * | .stl      | vtkSTLReader                  | vtkPolyData                                        |
 * | .obj      | vtkStrictOBJReader            | vtkPolyData                                        |
 * | .ply      | vtkStrictPLYReader            | vtkPolyData                                        |
 * | .off      | vtkOFFReader                  | vtkPolyData                                        |
 * | .m        | vtkGuMeshReader               | vtkPolyData                                        |
 *
 * VTK's readers often print errors and still produce something. This reader watches them (their error
 * events and error codes) and also treats an output without points as a failure: on any failure the output is
 * empty, GetErrorCode() is nonzero and GetLastError() says what went wrong, naming the file, e.g.
 * "cannot read 'x.foo': unknown extension '.foo' (supported: .vtp .vtu .vtk .stl .obj .ply .off .m)".
 * The messages of the inner readers are captured, not printed; this reader reports each failure once.
 * Legacy .vtk files are read by our own strict reader (VTK 9.2's legacy reader crashes on malformed files).
 * Before vtkSTLReader runs, a binary STL's declared triangle count is checked against the file size (VTK
 * allocates for the count first: a 2 kB file declaring 171 million triangles took minutes and gigabytes).
 */

#ifndef vtkMeshReader_h
#define vtkMeshReader_h

#include "cmIOModule.h" // for export macro
#include "vtkAlgorithm.h"

#include <string> // for std::string

class vtkDataObject;

class CMIO_EXPORT vtkMeshReader : public vtkAlgorithm
{
public:
  static vtkMeshReader* New();
  vtkTypeMacro(vtkMeshReader, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The file to read.
   */
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  /**
   * The message of the last failure, or "" when the last read succeeded.
   */
  const char* GetLastError() const { return this->LastError.c_str(); }

  /**
   * The output data object (same as GetOutputDataObject(0)).
   */
  vtkDataObject* GetOutput();

  /**
   * The extensions this reader handles, lower case, separated by spaces: ".vtp .vtu .vtk .stl .obj .ply .off .m".
   */
  static const char* GetSupportedExtensions();

  /**
   * Whether the file name ends in one of the supported extensions (case-insensitive).
   */
  static bool IsSupportedFileName(const char* fileName);

  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

protected:
  vtkMeshReader();
  ~vtkMeshReader() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  virtual int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  virtual int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  char* FileName;

private:
  vtkMeshReader(const vtkMeshReader&) = delete;
  void operator=(const vtkMeshReader&) = delete;

  void Fail(unsigned long code, const std::string& message);
  int DetermineOutputType(std::string& error, unsigned long& code);

  std::string LastError;
  unsigned long PendingErrorCode = 0; // a failure found while choosing the output type
};

#endif
