# Python tests run with Debian's /usr/bin/python3 (a pyenv python3 cannot import Debian's VTK), with the build
# tree's package on PYTHONPATH.
set(CM_PYTHON_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH "Python that can import VTK")
function (cm_add_python_test name script)
  add_test(NAME ${name} COMMAND "${CM_PYTHON_EXECUTABLE}" "${script}" ${ARGN})
  set_tests_properties(${name} PROPERTIES
    LABELS python
    ENVIRONMENT "PYTHONPATH=${CM_PYTHON_DIR};CM_SHARED_DATA_DIR=${CM_SHARED_DATA_DIR};CM_BINARY_DIR=${CMAKE_BINARY_DIR}"
    SKIP_RETURN_CODE 77)
endfunction ()

file(GLOB cm_python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach (script IN LISTS cm_python_tests)
  get_filename_component(stem "${script}" NAME_WE)
  cm_add_python_test("python.${stem}" "${script}")
endforeach ()

# The same package in ParaView's own interpreter.
find_program(CM_PVPYTHON pvpython)
if (CM_PVPYTHON)
  add_test(NAME pvpython.test_holomorphic_oneform
    COMMAND "${CM_PVPYTHON}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/test_holomorphic_oneform.py")
  set_tests_properties(pvpython.test_holomorphic_oneform PROPERTIES
    LABELS "python;paraview"
    ENVIRONMENT "PYTHONPATH=${CM_PYTHON_DIR}")
endif ()

# The examples in Examples/Python run as tests too.
file(GLOB cm_python_examples CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/Examples/Python/*.py")
foreach (script IN LISTS cm_python_examples)
  get_filename_component(stem "${script}" NAME_WE)
  cm_add_python_test("python.example.${stem}" "${script}")
endforeach ()
