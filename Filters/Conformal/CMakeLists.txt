# Pure math of this module (no VTK types), usable and testable without a pipeline.
add_library(ConformalMeshingConformalMath STATIC HolomorphicForms.cxx SphericalConformalMap.cxx)
target_include_directories(ConformalMeshingConformalMath PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(ConformalMeshingConformalMath PUBLIC ConformalMeshing::Core)
install(TARGETS ConformalMeshingConformalMath EXPORT ConformalMeshing ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")

# Strebel differentials and their foliations. The meridian/longitude classes need the linking numbers of
# Filters/Topology (ConformalMeshingTopologyMath); when that folder is left out of the build (CM_SKIP_DIRS) its
# three TetGen-free sources are compiled in here instead.
add_library(ConformalMeshingStrebelMath STATIC StrebelDifferential.cxx StrebelFoliation.cxx StrebelTrajectories.cxx)
target_include_directories(ConformalMeshingStrebelMath PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(ConformalMeshingStrebelMath PUBLIC ConformalMeshingConformalMath)
set(cm_topology_dir "${CMAKE_CURRENT_SOURCE_DIR}/../Topology")
set(cm_topology_sources LinkingNumbers.cxx IntegerLattice.cxx DomainGeometry.cxx)
if (EXISTS "${cm_topology_dir}/SelfIntersections.h")
  # Self-intersecting surfaces are reported as not bounding a solid.
  target_compile_definitions(ConformalMeshingStrebelMath PRIVATE CM_HAVE_SELF_INTERSECTIONS=1)
  list(APPEND cm_topology_sources SelfIntersections.cxx)
endif ()
if ("Filters/Topology" IN_LIST CM_SKIP_DIRS)
  list(TRANSFORM cm_topology_sources PREPEND "${cm_topology_dir}/")
  target_sources(ConformalMeshingStrebelMath PRIVATE ${cm_topology_sources})
  target_include_directories(ConformalMeshingStrebelMath PRIVATE "${cm_topology_dir}")
else ()
  target_link_libraries(ConformalMeshingStrebelMath PRIVATE ConformalMeshingTopologyMath)
endif ()
install(TARGETS ConformalMeshingStrebelMath EXPORT ConformalMeshing ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")

vtk_module_add_module(ConformalMeshing::FiltersConformal
  CLASSES vtkHolomorphicOneForm vtkStrebelDifferential vtkSphericalConformalMap)
vtk_module_link(ConformalMeshing::FiltersConformal PRIVATE ConformalMeshingConformalMath ConformalMeshingStrebelMath)
