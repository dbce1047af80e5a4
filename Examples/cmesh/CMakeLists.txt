# The `cmesh` command-line tool: one file per command (Command*.cxx), each registering itself.
file(GLOB cmesh_commands CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Command*.cxx")
list(FILTER cmesh_commands EXCLUDE REGEX "/CommandLine.cxx$")
foreach (skip IN LISTS CM_SKIP_DIRS)
  list(FILTER cmesh_commands EXCLUDE REGEX "^${CMAKE_SOURCE_DIR}/${skip}")
endforeach ()
add_executable(cmesh cmesh.cxx CommandLine.cxx SurfaceInput.cxx ${cmesh_commands})
target_link_libraries(cmesh PRIVATE ${cm_modules} ConformalMeshingConformalMath VTK::nlohmannjson VTK::CommonCore VTK::IOXML VTK::IOLegacy)
vtk_module_autoinit(TARGETS cmesh MODULES ${cm_modules} VTK::IOXML VTK::IOLegacy)
