cm_add_gtest(cmHexUntanglingTests
  SOURCES TestHexUntangling.cxx TestFoldoverFreeEnergy.cxx
  LIBRARIES ConformalMeshing::Volume
  LABELS fast)
