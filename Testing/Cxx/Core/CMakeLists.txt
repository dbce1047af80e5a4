cm_add_gtest(cmCoreTests
  SOURCES TestMeshTopology.cxx TestMeshValidation.cxx TestIntrinsicTriangulation.cxx
  LIBRARIES ConformalMeshing::Core
  LABELS core)
