# Robustness of cmesh (issue 17): inputs that used to crash or hang it, non-finite and huge coordinates, and
# determinism (two runs on the same input write byte-identical files). Labels: cli, robustness.
set(robust_data "${CMAKE_CURRENT_SOURCE_DIR}/Data")
set(robust_dir "${CMAKE_CURRENT_BINARY_DIR}/robustness")
file(MAKE_DIRECTORY "${robust_dir}")

# --- PLY files that crashed (segmentation fault) or hung (> 20 s) with vtkPLYReader: now exit 2 at once --------
foreach (command IN ITEMS info oneform quad)
  cm_add_cli_test(cli.robust.ply_one_property.${command} EXIT 2
    ARGS ${command} "${robust_data}/ply_one_property_short_body.ply"
    STDERR "ply_one_property_short_body\\.ply line 3: the vertex element has no property y \\(x, y and z are required\\)"
    STDOUT_NOT "."
    TIMEOUT 20
    LABELS robustness)
  cm_add_cli_test(cli.robust.ply_billion_vertices.${command} EXIT 2
    ARGS ${command} "${robust_data}/ply_billion_vertices_no_data.ply"
    STDERR "the header declares 1000000000 vertices, 0 faces; their values need at least 12000000000 bytes but the file has 0 bytes after the header"
    STDOUT_NOT "."
    TIMEOUT 20
    LABELS robustness)
endforeach ()
cm_add_cli_test(cli.robust.ply_xyz_short_body EXIT 2
  ARGS oneform "${robust_data}/ply_xyz_short_body.ply"
  STDERR "need at least 17 bytes but the file has 4 bytes after the header \\(truncated file, or wrong counts\\)"
  TIMEOUT 20
  LABELS robustness)

# --- OBJ coordinates: NaN and infinity are read errors naming the line; 1e308 is "too large", not "zero area" ---
foreach (value IN ITEMS nan inf)
  foreach (command IN ITEMS info oneform)
    cm_add_cli_test(cli.robust.obj_${value}.${command} EXIT 2
      ARGS ${command} "${robust_data}/${value}_first_vertex.obj"
      STDERR "${value}_first_vertex\\.obj line 1: coordinate '${value}' of vertex 1 is not finite \\(NaN or infinity\\)"
      STDOUT_NOT "."
      LABELS robustness)
  endforeach ()
endforeach ()
cm_add_cli_test(cli.robust.obj_zero_index EXIT 2
  ARGS oneform "${robust_data}/zero_index.obj"
  STDERR "zero_index\\.obj line 7: face corner '0': vertex indices start at 1"
  LABELS robustness)
cm_add_cli_test(cli.robust.huge_coordinates.info EXIT 0 JSON
  ARGS info "${robust_data}/huge_coordinates.obj" --json
  JSON_EQUAL problems.0.kind=coordinate_too_large problems.0.error=true problems.0.count=1 problems.0.where.0=0
  STDOUT_NOT "zero area"
  LABELS robustness)
cm_add_cli_test(cli.robust.huge_coordinates.oneform EXIT 2
  ARGS oneform "${robust_data}/huge_coordinates.obj"
  STDERR "the coordinates are too large to normalize \\(the bounding-box diagonal overflows a double\\): the largest is point 0 at \\(-1.7e\\+308, 0, 0\\)"
  STDERR_NOT "zero area"
  LABELS robustness)

# --- Determinism: oneform and quad twice on the same generated genus-2 surface, byte-identical outputs ---------
cm_add_cli_test(cli.robust.make_genus2 EXIT 0
  ARGS generate --genus 2 --resolution 30 -o "${robust_dir}/genus2.vtp"
  LABELS robustness)
set_tests_properties(cli.robust.make_genus2 PROPERTIES FIXTURES_SETUP robust_genus2)
set(robust_driver "${CMAKE_CURRENT_SOURCE_DIR}/RunTwiceAndCompare.cmake")
foreach (case IN ITEMS "oneform|vtp|" "quad|vtu|--target-quads;1500")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 command)
  list(GET parts 1 ext)
  list(SUBLIST parts 2 -1 extra)
  set(spec "${robust_dir}/deterministic_${command}.cmake")
  set(content "set(RUN_COMMAND [==[$<TARGET_FILE:cmesh>]==] ${command} [==[${robust_dir}/genus2.vtp]==]")
  foreach (arg IN LISTS extra)
    string(APPEND content " [==[${arg}]==]")
  endforeach ()
  string(APPEND content " -o)\nset(OUTPUT_A [==[${robust_dir}/${command}_a.${ext}]==])\n"
    "set(OUTPUT_B [==[${robust_dir}/${command}_b.${ext}]==])\n")
  file(GENERATE OUTPUT "${spec}" CONTENT "${content}")
  add_test(NAME cli.robust.deterministic_${command} COMMAND "${CMAKE_COMMAND}" "-DSPEC=${spec}" -P "${robust_driver}")
  set_tests_properties(cli.robust.deterministic_${command} PROPERTIES
    LABELS "cli;robustness" FIXTURES_REQUIRED robust_genus2 TIMEOUT 900)
endforeach ()

# Option values: std::stod reads "nan" and "inf"; cmesh refuses them.
foreach (value IN ITEMS nan inf -inf)
  cm_add_cli_test(cli.robust.option_${value} EXIT 2
    ARGS generate -o "${CMAKE_CURRENT_BINARY_DIR}/never.vtp" --thickness ${value}
    STDERR "--thickness expects a finite number, got '${value}'"
    STDOUT_NOT "."
    LABELS robustness)
endforeach ()
