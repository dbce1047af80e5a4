# Pure math of this module (no VTK types): the integer grid map, the quad extraction and the pipeline.
add_library(ConformalMeshingMeshingMath STATIC IntegerGridMap.cxx GridMapRounding.cxx GridMapCorrection.cxx
  GridMapUntangling.cxx AreaBalance.cxx QuadExtraction.cxx QuadMeshGate.cxx QuadMeshing.cxx
  SurfaceDistance.cxx CubeMapQuads.cxx CubeMapRelaxation.cxx QuadSurfaceRelaxation.cxx BoundaryQuads.cxx
  BoundaryQuadsCorners.cxx BoundaryQuadsLattice.cxx BoundaryQuadsDensity.cxx BoundaryQuadsPolygon.cxx
  BoundaryQuadsPolygonMetric.cxx
  BoundaryQuadsSymmetric.cxx
  BoundaryQuadsConeDouble.cxx
  StarRefinement.cxx IsometricFrames.cxx ConeGridMap.cxx ConeGridMapField.cxx ConeGridMapFit.cxx ConeQuads.cxx
  QuadLayout.cxx)
target_include_directories(ConformalMeshingMeshingMath PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(ConformalMeshingMeshingMath PUBLIC ConformalMeshing::Core ConformalMeshingConformalMath)
install(TARGETS ConformalMeshingMeshingMath EXPORT ConformalMeshing ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")

# The hex sweep of solid tori over Filters/Volume (its hex-existence verdict on rejected input from Filters/Topology).
add_library(ConformalMeshingSweepMath STATIC SweepStructure.cxx HexSweep.cxx)
target_include_directories(ConformalMeshingSweepMath PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(ConformalMeshingSweepMath PUBLIC ConformalMeshing::Core ConformalMeshing::Volume
  ConformalMeshingTopologyMath)
install(TARGETS ConformalMeshingSweepMath EXPORT ConformalMeshing ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")

# The hex mesh of a genus-0 solid from its cube-map quads, over Filters/Volume.
add_library(ConformalMeshingBallMath STATIC BallHexMesh.cxx)
target_include_directories(ConformalMeshingBallMath PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(ConformalMeshingBallMath PUBLIC ConformalMeshing::Core ConformalMeshing::Volume
  ConformalMeshingMeshingMath)
install(TARGETS ConformalMeshingBallMath EXPORT ConformalMeshing ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")

vtk_module_add_module(ConformalMeshing::FiltersMeshing
  CLASSES vtkQuadFromFoliation vtkHexSweep vtkQuadFromCubeMap vtkBallHexMesh vtkQuadFromBoundaryMap
    vtkQuadFromConeMetric
  SOURCES vtkQuadScaledJacobian.cxx
  PRIVATE_HEADERS vtkQuadScaledJacobian.h)
# PUBLIC: GetResult() exposes the core types (QuadMeshing.h) to C++ users such as cmesh.
vtk_module_link(ConformalMeshing::FiltersMeshing PUBLIC ConformalMeshingMeshingMath ConformalMeshingSweepMath
  ConformalMeshingBallMath)
