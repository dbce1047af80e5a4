cm_add_gtest(cmConformalMathTests
  SOURCES TestHolomorphicForms.cxx
  LIBRARIES ConformalMeshingConformalMath
  LABELS conformal)

cm_add_gtest(cmConformalFilterTests
  SOURCES TestHolomorphicOneFormFilter.cxx
  LIBRARIES ConformalMeshing::FiltersConformal ConformalMeshing::Sources ConformalMeshing::Common
    VTK::IOGeometry VTK::FiltersCore VTK::FiltersSources VTK::CommonCore
  LABELS conformal)

cm_add_gtest(cmStrebelTests
  SOURCES TestStrebelDifferential.cxx
  LIBRARIES ConformalMeshingStrebelMath
  LABELS conformal)

# The filter tests check leaves against pushed-off loops with Filters/Core's linking numbers.
cm_add_gtest(cmStrebelFilterTests
  SOURCES TestStrebelFilter.cxx
  LIBRARIES ConformalMeshing::FiltersConformal ConformalMeshing::Sources ConformalMeshing::Common
    ConformalMeshingStrebelMath VTK::IOGeometry VTK::FiltersCore VTK::FiltersSources VTK::CommonCore
  LABELS conformal)

# Genus 0: the spherical conformal map (core and vtkSphericalConformalMap).
cm_add_gtest(cmSphericalMapTests
  SOURCES TestSphericalConformalMap.cxx
  LIBRARIES ConformalMeshing::FiltersConformal ConformalMeshing::IO ConformalMeshing::Common
    ConformalMeshing::Sources ConformalMeshingConformalMath VTK::CommonCore VTK::CommonDataModel
  LABELS conformal)

# Genus 0: the density-equalizing map of the sphere (analytic zonal maps, the models' specks).
cm_add_gtest(cmDensityEqualizingTests
  SOURCES TestDensityEqualizingMap.cxx
  LIBRARIES ConformalMeshingConformalMath ConformalMeshing::IO ConformalMeshing::Common ConformalMeshing::Sources
    VTK::CommonCore VTK::CommonDataModel
  LABELS conformal)

# Flat cone metrics (discrete conformal factor, holonomy, Abel–Jacobi residual of the divisor).
cm_add_gtest(cmConeMetricTests
  SOURCES TestConeMetric.cxx
  LIBRARIES ConformalMeshingConformalMath
  LABELS conformal)

cm_add_gtest(cmConeMetricFilterTests
  SOURCES TestConeMetricFilter.cxx
  LIBRARIES ConformalMeshing::FiltersConformal ConformalMeshing::IO ConformalMeshing::Common
    ConformalMeshing::Sources ConformalMeshingConformalMath VTK::IOGeometry VTK::CommonCore VTK::CommonDataModel
  LABELS conformal)

# Benchmark (not a ctest test): cmConeMetricBenchmark, the cone metric and the placement on generated tori.
if (CM_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if (benchmark_FOUND)
    add_executable(cmConeMetricBenchmark BenchmarkConeMetric.cxx)
    target_link_libraries(cmConeMetricBenchmark PRIVATE ConformalMeshingConformalMath cmTestSupport benchmark::benchmark)
  endif ()
endif ()
