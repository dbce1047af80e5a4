# Pure math of this module (no VTK types): the hex-existence check (Erickson 2014) with its two algorithms
# (linking numbers of pushed-off loops from Filters/Core, Z2 homology of a tetrahedralization from
# Filters/Volume) and the quad-mesh analysis.
add_library(ConformalMeshingTopologyMath STATIC
  Z2Homology.cxx
  HexExistence.cxx
  QuadMeshAnalysis.cxx
  QuadMetricSolver.cxx
  QuadFormZeros.cxx
  AbelJacobi.cxx)
add_library(ConformalMeshing::TopologyMath ALIAS ConformalMeshingTopologyMath)
target_include_directories(ConformalMeshingTopologyMath PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(ConformalMeshingTopologyMath PUBLIC ConformalMeshing::Core ConformalMeshing::Volume)
# Quad-mesh analysis (QuadMeshAnalysis.cxx with QuadMetricSolver, QuadFormZeros, AbelJacobi): the Abel–Jacobi
# residual uses the holomorphic forms.
target_link_libraries(ConformalMeshingTopologyMath PUBLIC ConformalMeshingConformalMath)
install(TARGETS ConformalMeshingTopologyMath EXPORT ConformalMeshing ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")

vtk_module_add_module(ConformalMeshing::FiltersTopology
  CLASSES vtkHexExistenceCheck vtkQuadMeshAnalysis)
vtk_module_link(ConformalMeshing::FiltersTopology PRIVATE ConformalMeshingTopologyMath)
