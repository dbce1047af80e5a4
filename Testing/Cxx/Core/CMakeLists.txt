cm_add_gtest(cmCoreTests
  SOURCES TestMeshTopology.cxx TestMeshValidation.cxx
  LIBRARIES ConformalMeshing::Core
  LABELS core)
