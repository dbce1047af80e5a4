# Readers and writers of the IO module: .off and Gu .m parsing (valid and every malformed kind), extension
# dispatch over VTK's readers, the shared test meshes, and write/read round trips.
cm_add_gtest(cmIOTests
  SOURCES
    TestOFFReader.cxx
    TestGuMeshReader.cxx
    TestMeshReader.cxx
    TestMeshIO.cxx
    TestSharedMeshes.cxx
  LIBRARIES
    ConformalMeshing::IO
    ConformalMeshing::Common
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::IOXML
    VTK::IOLegacy
  LABELS io)
target_include_directories(cmIOTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
