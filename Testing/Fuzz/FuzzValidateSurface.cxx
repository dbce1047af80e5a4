// libFuzzer target for cm::ValidateSurface: points (any doubles, NaN, infinities, huge values included) and
// polygon faces (any degree, any indices, out-of-range ones included) decoded from the input bytes, validated
// with options also taken from the input. Pass: no crash, hang or sanitizer report; every problem has a message.
#include "MeshValidation.h"

#include <fuzzer/FuzzedDataProvider.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  FuzzedDataProvider input(data, size);
  cm::ValidationOptions options;
  options.Faces = input.PickValueInArray(
    { cm::RequiredFaces::Any, cm::RequiredFaces::Triangles, cm::RequiredFaces::Quads });
  options.RequireClosed = input.ConsumeBool();
  options.RequireSingleComponent = input.ConsumeBool();

  cm::SurfaceMesh mesh;
  const int numPoints = input.ConsumeIntegralInRange<int>(0, 64);
  const bool rawDoubles = input.ConsumeBool(); // any bit pattern, or small lattice points (more valid meshes)
  for (int v = 0; v < numPoints; ++v)
  {
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k)
    {
      p[k] = rawDoubles ? input.ConsumeFloatingPoint<double>()
                        : static_cast<double>(input.ConsumeIntegralInRange<int>(-4, 4));
    }
    mesh.Points.push_back(p);
  }
  const int numFaces = input.ConsumeIntegralInRange<int>(0, 128);
  std::vector<int> face;
  for (int f = 0; f < numFaces && input.remaining_bytes() > 0; ++f)
  {
    const int degree = input.ConsumeIntegralInRange<int>(0, 6);
    face.clear();
    for (int c = 0; c < degree; ++c)
    {
      face.push_back(input.ConsumeIntegralInRange<int>(-2, numPoints + 1));
    }
    mesh.Faces.Add(face.begin(), face.end());
  }

  const cm::ValidationReport report = cm::ValidateSurface(mesh, options);
  for (const cm::MeshProblem& problem : report.Problems)
  {
    if (problem.Message.empty())
    {
      std::fprintf(stderr, "problem %s has no message\n", cm::ProblemKindName(problem.Kind));
      std::abort();
    }
  }
  if (!report.HasErrors() && report.Summary.Faces != mesh.NumberOfFaces())
  {
    std::fprintf(stderr, "a valid mesh's summary counts %d faces, the mesh has %d\n", report.Summary.Faces,
      mesh.NumberOfFaces());
    std::abort();
  }
  return 0;
}
