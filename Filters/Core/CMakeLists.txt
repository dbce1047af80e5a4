# The pure C++ math core: Eigen and the standard library only, no VTK types in its headers. It holds the
# primitives every algorithm shares (Documentation/Architecture.md): surface connectivity and validation, cotan
# operators, tree-cotree homology, integer lattices, linking numbers and push-offs, self-intersections, the geometry
# of the domain a closed surface bounds, timing and edge keys.
add_library(ConformalMeshingCore STATIC
  MeshTopology.cxx
  MeshValidation.cxx
  CotanOperators.cxx
  HomologyBasis.cxx
  IntegerLattice.cxx
  LatticeReduction.cxx
  DomainGeometry.cxx
  LinkingNumbers.cxx
  SelfIntersections.cxx
  IntrinsicTriangulation.cxx
  SparseCholesky.cxx
  NormalizedFrame.cxx
)
add_library(ConformalMeshing::Core ALIAS ConformalMeshingCore)
target_include_directories(ConformalMeshingCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ConformalMeshing>")
target_link_libraries(ConformalMeshingCore PUBLIC Eigen3::Eigen)
if (TARGET CHOLMOD::CHOLMOD)
  # SparseCholesky::Method::Cholmod: CHOLMOD supernodal in a module loaded on first use (CholmodBackend.h says
  # why), else Eigen's SimplicialLDLT. Nothing links CHOLMOD (or OpenBLAS) directly.
  add_library(ConformalMeshingCholmod MODULE CholmodBackend.cxx)
  set_target_properties(ConformalMeshingCholmod PROPERTIES OUTPUT_NAME cmCholmodBackend PREFIX "lib"
    CXX_VISIBILITY_PRESET hidden)
  target_link_libraries(ConformalMeshingCholmod PRIVATE Eigen3::Eigen CHOLMOD::CHOLMOD)
  set_source_files_properties(SparseCholesky.cxx PROPERTIES
    COMPILE_DEFINITIONS "CM_CHOLMOD_MODULE_DIR=\"${CMAKE_LIBRARY_OUTPUT_DIRECTORY}\"")
  target_link_libraries(ConformalMeshingCore PRIVATE ${CMAKE_DL_LIBS})
  add_dependencies(ConformalMeshingCore ConformalMeshingCholmod)
  install(TARGETS ConformalMeshingCholmod LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
endif ()
install(TARGETS ConformalMeshingCore EXPORT ConformalMeshing ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
