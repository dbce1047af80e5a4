# The pure C++ math core: Eigen and the standard library only, no VTK types in its headers.
add_library(ConformalMeshingCore STATIC
  MeshTopology.cxx
  MeshValidation.cxx
  CotanOperators.cxx
  HomologyBasis.cxx
  IntrinsicTriangulation.cxx
)
add_library(ConformalMeshing::Core ALIAS ConformalMeshingCore)
target_include_directories(ConformalMeshingCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ConformalMeshing>")
target_link_libraries(ConformalMeshingCore PUBLIC Eigen3::Eigen)
install(TARGETS ConformalMeshingCore EXPORT ConformalMeshing ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
