# cm_add_gtest(<name> SOURCES ... LIBRARIES ... [LABELS ...]): one GoogleTest executable, its tests registered
# with ctest one by one (gtest_discover_tests), labelled for `ctest -L`.
function (cm_add_gtest name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LIBRARIES;LABELS")
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBRARIES} cmTestSupport GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    "CM_SHARED_DATA_DIR=\"${CM_SHARED_DATA_DIR}\""
    "CM_BINARY_DIR=\"${CMAKE_BINARY_DIR}\""
    "CM_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
  gtest_discover_tests(${name} PROPERTIES LABELS "${arg_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction ()

# Generated analytic test surfaces and shared-data helpers (pure C++ over the math core).
add_library(cmTestSupport STATIC Support/TestSurfaces.cxx Support/SharedData.cxx)
target_include_directories(cmTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Support")
target_link_libraries(cmTestSupport PUBLIC ConformalMeshing::Core GTest::gtest)
target_compile_definitions(cmTestSupport PRIVATE "CM_SHARED_DATA_DIR=\"${CM_SHARED_DATA_DIR}\"")

file(GLOB cm_test_folders LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach (folder IN LISTS cm_test_folders)
  file(RELATIVE_PATH relative "${CMAKE_SOURCE_DIR}" "${folder}")
  if (IS_DIRECTORY "${folder}" AND EXISTS "${folder}/CMakeLists.txt" AND NOT relative IN_LIST CM_SKIP_DIRS)
    add_subdirectory("${folder}")
  endif ()
endforeach ()
