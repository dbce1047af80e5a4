find_package(GTest REQUIRED)
include(GoogleTest)

# Tests that read ../shared/data skip (GTEST_SKIP) when it is absent.
get_filename_component(CM_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
set(CM_SHARED_DATA_DIR "${CM_SHARED_DATA_DIR}" CACHE PATH "Folder of the shared test meshes")

add_subdirectory(Cxx)
if (CM_PYTHON_DIR)
  add_subdirectory(Python)
endif ()
