# Quad-mesh analysis (DESIGN.md §4.9): hand-made quad meshes with known valences, the IMR 2017 boundary formula,
# the Abel–Jacobi residual on generated square-tiled surfaces (pure math) and on the quad meshes
# vtkQuadFromFoliation produces from generated asymmetric surfaces (and shared data when present).
cm_add_gtest(cmQuadAnalysisTests
  SOURCES TestQuadMeshAnalysis.cxx
  LIBRARIES ConformalMeshingTopologyMath
  LABELS analysis)

cm_add_gtest(cmQuadAnalysisFilterTests
  SOURCES TestQuadMeshAnalysisFilter.cxx
  LIBRARIES ConformalMeshing::FiltersTopology ConformalMeshing::FiltersMeshing ConformalMeshing::IO
    ConformalMeshing::Sources ConformalMeshing::Common ConformalMeshingTopologyMath VTK::CommonCore
    VTK::CommonDataModel
  LABELS analysis)
