# --- cmesh pipeline's hex step, and the pictures of hex meshes and hex-existence witnesses ------------------------
# (included from Testing/CLI/CMakeLists.txt: `local` is Testing/CLI/Data)
set(pipeline_hex_dir "${CMAKE_CURRENT_BINARY_DIR}/pipeline-hex")
file(MAKE_DIRECTORY "${pipeline_hex_dir}")
cm_add_cli_test(cli.pipeline_hex.make_torus EXIT 0
  ARGS generate --genus 1 --resolution 30 -o "${pipeline_hex_dir}/torus.vtp"
  LABELS hex)
set_tests_properties(cli.pipeline_hex.make_torus PROPERTIES FIXTURES_SETUP pipeline_hex_torus)

# A generated torus bounds a solid torus: the quad step is sweepable and the hex step sweeps it.
cm_add_cli_test(cli.pipeline_hex.torus EXIT 0 JSON
  ARGS pipeline "${pipeline_hex_dir}/torus.vtp" --target-quads 1500 -o "${pipeline_hex_dir}/json" --no-pictures
    --quiet
  JSON_EQUAL steps.oneform.genus=1 steps.strebel.class=meridians steps.strebel.bounds_solid=true
    steps.quad.sweepable=true steps.quad.closed_manifold=true steps.hexcheck.admits_hex_mesh=true
    steps.hex.made=true steps.hex.boundary_matches_input=true steps.hex.inverted=0 singularities=zeros
  STDOUT "\"hex\": {" "-hex\\.vtu\"" "\"min_scaled_jacobian\": 0\\.[4-9]" "\"sweep_placement\": "
  STDOUT_NOT "\"reason\": \"hex"
  LABELS hex)
# Area-balanced quads are still sweepable and swept.
cm_add_cli_test(cli.pipeline_hex.torus_area_balance EXIT 0 JSON
  ARGS pipeline "${pipeline_hex_dir}/torus.vtp" --target-quads 800 --area-balance 1 -o "${pipeline_hex_dir}/balanced"
    --no-pictures --quiet
  JSON_EQUAL steps.quad.sweepable=true steps.quad.area_balance=1.0 steps.quad.closed_manifold=true
    steps.quad.folded_quads=0 steps.hex.made=true steps.hex.boundary_matches_input=true steps.hex.inverted=0
  LABELS hex)
set_tests_properties(cli.pipeline_hex.torus cli.pipeline_hex.torus_area_balance PROPERTIES
  FIXTURES_REQUIRED pipeline_hex_torus)

# The figures of the hex step agree with the quad step and with the .vtu it wrote.
if (CM_PYTHON_DIR)
  add_test(NAME cli.pipeline_hex.report_and_files
    COMMAND /usr/bin/python3 "${CMAKE_SOURCE_DIR}/Testing/Python/check_pipeline_hex.py" "$<TARGET_FILE:cmesh>"
      "${pipeline_hex_dir}/torus.vtp" "${pipeline_hex_dir}/files")
  set_tests_properties(cli.pipeline_hex.report_and_files PROPERTIES LABELS "cli;hex"
    FIXTURES_REQUIRED pipeline_hex_torus)
  # With pictures: <name>-handles.png and <name>-hex.png, the latter the same as cmesh hex --png draws (skipped
  # without an X display).
  add_test(NAME cli.pipeline_hex.pictures
    COMMAND /usr/bin/python3 "${CMAKE_SOURCE_DIR}/Testing/Python/check_pipeline_hex.py" "$<TARGET_FILE:cmesh>"
      "${pipeline_hex_dir}/torus.vtp" "${pipeline_hex_dir}/pictures" --pictures)
  set_tests_properties(cli.pipeline_hex.pictures PROPERTIES LABELS "cli;hex;rendering" SKIP_RETURN_CODE 77
    FIXTURES_REQUIRED pipeline_hex_torus)
endif ()

