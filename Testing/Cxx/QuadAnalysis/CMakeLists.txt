# Quad-mesh analysis (DESIGN.md §4.9): hand-made quad meshes with known valences, the IMR 2017 boundary formula,
# and the Abel–Jacobi residual on the quad meshes vtkQuadFromFoliation produces.
cm_add_gtest(cmQuadAnalysisTests
  SOURCES TestQuadMeshAnalysis.cxx
  LIBRARIES ConformalMeshingTopologyMath
  LABELS analysis)

cm_add_gtest(cmQuadAnalysisFilterTests
  SOURCES TestQuadMeshAnalysisFilter.cxx
  LIBRARIES ConformalMeshing::FiltersTopology ConformalMeshing::FiltersMeshing ConformalMeshing::IO
    ConformalMeshing::Common ConformalMeshingTopologyMath VTK::CommonCore VTK::CommonDataModel
  LABELS analysis)
