# --- cmesh hex: Strebel (Meridians) → sweepable quads → vtkHexSweep -----------------------------------------------
set(hex_dir "${CMAKE_CURRENT_BINARY_DIR}/hex")
file(MAKE_DIRECTORY "${hex_dir}")
cm_add_cli_test(cli.hex.make_torus EXIT 0
  ARGS generate --genus 1 --resolution 30 -o "${hex_dir}/torus.vtp"
  LABELS hex)
set_tests_properties(cli.hex.make_torus PROPERTIES FIXTURES_SETUP hex_torus)
cm_add_cli_test(cli.hex.make_genus2 EXIT 0
  ARGS generate --genus 2 --resolution 30 -o "${hex_dir}/genus2.vtp"
  LABELS hex)
set_tests_properties(cli.hex.make_genus2 PROPERTIES FIXTURES_SETUP hex_genus2)

# The whole chain on a generated torus: the boundary is the quad mesh, no inverted hex.
cm_add_cli_test(cli.hex.torus EXIT 0 JSON
  ARGS hex "${hex_dir}/torus.vtp" --target-quads 1500 --json -o "${hex_dir}/torus_hex.vtu"
    --quads-out "${hex_dir}/torus_quads.vtp"
  JSON_EQUAL boundary_matches_input=true inverted=0 singular_edges.boundary_count=0
  STDOUT "\"hexes\": [1-9]" "\"min_scaled_jacobian\": 0\\.[5-9]" "\"meridian_edges\": [0-9]+" "\"tets\": [1-9]"
    "\"not_located\": 0"
    # the only singular edges: the O-grid block's corners swept, valence 3
    "\"interior\": \\{\n +\"3\": [1-9][0-9]*\n +\\}"
  LABELS hex)
set_tests_properties(cli.hex.torus PROPERTIES FIXTURES_REQUIRED hex_torus FIXTURES_SETUP hex_torus_mesh)
# The written hex mesh reads back and converts to Gmsh.
cm_add_cli_test(cli.hex.torus_to_msh EXIT 0
  ARGS convert "${hex_dir}/torus_hex.vtu" "${hex_dir}/torus_hex.msh"
  STDOUT "torus_hex\\.msh: [0-9]+ points, [0-9]+ cells"
  LABELS hex)
set_tests_properties(cli.hex.torus_to_msh PROPERTIES FIXTURES_REQUIRED hex_torus_mesh)
cm_add_cli_test(cli.hex.torus_text EXIT 0
  ARGS hex "${hex_dir}/torus.vtp" --target-quads 800
  STDOUT "hexes" "matches the quad mesh" "inverted 0"
  LABELS hex)
set_tests_properties(cli.hex.torus_text PROPERTIES FIXTURES_REQUIRED hex_torus)

# Bad input: genus 2, a surface file that is not closed, no input.
cm_add_cli_test(cli.hex.genus2 EXIT 2
  ARGS hex "${hex_dir}/genus2.vtp"
  STDERR "genus 2" "balls \\(genus 0, cube-map quads\\) and solid tori \\(genus 1, swept\\)"
  LABELS hex)
set_tests_properties(cli.hex.genus2 PROPERTIES FIXTURES_REQUIRED hex_genus2)
cm_add_cli_test(cli.hex.open_surface EXIT 2
  ARGS hex "${CMAKE_CURRENT_SOURCE_DIR}/Data/open_square.obj"
  STDERR "open_square.obj"
  LABELS hex)
cm_add_cli_test(cli.hex.no_input EXIT 2
  ARGS hex
  STDERR "expected one input surface"
  LABELS hex)

# The shared genus-1 meshes.
cm_add_cli_test(cli.hex.torus_gu EXIT 0 JSON
  ARGS hex "${CM_SHARED_DATA_DIR}/g1_torus_gu.obj" --target-quads 4000 --json
  JSON_EQUAL boundary_matches_input=true inverted=0
  STDOUT "\"mean_scaled_jacobian\": 0\\.[7-9]"
  REQUIRES "${CM_SHARED_DATA_DIR}/g1_torus_gu.obj"
  LABELS hex)
cm_add_cli_test(cli.hex.kitten EXIT 0 JSON
  ARGS hex "${CM_SHARED_DATA_DIR}/g1_kitten.obj" --target-quads 5000 --json
  JSON_EQUAL boundary_matches_input=true inverted=0
  STDOUT "\"mean_scaled_jacobian\": 0\\.[7-9]"
  REQUIRES "${CM_SHARED_DATA_DIR}/g1_kitten.obj"
  LABELS hex)

# Quad input is swept as it is: the sweepable quads written above give the same hex count; odd meridians are
# rejected with the hex-existence verdict; a self-intersecting torus has no meridians.
cm_add_cli_test(cli.hex.quads_input EXIT 0 JSON
  ARGS hex "${hex_dir}/torus_quads.vtp" --json
  JSON_EQUAL input_kind=quads boundary_matches_input=true inverted=0
  LABELS hex)
