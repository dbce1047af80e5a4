# Readers and writers of the IO module: .off, Gu .m, strict .obj, .ply and legacy .vtk parsing (valid and every malformed kind), extension
# dispatch over VTK's readers, the shared test meshes, and write/read round trips.
cm_add_gtest(cmIOTests
  SOURCES
    TestOFFReader.cxx
    TestGuMeshReader.cxx
    TestStrictOBJReader.cxx
    TestStrictPLYReader.cxx
    TestStrictLegacyReader.cxx
    TestInputCoordinates.cxx
    TestFuzzRegressions.cxx
    TestMeshReader.cxx
    TestMeshIO.cxx
    TestSharedMeshes.cxx
  LIBRARIES
    ConformalMeshing::IO
    ConformalMeshing::Common
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::IOXML
    VTK::IOLegacy
  LABELS io)
target_include_directories(cmIOTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")

# Benchmark (not a ctest test): cmIOBenchmark reads a 117k-vertex OBJ with vtkStrictOBJReader and vtkOBJReader.
if (CM_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if (benchmark_FOUND)
    add_executable(cmIOBenchmark BenchmarkReaders.cxx)
    target_link_libraries(cmIOBenchmark PRIVATE ConformalMeshing::IO cmTestSupport VTK::IOGeometry VTK::IOPLY
      VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel benchmark::benchmark)
  endif ()
endif ()
