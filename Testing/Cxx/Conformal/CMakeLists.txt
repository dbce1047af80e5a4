cm_add_gtest(cmConformalMathTests
  SOURCES TestHolomorphicForms.cxx
  LIBRARIES ConformalMeshingConformalMath
  LABELS conformal)

cm_add_gtest(cmConformalFilterTests
  SOURCES TestHolomorphicOneFormFilter.cxx
  LIBRARIES ConformalMeshing::FiltersConformal ConformalMeshing::Sources ConformalMeshing::Common
    VTK::IOGeometry VTK::FiltersCore VTK::FiltersSources VTK::CommonCore
  LABELS conformal)
