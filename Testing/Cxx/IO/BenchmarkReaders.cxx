// Reading a 117k-vertex OBJ (a 486 x 241 torus grid, 234k triangles, written as most tools do: 9 significant
// digits) with the project's vtkStrictOBJReader against VTK's vtkOBJReader; the same surface as OFF and binary
// PLY for vtkOFFReader and vtkStrictPLYReader (whose predecessor was vtkPLYReader).
#include "TestSurfaces.h"
#include "vtkOFFReader.h"
#include "vtkStrictOBJReader.h"
#include "vtkStrictPLYReader.h"

#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>

#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace
{

const cm::SurfaceMesh& Torus()
{
  static const cm::SurfaceMesh mesh = cmtest::TorusOfRevolution(2.0, 0.7, 486, 241, 0.3);
  return mesh;
}

std::string TempFile(const char* extension)
{
  return (std::filesystem::temp_directory_path() /
           ("cmIOBenchmark-" + std::to_string(::getpid()) + extension))
    .string();
}

struct Files
{
  std::string OBJ = TempFile(".obj"), OFF = TempFile(".off"), PLY = TempFile(".ply");
  Files()
  {
    const cm::SurfaceMesh& mesh = Torus();
    FILE* obj = std::fopen(this->OBJ.c_str(), "w");
    FILE* off = std::fopen(this->OFF.c_str(), "w");
    std::fprintf(obj, "# torus grid, %d vertices\n", mesh.NumberOfPoints());
    std::fprintf(off, "OFF\n%d %d 0\n", mesh.NumberOfPoints(), mesh.NumberOfFaces());
    for (const Eigen::Vector3d& p : mesh.Points)
    {
      std::fprintf(obj, "v %.9g %.9g %.9g\n", p.x(), p.y(), p.z());
      std::fprintf(off, "%.9g %.9g %.9g\n", p.x(), p.y(), p.z());
    }
    for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    {
      const int* v = mesh.Faces.Begin(f);
      std::fprintf(obj, "f %d %d %d\n", v[0] + 1, v[1] + 1, v[2] + 1);
      std::fprintf(off, "3 %d %d %d\n", v[0], v[1], v[2]);
    }
    std::fclose(obj);
    std::fclose(off);
    std::ofstream ply(this->PLY, std::ios::binary);
    ply << "ply\nformat binary_little_endian 1.0\nelement vertex " << mesh.NumberOfPoints()
        << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << mesh.NumberOfFaces()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const Eigen::Vector3d& p : mesh.Points)
    {
      const float q[3] = { static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()) };
      ply.write(reinterpret_cast<const char*>(q), sizeof q);
    }
    for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    {
      const uint8_t three = 3;
      ply.write(reinterpret_cast<const char*>(&three), 1);
      ply.write(reinterpret_cast<const char*>(mesh.Faces.Begin(f)), 3 * sizeof(int));
    }
  }
  ~Files()
  {
    std::remove(this->OBJ.c_str());
    std::remove(this->OFF.c_str());
    std::remove(this->PLY.c_str());
  }
};

const Files& TheFiles()
{
  static const Files files;
  return files;
}

template <class Reader>
void Read(benchmark::State& state, const std::string& path)
{
  for (auto _ : state)
  {
    vtkNew<Reader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    if (reader->GetOutput()->GetNumberOfPoints() != Torus().NumberOfPoints() ||
      reader->GetOutput()->GetNumberOfCells() != Torus().NumberOfFaces())
    {
      state.SkipWithError("wrong number of points or cells");
      break;
    }
  }
  state.counters["vertices"] = Torus().NumberOfPoints();
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
}

void OBJ_Strict(benchmark::State& state)
{
  Read<vtkStrictOBJReader>(state, TheFiles().OBJ);
}
void OBJ_VTK(benchmark::State& state)
{
  Read<vtkOBJReader>(state, TheFiles().OBJ);
}
void OFF_Project(benchmark::State& state)
{
  Read<vtkOFFReader>(state, TheFiles().OFF);
}
void PLYBinary_Strict(benchmark::State& state)
{
  Read<vtkStrictPLYReader>(state, TheFiles().PLY);
}
void PLYBinary_VTK(benchmark::State& state)
{
  Read<vtkPLYReader>(state, TheFiles().PLY);
}

// CPU time of the process: on a loaded machine (shared cores) wall time includes waiting for a core.
} // namespace

BENCHMARK(OBJ_Strict)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(OBJ_VTK)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(OFF_Project)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(PLYBinary_Strict)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(PLYBinary_VTK)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

int main(int argc, char** argv)
{
#if defined(__GLIBC__)
  // As cmesh does (Examples/cmesh/cmesh.cxx): keep freed blocks for reuse instead of returning them to the system,
  // so that every iteration does not pay for touching fresh pages.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
