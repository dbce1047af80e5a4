cm_add_gtest(cmMeshingMathTests
  SOURCES TestQuadMeshing.cxx
  LIBRARIES ConformalMeshingMeshingMath
  LABELS meshing)

cm_add_gtest(cmMeshingFilterTests
  SOURCES TestQuadFromFoliationFilter.cxx
  LIBRARIES ConformalMeshing::FiltersMeshing ConformalMeshing::IO ConformalMeshing::Common
    ConformalMeshingMeshingMath VTK::CommonCore VTK::CommonDataModel
  LABELS meshing)

cm_add_gtest(cmHexSweepTests
  SOURCES TestHexSweep.cxx
  LIBRARIES ConformalMeshingSweepMath ConformalMeshingMeshingMath ConformalMeshingStrebelMath
  LABELS meshing)
