cm_add_gtest(cmMeshingMathTests
  SOURCES TestQuadMeshing.cxx
  LIBRARIES ConformalMeshingMeshingMath
  LABELS meshing)

cm_add_gtest(cmMeshingFilterTests
  SOURCES TestQuadFromFoliationFilter.cxx
  LIBRARIES ConformalMeshing::FiltersMeshing ConformalMeshing::IO ConformalMeshing::Common ConformalMeshing::Sources
    ConformalMeshingMeshingMath VTK::CommonCore VTK::CommonDataModel
  LABELS meshing)

cm_add_gtest(cmHexSweepTests
  SOURCES TestHexSweep.cxx
  LIBRARIES ConformalMeshingSweepMath ConformalMeshingMeshingMath ConformalMeshingStrebelMath
  LABELS meshing)

cm_add_gtest(cmHexSweepFilterTests
  SOURCES TestHexSweepFilter.cxx
  LIBRARIES ConformalMeshing::FiltersMeshing ConformalMeshing::FiltersTopology ConformalMeshing::IO
    ConformalMeshing::Common ConformalMeshing::Sources ConformalMeshingSweepMath ConformalMeshingMeshingMath
    ConformalMeshingStrebelMath VTK::CommonCore VTK::CommonDataModel VTK::FiltersGeometry VTK::IOGeometry
  LABELS meshing)

# vtkStrebelDifferential → vtkQuadFromFoliation: quads from the Strebel output's FoliationH / FoliationStarH.
cm_add_gtest(cmStrebelToQuadsTests
  SOURCES TestStrebelToQuads.cxx
  LIBRARIES ConformalMeshing::FiltersMeshing ConformalMeshing::FiltersConformal ConformalMeshing::Sources
    ConformalMeshing::Common ConformalMeshingMeshingMath ConformalMeshingStrebelMath VTK::CommonCore
    VTK::CommonDataModel
  LABELS meshing)

# Genus 0: cube-map quads (core and vtkQuadFromCubeMap).
cm_add_gtest(cmCubeMapQuadsTests
  SOURCES TestCubeMapQuads.cxx
  LIBRARIES ConformalMeshing::FiltersMeshing ConformalMeshing::FiltersConformal ConformalMeshing::IO
    ConformalMeshing::Common ConformalMeshing::Sources ConformalMeshingMeshingMath ConformalMeshingConformalMath
    VTK::CommonCore VTK::CommonDataModel
  LABELS meshing)

# The normalized frame: forms, quads and hexes of a torus scaled by 1e-150 .. 1e150.
cm_add_gtest(cmNormalizedFrameTests
  SOURCES TestNormalizedFrame.cxx
  LIBRARIES ConformalMeshing::FiltersMeshing ConformalMeshing::FiltersConformal ConformalMeshing::Common
    ConformalMeshing::Sources ConformalMeshing::IO ConformalMeshingMeshingMath VTK::CommonCore
    VTK::CommonDataModel
  LABELS meshing)

# Genus 0: hex meshes of the ball from the cube-map quads (core and vtkBallHexMesh).
cm_add_gtest(cmBallHexMeshTests
  SOURCES TestBallHexMesh.cxx
  LIBRARIES ConformalMeshing::FiltersMeshing ConformalMeshing::FiltersTopology ConformalMeshing::FiltersConformal
    ConformalMeshing::IO ConformalMeshing::Common ConformalMeshing::Sources ConformalMeshingBallMath
    ConformalMeshingMeshingMath ConformalMeshingConformalMath VTK::CommonCore VTK::CommonDataModel
  LABELS meshing)

# Open disks and annuli: boundary-aligned quads from the conformal rectangle / flat cylinder (core and filter).
cm_add_gtest(cmBoundaryQuadsTests
  SOURCES TestBoundaryQuads.cxx
  LIBRARIES ConformalMeshing::FiltersMeshing ConformalMeshing::IO ConformalMeshing::Common ConformalMeshing::Sources
    ConformalMeshingMeshingMath VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore
  LABELS meshing)

# The density-equalizing warp of the disk's rectangle (area balancing): closed-form cartograms.
cm_add_gtest(cmDensityEqualizingWarpTests
  SOURCES TestDensityEqualizingWarp.cxx
  LIBRARIES ConformalMeshingMeshingMath
  LABELS meshing)

# Surfaces with boundary and no canonical flat domain (genus >= 1, concave planar domains): quads of a symmetric
# form of the Schottky double.
cm_add_gtest(cmBoundarySymmetricQuadsTests
  SOURCES TestBoundarySymmetricQuads.cxx
  LIBRARIES ConformalMeshing::FiltersMeshing ConformalMeshing::IO ConformalMeshing::Common ConformalMeshing::Sources
    ConformalMeshingMeshingMath VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore
  LABELS meshing)

# Quads from a cone divisor: the seamless grid map with quarter-turn transitions and its extraction.
cm_add_gtest(cmConeGridMapTests
  SOURCES TestConeGridMap.cxx
  LIBRARIES ConformalMeshingMeshingMath cmTestSupport
  LABELS meshing)

# Benchmarks (not ctest tests): cmConeQuadsBenchmark, the cone grid map and the adaptive quads on generated tori;
# cmBoundaryQuadsBenchmark, the boundary quads of an 80k-vertex disk and L.
if (CM_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if (benchmark_FOUND)
    add_executable(cmConeQuadsBenchmark BenchmarkConeQuads.cxx)
    target_link_libraries(cmConeQuadsBenchmark PRIVATE ConformalMeshingMeshingMath cmTestSupport benchmark::benchmark)
    add_executable(cmBoundaryQuadsBenchmark BenchmarkBoundaryQuads.cxx)
    # The round-hole plate is header-only (Support/RoundHolePlate.h): the benchmark needs no test library.
    target_include_directories(cmBoundaryQuadsBenchmark PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Support")
    target_link_libraries(cmBoundaryQuadsBenchmark PRIVATE ConformalMeshingMeshingMath benchmark::benchmark)
  endif ()
endif ()

# vtkQuadFromConeMetric: placed and given cones, refusals, the shared models at 4000 quads.
cm_add_gtest(cmQuadFromConeMetricTests
  SOURCES TestQuadFromConeMetric.cxx
  LIBRARIES ConformalMeshing::FiltersMeshing ConformalMeshing::IO ConformalMeshing::Common ConformalMeshing::Sources
    ConformalMeshingMeshingMath cmTestSupport VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore
  LABELS meshing)

# The motorcycle graph and patch layout of quad meshes (the T-mesh of issue 13) on exact generated quad surfaces.
cm_add_gtest(cmQuadLayoutTests
  SOURCES TestQuadLayout.cxx
  LIBRARIES ConformalMeshingMeshingMath cmTopologyTestSurfaces
  LABELS meshing)