# No hex mesh, with the reason: genus 2 (the embedded default), and a genus-1 surface that bounds no solid (an
# immersed tube around the lemniscate).
# On any solid the quads are rounded to even leaves (issue 16): every cycle that bounds in the solid then has even
# length, and the hex-existence check agrees (the default genus-2 input used to give an odd meridian of 19 edges).
cm_add_cli_test(cli.pipeline_hex.genus2_reason EXIT 0 JSON
  ARGS pipeline -o "${pipeline_hex_dir}/default" --no-pictures --quiet
  JSON_EQUAL steps.hex.made=false "steps.hex.reason=hex sweeping needs genus 1" steps.quad.sweepable=false
    steps.quad.even_leaves=true steps.hexcheck.admits_hex_mesh=true steps.hexcheck.reason=admits
  LABELS hex)
# Genus 3 at the default target: two zeros of ω too close at 2000 quads; the pipeline raises its own (default)
# target until the quads pass the gate, and they admit a hex mesh.
cm_add_cli_test(cli.pipeline_hex.shared.three_holes_admits EXIT 0 JSON
  REQUIRES "${shared}/g3_3holes_2k.obj"
  ARGS pipeline "${shared}/g3_3holes_2k.obj" -o "${pipeline_hex_dir}/three_holes" --no-pictures --quiet
  JSON_EQUAL steps.quad.even_leaves=true steps.quad.target_quads=4000 steps.quad.closed_manifold=true
    steps.quad.folded_quads=0 steps.hexcheck.admits_hex_mesh=true
  LABELS hex)
cm_add_cli_test(cli.pipeline_hex.no_solid_reason EXIT 0 JSON
  ARGS pipeline "${local}/lemniscate_tube.obj" -o "${pipeline_hex_dir}/lemniscate" --no-pictures --quiet
  JSON_EQUAL steps.oneform.genus=1 steps.strebel.bounds_solid=false steps.quad.sweepable=false steps.hex.made=false
    "steps.hex.reason=the surface bounds no solid"
  STDOUT "\"detail\": \"[^\"]*intersects itself"
  LABELS hex)

# --png options: bad sizes are bad input.
cm_add_cli_test(cli.hex.png_size_without_png EXIT 2
  ARGS hex "${pipeline_hex_dir}/torus.vtp" --png-size 400x300
  STDERR "--png-size needs --png"
  LABELS hex)
set_tests_properties(cli.hex.png_size_without_png PROPERTIES FIXTURES_REQUIRED pipeline_hex_torus)
cm_add_cli_test(cli.hexcheck.bad_png_size EXIT 2
  ARGS hexcheck "${CMAKE_SOURCE_DIR}/Testing/Cxx/Topology/Data/triangle_tube.obj" --png x.png --png-size 400
  STDERR "--png-size must be WIDTHxHEIGHT"
  LABELS topology)

# Pictures compared with committed baselines (400 x 300; need an X display, else skipped). The threshold is VTK's
# thresholded image error (vtkImageDifference with its default one-pixel shifts and averaging): identical renders
# give 0, a sub-pixel change of the camera 0, while the same torus with 850 instead of 800 target quads gives 7;
# 2 allows rendering noise only.
if (CM_PYTHON_DIR)
  foreach (case IN ITEMS hex-torus handles-triangle-tube quads-genus2 foliation-genus2)
    string(REPLACE "-" "_" test_name "${case}")
    add_test(NAME cli.render.${test_name}
      COMMAND /usr/bin/python3 "${CMAKE_SOURCE_DIR}/Testing/Python/render_and_compare.py"
        "$<TARGET_FILE:cmesh>" "${CMAKE_CURRENT_BINARY_DIR}/rendered" "${CMAKE_SOURCE_DIR}/Testing/Baselines"
        ${case} 2)
    set_tests_properties(cli.render.${test_name} PROPERTIES LABELS "cli;rendering" SKIP_RETURN_CODE 77)
  endforeach ()
endif ()
