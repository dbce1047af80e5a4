find_package(GTest REQUIRED)
include(GoogleTest)

# Tests that read ../shared/data skip (GTEST_SKIP) when it is absent.
get_filename_component(CM_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
set(CM_SHARED_DATA_DIR "${CM_SHARED_DATA_DIR}" CACHE PATH "Folder of the shared test meshes")

include(CLI/CLITest.cmake) # cm_add_cli_test(), for every test folder
add_subdirectory(Cxx)
add_subdirectory(Layering)
add_subdirectory(CLI)
add_subdirectory(Corpus) # scripts/corpus.py on the CI subset (label corpus)
if (CM_PYTHON_DIR)
  add_subdirectory(Python)
endif ()
if (CM_ENABLE_FUZZING)
  add_subdirectory(Fuzz) # libFuzzer targets (scripts/fuzz.sh)
endif ()
if (CM_PLUGIN_DIR)
  add_subdirectory(ParaView)
endif ()
