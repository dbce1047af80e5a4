# The `cmesh` command-line tool: one file per command (Command*.cxx), each registering itself.
file(GLOB cmesh_commands CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Command*.cxx")
list(FILTER cmesh_commands EXCLUDE REGEX "/CommandLine.cxx$")
foreach (skip IN LISTS CM_SKIP_DIRS)
  list(FILTER cmesh_commands EXCLUDE REGEX "^${CMAKE_SOURCE_DIR}/${skip}")
endforeach ()
set(cmesh_rendering)
if (TARGET VTK::RenderingOpenGL2 AND TARGET VTK::IOImage)
  # Offscreen PNG pictures (needs an X server at run time; xvfb-run on headless machines).
  set(cmesh_rendering Pictures.cxx)
endif ()
add_executable(cmesh cmesh.cxx CommandLine.cxx SurfaceInput.cxx PipelineSteps.cxx GenusZero.cxx OpenSurface.cxx StrebelBoundary.cxx
  AdaptiveQuads.cxx ${cmesh_rendering} ${cmesh_commands})
if (cmesh_rendering)
  target_compile_definitions(cmesh PRIVATE CM_HAVE_RENDERING)
  target_link_libraries(cmesh PRIVATE VTK::RenderingOpenGL2 VTK::RenderingCore VTK::IOImage VTK::FiltersCore
    VTK::FiltersGeneral VTK::FiltersSources)
  vtk_module_autoinit(TARGETS cmesh MODULES VTK::RenderingOpenGL2)
  # cmesh opens the X connection itself (with retries) instead of letting VTK abort when it fails.
  find_package(X11 QUIET)
  if (X11_FOUND AND TARGET X11::X11)
    target_compile_definitions(cmesh PRIVATE CM_HAVE_X11)
    target_link_libraries(cmesh PRIVATE X11::X11)
  endif ()
endif ()
target_link_libraries(cmesh PRIVATE ${cm_modules} ConformalMeshingConformalMath VTK::nlohmannjson VTK::CommonCore VTK::IOXML VTK::IOLegacy)
vtk_module_autoinit(TARGETS cmesh MODULES ${cm_modules} VTK::IOXML VTK::IOLegacy)
