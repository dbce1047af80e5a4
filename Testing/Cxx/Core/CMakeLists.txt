cm_add_gtest(cmCoreTests
  SOURCES TestMeshTopology.cxx TestMeshValidation.cxx TestSparseCholesky.cxx TestIntrinsicTriangulation.cxx
  LIBRARIES ConformalMeshing::Core
  LABELS core)
if (TARGET ConformalMeshingCholmod)
  # This build has the CHOLMOD module: the tests must find it, not fall back to SimplicialLDLT silently.
  target_compile_definitions(cmCoreTests PRIVATE CM_EXPECT_CHOLMOD_MODULE)
endif ()

# Benchmark (not a ctest test): cmCoreBenchmark compares CHOLMOD supernodal with SimplicialLDLT (117k vertices).
if (CM_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if (benchmark_FOUND)
    add_executable(cmCoreBenchmark BenchmarkSparseCholesky.cxx)
    target_link_libraries(cmCoreBenchmark PRIVATE ConformalMeshing::Core cmTestSupport benchmark::benchmark)
  endif ()
endif ()
