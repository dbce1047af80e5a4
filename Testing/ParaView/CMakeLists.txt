# The ParaView plugin loaded by pvpython and pvbatch (label `paraview`).
find_program(CM_PVPYTHON pvpython)
find_program(CM_PVBATCH pvbatch)
set(plugin "${CM_PLUGIN_DIR}/ConformalMeshing.so")
foreach (program IN ITEMS CM_PVPYTHON CM_PVBATCH)
  if (${program})
    get_filename_component(name "${${program}}" NAME)
    add_test(NAME paraview.${name}.plugin
      COMMAND "${${program}}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/test_plugin.py" "${plugin}")
    set_tests_properties(paraview.${name}.plugin PROPERTIES LABELS "paraview" PASS_REGULAR_EXPRESSION "^ok\n|\nok\n")
  endif ()
endforeach ()
