# Pure math of this module (no VTK types): the integer grid map, the quad extraction and the pipeline.
add_library(ConformalMeshingMeshingMath STATIC IntegerGridMap.cxx QuadExtraction.cxx QuadMeshing.cxx
  SurfaceDistance.cxx)
target_include_directories(ConformalMeshingMeshingMath PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(ConformalMeshingMeshingMath PUBLIC ConformalMeshing::Core ConformalMeshingConformalMath)
install(TARGETS ConformalMeshingMeshingMath EXPORT ConformalMeshing ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")

vtk_module_add_module(ConformalMeshing::FiltersMeshing
  CLASSES vtkQuadFromFoliation)
# PUBLIC: GetResult() exposes the core types (QuadMeshing.h) to C++ users such as cmesh.
vtk_module_link(ConformalMeshing::FiltersMeshing PUBLIC ConformalMeshingMeshingMath)
