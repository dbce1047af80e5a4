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

# The filter tests check leaves against pushed-off loops with Filters/Topology's linking numbers (compiled into
# ConformalMeshingStrebelMath when that folder is skipped).
cm_add_gtest(cmStrebelFilterTests
  SOURCES TestStrebelFilter.cxx
  LIBRARIES ConformalMeshing::FiltersConformal ConformalMeshing::Sources ConformalMeshing::Common
    ConformalMeshingStrebelMath VTK::IOGeometry VTK::FiltersCore VTK::FiltersSources VTK::CommonCore
  LABELS conformal)
target_include_directories(cmStrebelFilterTests PRIVATE "${CMAKE_SOURCE_DIR}/Filters/Topology")
if (NOT "Filters/Topology" IN_LIST CM_SKIP_DIRS)
  target_link_libraries(cmStrebelFilterTests PRIVATE ConformalMeshingTopologyMath)
endif ()

# Genus 0: the spherical conformal map (core and vtkSphericalConformalMap).
cm_add_gtest(cmSphericalMapTests
  SOURCES TestSphericalConformalMap.cxx
  LIBRARIES ConformalMeshing::FiltersConformal ConformalMeshing::IO ConformalMeshing::Common
    ConformalMeshing::Sources ConformalMeshingConformalMath VTK::CommonCore VTK::CommonDataModel
  LABELS conformal)
