cm_add_gtest(cmConformalMathTests
  SOURCES TestHolomorphicForms.cxx
  LIBRARIES ConformalMeshingConformalMath
  LABELS conformal)
