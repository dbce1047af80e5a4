# Pure math of this module (no VTK types), usable and testable without a pipeline.
add_library(ConformalMeshingConformalMath STATIC HolomorphicForms.cxx)
target_include_directories(ConformalMeshingConformalMath PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(ConformalMeshingConformalMath PUBLIC ConformalMeshing::Core)
install(TARGETS ConformalMeshingConformalMath EXPORT ConformalMeshing ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")

vtk_module_add_module(ConformalMeshing::FiltersConformal
  CLASSES vtkHolomorphicOneForm)
vtk_module_link(ConformalMeshing::FiltersConformal PRIVATE ConformalMeshingConformalMath)
