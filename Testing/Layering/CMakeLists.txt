# The layering test (Documentation/Architecture.md): every #include of Filters/ follows an allowed arrow, the pure
# layers include no VTK, no source file is over 900 lines and no math-core function over 150. The table of allowed
# arrows is in check_layering.py, one line per layer.
find_package(Python3 COMPONENTS Interpreter QUIET)
if (Python3_Interpreter_FOUND)
  add_test(NAME layering COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py"
    "${CMAKE_SOURCE_DIR}")
  set_tests_properties(layering PROPERTIES LABELS "layering;fast")
else ()
  message(STATUS "ConformalMeshing: no Python 3 interpreter; the layering test is not added")
endif ()