set_tests_properties(cli.hex.quads_input PROPERTIES FIXTURES_REQUIRED hex_torus_mesh)
cm_add_cli_test(cli.hex.odd_meridians EXIT 2
  ARGS hex "${CMAKE_CURRENT_SOURCE_DIR}/Data/odd_meridian_torus.obj"
  STDERR "7 edges, not a multiple of 4" "sweepable option" "no hex mesh has this boundary" "odd cycle of 7 edges"
  LABELS hex)
cm_add_cli_test(cli.hex.quads_with_size EXIT 2
  ARGS hex "${CMAKE_CURRENT_SOURCE_DIR}/Data/odd_meridian_torus.obj" --target-quads 100
  STDERR "already a quad mesh"
  LABELS hex)
cm_add_cli_test(cli.hex.no_solid EXIT 2
  ARGS hex "${CMAKE_CURRENT_SOURCE_DIR}/Data/lemniscate_tube.obj"
  STDERR "lemniscate_tube.obj"
  LABELS hex)

# The grid placement needs no tetrahedra; TetGen switches that would move the boundary are refused.
cm_add_cli_test(cli.hex.grid_placement EXIT 0 JSON
  ARGS hex "${hex_dir}/torus_quads.vtp" --placement grid --json
  JSON_EQUAL tets=0 boundary_matches_input=true inverted=0
  LABELS hex)
set_tests_properties(cli.hex.grid_placement PROPERTIES FIXTURES_REQUIRED hex_torus_mesh)
cm_add_cli_test(cli.hex.bad_tetgen_switches EXIT 2
  ARGS hex "${hex_dir}/torus_quads.vtp" --tetgen pq1.2
  STDERR "must contain p .* and Y"
  LABELS hex)
set_tests_properties(cli.hex.bad_tetgen_switches PROPERTIES FIXTURES_REQUIRED hex_torus_mesh)
cm_add_cli_test(cli.hex.bad_placement EXIT 2
  ARGS hex "${hex_dir}/torus_quads.vtp" --placement tets
  STDERR "--placement must be volumetric or grid"
  LABELS hex)
set_tests_properties(cli.hex.bad_placement PROPERTIES FIXTURES_REQUIRED hex_torus_mesh)

# Genus 0: the padded O-grid of the ball on the gated cube-map quads; boundary = the quads, no inverted hex.
cm_add_cli_test(cli.hex.genus_zero_sphere EXIT 0 JSON
  ARGS hex "${local}/icosphere_642.obj" --target-quads 600 --json -o "${hex_dir}/ball.vtu"
  JSON_EQUAL method=cube_map genus=0 hexes=1600 padding_hexes=600 boundary_quads=600 boundary_matches_input=true
    inverted=0 quads.valence_histogram.3=8 quads.folded_quads=0
  STDOUT "\"min_scaled_jacobian\": 0\\.[5-9]"
  LABELS hex)
cm_add_cli_test(cli.hex.genus_zero_ellipsoid_text EXIT 0
  ARGS hex "${local}/ellipsoid_321_642.obj" --target-quads 600
  STDOUT "ellipsoid_321_642\\.obj: 1380 hexes \\(580 padding\\), boundary 580 box-type quads, 0 inverted"
  LABELS hex)
cm_add_cli_test(cli.hex.genus_zero_quad_input EXIT 2
  ARGS hex "${local}/cube_quads.off"
  STDERR "is a genus-0 quad surface" "give the triangle surface"
  LABELS hex)
cm_add_cli_test(cli.hex.genus_zero_rings EXIT 2
  ARGS hex "${local}/icosphere_642.obj" --rings 2
  STDERR "--rings applies to the sweep of solid tori"
  LABELS hex)

# Solid tori at the default settings (issue 16): the quads are area-balanced (0.75) by default, so the hexes keep
# the volume of thin parts: within 2% of the enclosed volume (|error| < 0.02), mean scaled Jacobian >= 0.85.
foreach (model IN ITEMS g1_kitten g1_bob_small g1_torus_gu)
  cm_add_cli_test(cli.hex.shared.${model}_default_volume EXIT 0 JSON
    REQUIRES "${shared}/${model}.obj"
    ARGS hex "${shared}/${model}.obj" --json
    JSON_EQUAL inverted=0 boundary_matches_input=true
    STDOUT "\"volume_relative_error\": -?0\\.0[01][0-9]*(e-[0-9]+)?,\n" "\"mean_scaled_jacobian\": 0\\.(8[5-9]|9)"
    LABELS hex)
endforeach ()

# A scanned genus-0 model: spot at 4000 quads (its cube-map quads pass the gate) gets valid ball hexes since the
# global untangling (Documentation/GenusZero.md): exit 0, 0 inverted, boundary = the quads.
cm_add_cli_test(cli.hex.shared.g0_spot_ball EXIT 0 JSON
  REQUIRES "${shared}/g0_spot.obj"
  ARGS hex "${shared}/g0_spot.obj" --target-quads 4000 --json
  JSON_EQUAL method=cube_map inverted=0 boundary_matches_input=true quads.folded_quads=0
    global_untangling.inverted_after=0
  STDOUT "\"inverted_before\": [1-9]"
  LABELS hex)
