cm_add_gtest(cmHexUntanglingTests
  SOURCES TestHexUntangling.cxx
  LIBRARIES ConformalMeshing::Volume
  LABELS fast)
