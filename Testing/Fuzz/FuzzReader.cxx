// libFuzzer target for one mesh format (CM_FUZZ_EXTENSION, e.g. ".obj"): the input bytes are written to a file
// of that extension and read the way cmesh reads its input (cm::ReadSurfaceFile: vtkMeshReader, then the
// conversion of .vtu/.vtk data sets to a surface), then converted to the core's SurfaceMesh and validated.
// Any outcome is fine except a crash, a hang or a sanitizer report; a failed read must come with a message.
#include "cmMeshConversion.h"
#include "cmMeshIO.h"

#include "MeshValidation.h"

#include <vtkObject.h>
#include <vtkPolyData.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

#ifndef CM_FUZZ_EXTENSION
#error "define CM_FUZZ_EXTENSION, e.g. \".obj\""
#endif

namespace
{

const std::string& InputPath()
{
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/cm-fuzz-" + std::to_string(::getpid()) + CM_FUZZ_EXTENSION;
  }();
  return path;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  vtkObject::GlobalWarningDisplayOff(); // VTK's readers print warnings for bad files; noise at 1000s of runs/s
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  {
    std::ofstream out(InputPath(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  std::string error;
  vtkSmartPointer<vtkPolyData> surface = cm::ReadSurfaceFile(InputPath(), error);
  if (!surface)
  {
    if (error.empty())
    {
      std::fprintf(stderr, "a failed read gave no message\n");
      std::abort();
    }
    return 0;
  }
  cm::ValidationOptions options;
  options.Faces = cm::RequiredFaces::Any;
  options.RequireClosed = false;
  options.RequireSingleComponent = false;
  cm::SurfaceMesh mesh;
  cm::ValidationReport report;
  if (cm::ToValidSurface(surface, options, mesh, report, error))
  {
    (void)cm::ValidateSurface(mesh); // the default (strict) options too
  }
  return 0;
}
