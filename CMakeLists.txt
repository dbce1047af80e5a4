cmake_minimum_required(VERSION 3.16)
# C is needed too: HDF5 (pulled in through VTK's Exodus support) runs C try_compiles.
project(ConformalMeshing VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(BUILD_SHARED_LIBS "Build the VTK modules as shared libraries (needed for Python and ParaView)" ON)
option(CM_ENABLE_SANITIZERS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CM_BUILD_TESTING "Build the test suites" ON)
option(CM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# libFuzzer targets (Testing/Fuzz): clang only; every target of the tree gets coverage instrumentation and
# ASan + UBSan, the fuzz targets link libFuzzer's main. Use a tree of its own (scripts/fuzz.sh: build-fuzz).
option(CM_ENABLE_FUZZING "Build the libFuzzer targets (clang; instruments the whole build tree)" OFF)
if (CM_ENABLE_FUZZING)
  if (NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CM_ENABLE_FUZZING needs clang (e.g. CC=clang CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif ()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif ()
if (CM_ENABLE_SANITIZERS)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif ()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TetGen REQUIRED)
# SuiteSparse CHOLMOD for cm::SparseCholesky (supernodal Cholesky); without it SimplicialLDLT is used.
option(CM_USE_CHOLMOD "Use SuiteSparse CHOLMOD when it is found" ON)
if (CM_USE_CHOLMOD)
  find_package(CHOLMOD) # cmake/FindCHOLMOD.cmake: the imported target CHOLMOD::CHOLMOD
endif ()
if (TARGET CHOLMOD::CHOLMOD)
  message(STATUS "ConformalMeshing: sparse Cholesky by CHOLMOD (${CHOLMOD_LIBRARY})")
else ()
  message(STATUS "ConformalMeshing: CHOLMOD not used; sparse Cholesky by Eigen's SimplicialLDLT")
endif ()

# Every VTK module the project's modules, tools and tests use must be listed here.
find_package(VTK 9.1 REQUIRED
  COMPONENTS
    CommonCore CommonDataModel CommonExecutionModel CommonMisc CommonTransforms
    FiltersCore FiltersGeneral FiltersGeometry FiltersSources FiltersVerdict FiltersModeling FiltersExtraction
    ImagingCore ImagingHybrid
    IOCore IOLegacy IOXML IOGeometry IOPLY
    nlohmannjson
  OPTIONAL_COMPONENTS
    Python WrappingPythonCore
    RenderingCore RenderingOpenGL2 RenderingFreeType InteractionStyle IOImage TestingRendering
    IOExodus)
message(STATUS "ConformalMeshing: VTK ${VTK_VERSION} from ${VTK_DIR}")

# Pure C++ layers (no VTK types): static libraries linked into the VTK modules and the tests. Layers and their
# arrows: Documentation/Architecture.md (checked by the `layering` test).
add_subdirectory(Filters/Core)
add_subdirectory(Filters/Volume)

# The project's VTK modules.
vtk_module_find_modules(cm_module_files "${CMAKE_CURRENT_SOURCE_DIR}")
# Developer aid: folders (relative to the source tree) to leave out of this build, e.g. "IO;Testing/Cxx/IO".
set(CM_SKIP_DIRS "" CACHE STRING "Source folders to leave out of the build (developer aid)")
foreach (skip IN LISTS CM_SKIP_DIRS)
  list(FILTER cm_module_files EXCLUDE REGEX "^${CMAKE_CURRENT_SOURCE_DIR}/${skip}/")
endforeach ()
vtk_module_scan(
  MODULE_FILES     ${cm_module_files}
  PROVIDES_MODULES cm_modules
  WANT_BY_DEFAULT  ON
  HIDE_MODULES_FROM_CACHE ON
  ENABLE_TESTS     OFF)
vtk_module_build(
  MODULES          ${cm_modules}
  INSTALL_EXPORT   ConformalMeshing
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/ConformalMeshing"
  VERSION          "${PROJECT_VERSION}"
  SOVERSION        "0")

# Python wrapping: `import conformalmeshing` with the system python3 or pvpython.
set(CM_PYTHON_DIR "")
if (VTK_WRAP_PYTHON AND TARGET VTK::WrappingPythonCore)
  vtk_module_python_default_destination(cm_python_destination)
  vtk_module_wrap_python(
    MODULES             ${cm_modules}
    TARGET              ConformalMeshing::Python
    WRAPPED_MODULES     cm_wrapped_modules
    INSTALL_EXPORT      ConformalMeshingPython
    PYTHON_PACKAGE      "conformalmeshing"
    MODULE_DESTINATION  "${cm_python_destination}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    BUILD_STATIC        OFF
    INSTALL_HEADERS     OFF)
  set(cm_library_names)
  foreach (module IN LISTS cm_modules)
    _vtk_module_get_module_property("${module}" PROPERTY "library_name" VARIABLE library_name)
    list(APPEND cm_library_names "'${library_name}'")
  endforeach ()
  list(JOIN cm_library_names ", " CM_PYTHON_MODULES)
  set(CM_PYTHON_DIR "${CMAKE_BINARY_DIR}/${cm_python_destination}")
  configure_file(Wrapping/Python/__init__.py.in "${CM_PYTHON_DIR}/conformalmeshing/__init__.py" @ONLY)
  install(FILES "${CM_PYTHON_DIR}/conformalmeshing/__init__.py"
    DESTINATION "${cm_python_destination}/conformalmeshing")
else ()
  message(STATUS "ConformalMeshing: VTK without Python wrapping; the Python package is not built")
endif ()

# ParaView plugin, when ParaView's development files are there (not with a standalone VTK).
find_package(ParaView QUIET COMPONENTS RemotingCore RemotingServerManager)
set(CM_PLUGIN_DIR "")
if (ParaView_FOUND)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS  cm_plugins
    ENABLE_BY_DEFAULT ON
    HIDE_PLUGINS_FROM_CACHE ON)
  paraview_plugin_build(
    PLUGINS              ${cm_plugins}
    RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
    DISABLE_XML_DOCUMENTATION ON)
  set(CM_PLUGIN_DIR "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/ConformalMeshing")
  message(STATUS "ConformalMeshing: ParaView ${ParaView_VERSION} plugin in ${CM_PLUGIN_DIR}")
else ()
  message(STATUS "ConformalMeshing: ParaView not found; the plugin is not built")
endif ()

add_subdirectory(Examples)

if (CM_BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()
