# Pure math of this module (no VTK types), usable and testable without a pipeline.
add_library(ConformalMeshingConformalMath STATIC HolomorphicForms.cxx SphericalConformalMap.cxx
  DensityEqualizingMap.cxx ConeMetric.cxx ConeMetricHolonomy.cxx
  ConePlacement.cxx DoubleCover.cxx)
target_include_directories(ConformalMeshingConformalMath PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(ConformalMeshingConformalMath PUBLIC ConformalMeshing::Core)
install(TARGETS ConformalMeshingConformalMath EXPORT ConformalMeshing ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")

# Strebel differentials and their foliations (the meridian/longitude classes use Filters/Core's linking numbers
# and self-intersection test).
add_library(ConformalMeshingStrebelMath STATIC StrebelDifferential.cxx StrebelFoliation.cxx StrebelTrajectories.cxx)
target_include_directories(ConformalMeshingStrebelMath PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(ConformalMeshingStrebelMath PUBLIC ConformalMeshingConformalMath)
install(TARGETS ConformalMeshingStrebelMath EXPORT ConformalMeshing ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")

vtk_module_add_module(ConformalMeshing::FiltersConformal
  CLASSES vtkHolomorphicOneForm vtkStrebelDifferential vtkSphericalConformalMap vtkConeMetric)
vtk_module_link(ConformalMeshing::FiltersConformal PRIVATE ConformalMeshingConformalMath ConformalMeshingStrebelMath)
