# The volume layer (pure C++: Eigen and TetGen, no VTK): TetGen tetrahedralization of a closed surface keeping its
# vertices, volumetric harmonic maps on tetrahedra (scalar, circle-valued with integer jumps, sections of a flat
# bundle), point location in a mapped tetrahedral mesh, the hex-mesh type with its quality, and untangling and
# smoothing with a fixed boundary. The hex sweep, the Z2-homology check and the ball/handlebody hex meshers use it.
add_library(ConformalMeshingVolume STATIC
  Tetrahedralization.cxx
  TetComplex.cxx
  VolumetricHarmonicMap.cxx
  TetPointLocation.cxx
  HexMesh.cxx
  HexMeshImprovement.cxx
  HexUntangling.cxx
  FoldoverFreeEnergy.cxx
)
add_library(ConformalMeshing::Volume ALIAS ConformalMeshingVolume)
target_include_directories(ConformalMeshingVolume PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(ConformalMeshingVolume PUBLIC ConformalMeshing::Core PRIVATE TetGen::TetGen)
install(TARGETS ConformalMeshingVolume EXPORT ConformalMeshing ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
