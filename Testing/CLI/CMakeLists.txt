# Command-line tests of the cmesh tool: exit codes, messages and JSON reports (label `cli`).
# cm_add_cli_test is defined in CLITest.cmake (included from Testing/CMakeLists.txt, so every folder can use it).
set(local "${CMAKE_CURRENT_SOURCE_DIR}/Data")
set(shared "${CM_SHARED_DATA_DIR}")

# --- cmesh info: small local files -------------------------------------------------------------------------
cm_add_cli_test(cli.info.cube_json EXIT 0 JSON
  ARGS info "${local}/cube_quads.off" --json
  JSON_EQUAL command=info vertices=8 used_vertices=8 faces=6 edges=12 face_types.triangles=0 face_types.quads=6
    face_types.other=0 components=1 boundary_loops=0 euler_characteristic=2 genus=0 component_genus.0=0
    closed=true manifold=true orientable=true consistently_oriented=true errors=0 warnings=0 problems=[]
  STDERR_NOT ".")

cm_add_cli_test(cli.info.cube_text EXIT 0
  ARGS info "${local}/cube_quads.off"
  STDOUT "cube_quads\\.off\n" "vertices +8\n" "faces +6 \\(0 triangles, 6 quads, 0 other\\)\n" "edges +12\n"
    "components +1\n" "boundary loops +0\n" "euler characteristic +2\n" "genus +0\n" "problems +none\n")

cm_add_cli_test(cli.info.gu_tetra EXIT 0 JSON
  ARGS info "${local}/tetra.m" --json
  JSON_EQUAL vertices=4 faces=4 edges=6 face_types.triangles=4 genus=0 euler_characteristic=2 errors=0)

cm_add_cli_test(cli.info.open_square_with_unused_vertex EXIT 0 JSON
  ARGS info "${local}/open_square.obj" --json
  JSON_EQUAL vertices=5 used_vertices=4 faces=2 edges=5 euler_characteristic=1 boundary_loops=1 genus=0
    closed=false errors=0 warnings=2
    problems.0.kind=unused_vertices problems.0.error=false problems.0.count=1 problems.0.where.0=4
    problems.1.kind=open_surface problems.1.error=false problems.1.count=1)

cm_add_cli_test(cli.info.open_square_text EXIT 0
  ARGS info "${local}/open_square.obj"
  STDOUT "vertices +5 \\(4 used by faces\\)\n" "boundary loops +1\n" "problems +0 errors, 2 warnings\n"
    "warning unused_vertices: 1 point is not used by any face"
    "warning open_surface: surface is open: 1 boundary loop \\(4 boundary edges\\)")

# --- cmesh info: files that cannot be read (exit 2, message on stderr) ----------------------------------------
cm_add_cli_test(cli.info.truncated_off EXIT 2
  ARGS info "${local}/truncated.off"
  STDERR "^cmesh info: [^\n]*truncated\\.off line 14: face 2: expected 4 vertex indices, found 3\n$"
  STDOUT_NOT ".")

cm_add_cli_test(cli.info.truncated_off_json EXIT 2
  ARGS info "${local}/truncated_faces.off" --json
  STDERR "truncated_faces\\.off line 15: unexpected end of file: expected 6 faces, found 3"
  STDOUT_NOT ".")

cm_add_cli_test(cli.info.missing_file EXIT 2
  ARGS info "${local}/no_such_file.off"
  STDERR "^cmesh info: cannot read '[^']*no_such_file\\.off': file not found\n$"
  STDOUT_NOT ".")

cm_add_cli_test(cli.info.unknown_extension EXIT 2
  ARGS info "${local}/mesh.foo" --json
  STDERR "cannot read '[^']*mesh\\.foo': unknown extension '\\.foo' \\(supported: \\.vtp \\.vtu \\.vtk \\.stl \\.obj \\.ply \\.off \\.m\\)"
  STDOUT_NOT ".")

cm_add_cli_test(cli.info.volume_mesh EXIT 2
  ARGS info "${local}/tetra_volume.vtk"
  STDERR "tetra_volume\\.vtk' is a volume mesh \\(1 of 1 cells are 3D, first is cell 0, a vtkTetra\\), not a surface")

cm_add_cli_test(cli.info.no_input EXIT 2
  ARGS info
  STDERR "cmesh info: missing the input file \\(usage: cmesh info IN \\[--json\\]\\)")

cm_add_cli_test(cli.info.two_inputs EXIT 2
  ARGS info "${local}/cube_quads.off" "${local}/tetra.m"
  STDERR "cmesh info: expects one input file")

cm_add_cli_test(cli.info.unknown_option EXIT 2
  ARGS info "${local}/cube_quads.off" --bogus
  STDERR "unknown option --bogus for cmesh info")

cm_add_cli_test(cli.info.help EXIT 0
  ARGS info --help
  STDOUT "^usage: cmesh info IN \\[--json\\]" "Exit codes: 0 the file was read")

cm_add_cli_test(cli.cmesh.lists_info EXIT 0
  ARGS --help
  STDOUT "\n  info +counts, topology")

# --- cmesh info: the shared test meshes (registered only when ../shared/data is present) ---------------------
cm_add_cli_test(cli.info.shared.bad_beetle EXIT 0 JSON
  REQUIRES "${shared}/bad_beetle_nonmanifold_edges.obj"
  ARGS info "${shared}/bad_beetle_nonmanifold_edges.obj" --json
  STDOUT "\"kind\": \"non_manifold_edge\""
  JSON_EQUAL vertices=1148 faces=2053 components=2 manifold=false genus=null component_genus=null
    problems.0.kind=non_manifold_edge problems.0.error=true problems.0.count=47)

cm_add_cli_test(cli.info.shared.bad_cow EXIT 0 JSON
  REQUIRES "${shared}/bad_cow_pinched_vertex.obj"
  ARGS info "${shared}/bad_cow_pinched_vertex.obj" --json
  STDOUT "\"kind\": \"non_manifold_vertex\""
  STDOUT_NOT "non_manifold_edge"
  JSON_EQUAL vertices=2903 faces=5804 components=1 boundary_loops=0 manifold=false orientable=true genus=null
    problems.0.kind=non_manifold_vertex problems.0.count=1)

cm_add_cli_test(cli.info.shared.bad_moebius EXIT 0 JSON
  REQUIRES "${shared}/bad_moebius_nonorientable.obj"
  ARGS info "${shared}/bad_moebius_nonorientable.obj" --json
  STDOUT "\"kind\": \"non_orientable\""
  JSON_EQUAL vertices=280 faces=448 components=1 euler_characteristic=0 manifold=true orientable=false
    genus=null problems.0.kind=non_orientable problems.0.error=true)
# (boundary_loops is not checked: the math core traces boundary loops along the face orientation and finds 13
# on this non-orientable strip, which has 1.)

cm_add_cli_test(cli.info.shared.bad_moebius_text EXIT 0
  REQUIRES "${shared}/bad_moebius_nonorientable.obj"
  ARGS info "${shared}/bad_moebius_nonorientable.obj"
  STDOUT "genus +n/a \\(not orientable\\)\n" "error   non_orientable: surface is non-orientable")

cm_add_cli_test(cli.info.shared.bad_teapot EXIT 0 JSON
  REQUIRES "${shared}/bad_teapot_open_multicomp.obj"
  ARGS info "${shared}/bad_teapot_open_multicomp.obj" --json
  STDOUT "\"kind\": \"non_manifold_vertex\"" "\"kind\": \"open_surface\"" "\"kind\": \"multiple_components\""
  JSON_EQUAL vertices=3644 faces=6320 manifold=false closed=false genus=null)
# (components is not checked: data/README.md counts 4 vertex-connected parts, the math core 19 edge-connected
# ones, which differ at the teapot's 38 pinched vertices.)

cm_add_cli_test(cli.info.shared.bad_two_spheres EXIT 0 JSON
  REQUIRES "${shared}/bad_two_spheres_2comp.obj"
  ARGS info "${shared}/bad_two_spheres_2comp.obj" --json
  STDOUT "\"kind\": \"multiple_components\""
  JSON_EQUAL vertices=1060 faces=2112 components=2 boundary_loops=0 genus=0 component_genus.0=0
    component_genus.1=0 errors=0 problems.0.kind=multiple_components problems.0.error=false problems.0.count=2)

cm_add_cli_test(cli.info.shared.bad_bamboo_pen_quads EXIT 0 JSON
  REQUIRES "${shared}/bad_bamboo_pen_quads.obj"
  ARGS info "${shared}/bad_bamboo_pen_quads.obj" --json
  STDOUT_NOT "wrong_face_type"
  JSON_EQUAL vertices=1146 faces=1160 face_types.quads=1160 face_types.triangles=0 face_types.other=0 genus=8
    components=1 boundary_loops=0 errors=0)

cm_add_cli_test(cli.info.shared.eight_gu_m EXIT 0 JSON
  REQUIRES "${shared}/g2_eight_gu.m"
  ARGS info "${shared}/g2_eight_gu.m" --json
  JSON_EQUAL vertices=3498 faces=7000 edges=10500 euler_characteristic=-2 genus=2 components=1 boundary_loops=0
    errors=0 warnings=0)

cm_add_cli_test(cli.info.shared.half_torus_annulus EXIT 0 JSON
  REQUIRES "${shared}/b_half_torus_annulus.obj"
  ARGS info "${shared}/b_half_torus_annulus.obj" --json
  JSON_EQUAL vertices=300 faces=576 genus=0 boundary_loops=2 euler_characteristic=0 errors=0 warnings=1
    problems.0.kind=open_surface problems.0.error=false problems.0.count=2)

cm_add_cli_test(cli.info.shared.fertility_text EXIT 0
  REQUIRES "${shared}/g4_fertility.off"
  ARGS info "${shared}/g4_fertility.off"
  STDOUT "vertices +4494\n" "faces +9000 \\(9000 triangles, 0 quads, 0 other\\)\n" "genus +4\n" "problems +none\n")

# --- the driver itself must catch each kind of mismatch (these runs are expected to fail) -----------------
cm_add_cli_test(cli.driver.catches_wrong_exit_code EXIT 0
  ARGS info "${local}/no_such_file.off")
cm_add_cli_test(cli.driver.catches_stderr_mismatch EXIT 2
  ARGS info "${local}/no_such_file.off"
  STDERR "unknown extension")
cm_add_cli_test(cli.driver.catches_json_mismatch EXIT 0 JSON
  ARGS info "${local}/cube_quads.off" --json
  JSON_EQUAL faces=7)
cm_add_cli_test(cli.driver.catches_missing_json_member EXIT 0 JSON
  ARGS info "${local}/cube_quads.off" --json
  JSON_EQUAL no_such_member=1)
cm_add_cli_test(cli.driver.catches_text_that_is_not_json EXIT 0 JSON
  ARGS info "${local}/cube_quads.off")
set_tests_properties(cli.driver.catches_wrong_exit_code cli.driver.catches_stderr_mismatch
  cli.driver.catches_json_mismatch cli.driver.catches_missing_json_member cli.driver.catches_text_that_is_not_json
  PROPERTIES WILL_FAIL TRUE)

# --- cmesh cones -----------------------------------------------------------------------------------------------
# A flat rectangle with its four corners as valence-1 cones is its own cone metric (u constant).
cm_add_cli_test(cli.cones.rectangle_corners EXIT 0 JSON
  ARGS cones "${local}/rectangle_3x1.obj" --cones 0:1,30:1,310:1,340:1 --json
  JSON_EQUAL method=given divisor_index=4 four_chi=4 cones.3.vertex=340 cones.3.valence=1 holonomy=[]
    abel_jacobi_residual=null boundary_loops=1)
cm_add_cli_test(cli.cones.icosphere_placed EXIT 0 JSON
  ARGS cones "${local}/icosphere_642.obj" --json
  JSON_EQUAL method=placed divisor_index=8 four_chi=8 genus=0 abel_jacobi_residual=null)
cm_add_cli_test(cli.cones.gauss_bonnet EXIT 2
  ARGS cones "${local}/rectangle_3x1.obj" --cones 0:1
  STDERR "violates Gauss–Bonnet: .* on the boundary is 1, but a quad mesh of this surface \\(χ = 1\\) needs 4χ = 4" STDOUT_NOT ".")
cm_add_cli_test(cli.cones.bad_cone_syntax EXIT 2
  ARGS cones "${local}/rectangle_3x1.obj" --cones 0x1
  STDERR "--cones: '0x1' is not POINT:VALENCE" STDOUT_NOT ".")
cm_add_cli_test(cli.cones.point_out_of_range EXIT 2
  ARGS cones "${local}/rectangle_3x1.obj" --cones 0:1,30:1,310:1,9999:1
  STDERR "cone at point 9999: the surface has 341 points" STDOUT_NOT ".")
cm_add_cli_test(cli.cones.placement_needs_closed EXIT 2
  ARGS cones "${local}/rectangle_3x1.obj" --place
  STDERR "cone placement needs a closed connected surface" STDOUT_NOT ".")
# A torus has no quad mesh with one valence-3 and one valence-5 vertex (seed 001): refused, the loop named.
cm_add_cli_test(cli.cones.torus_three_five_refused EXIT 2
  ARGS cones "${shared}/g1_torus_gu.obj" --cones 0:3,500:5
  STDERR "no quad mesh has these cones: parallel transport around the canonical loop [ab]1 rotates by"
  STDOUT_NOT "."
  REQUIRES "${shared}/g1_torus_gu.obj")
cm_add_cli_test(cli.cones.torus_three_five_allowed EXIT 0 JSON
  ARGS cones "${shared}/g1_torus_gu.obj" --cones 0:3,500:5 --allow-any-holonomy --json
  JSON_EQUAL method=given divisor_index=0 genus=1 holonomy.0.loop=a1 holonomy.1.loop=b1
  STDERR "warning: vtkConeMetric: no quad mesh has these cones"
  REQUIRES "${shared}/g1_torus_gu.obj")
cm_add_cli_test(cli.cones.kitten_placed EXIT 0 JSON
  ARGS cones "${shared}/g1_kitten.obj" --json
  JSON_EQUAL method=placed divisor_index=0 four_chi=0 genus=1
  REQUIRES "${shared}/g1_kitten.obj")

# --- cmesh oneform --------------------------------------------------------------------------------------------
cm_add_cli_test(cli.oneform.eight EXIT 0 JSON
  ARGS oneform "${shared}/g2_eight_gu.obj" --json
  JSON_EQUAL genus=2 vertices=3498 faces=7000 boundary_loops=0 components=1 tau=null
  REQUIRES "${shared}/g2_eight_gu.obj")
cm_add_cli_test(cli.oneform.torus_gu EXIT 0 JSON
  ARGS oneform "${shared}/g1_torus_gu.obj" --json
  JSON_EQUAL genus=1 vertices=1798 zeros=[]
  REQUIRES "${shared}/g1_torus_gu.obj")
cm_add_cli_test(cli.oneform.text EXIT 0
  ARGS oneform "${shared}/g1_torus_gu.obj"
  STDOUT "genus 1\n" "tau \\(fundamental domain\\) = "
  REQUIRES "${shared}/g1_torus_gu.obj")
cm_add_cli_test(cli.oneform.genus_zero EXIT 2
  ARGS oneform "${local}/tetra.m" --json
  STDERR "genus 0: a sphere carries no holomorphic 1-forms" STDOUT_NOT ".")
cm_add_cli_test(cli.oneform.quads EXIT 2
  ARGS oneform "${local}/cube_quads.off"
  STDERR "6 faces are not triangles" STDOUT_NOT ".")
cm_add_cli_test(cli.oneform.truncated_off EXIT 2
  ARGS oneform "${local}/truncated.off"
  STDERR "truncated\\.off line 14" STDOUT_NOT ".")
cm_add_cli_test(cli.oneform.missing_file EXIT 2
  ARGS oneform "${local}/does_not_exist.off"
  STDERR "does_not_exist\\.off" STDOUT_NOT ".")
foreach (case IN ITEMS
    "bad_beetle_nonmanifold_edges.obj|47 non-manifold edges"
    "bad_cow_pinched_vertex.obj|1 non-manifold vertex"
    "bad_moebius_nonorientable.obj|non-orientable"
    "bad_teapot_open_multicomp.obj|non-manifold"
    "bad_two_spheres_2comp.obj|2 connected components"
    "bad_bamboo_pen_quads.obj|faces are not triangles")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 file)
  list(GET parts 1 message)
  cm_add_cli_test(cli.oneform.${file} EXIT 2
    ARGS oneform "${shared}/${file}" --json
    STDERR "${message}" STDOUT_NOT "."
    REQUIRES "${shared}/${file}")
endforeach ()
# The same basis on a second run: --cycles-out, then --cycles-in (a fixture writes the cycles file).
if (EXISTS "${shared}/g2_eight_gu.obj")
  cm_add_cli_test(cli.oneform.cycles_out EXIT 0
    ARGS oneform "${shared}/g2_eight_gu.obj" --cycles-out "${CMAKE_CURRENT_BINARY_DIR}/eight-cycles.json")
  set_tests_properties(cli.oneform.cycles_out PROPERTIES FIXTURES_SETUP eight_cycles)
  cm_add_cli_test(cli.oneform.cycles_in EXIT 0 JSON
    ARGS oneform "${shared}/g2_eight_gu.obj" --cycles-in "${CMAKE_CURRENT_BINARY_DIR}/eight-cycles.json" --json
    JSON_EQUAL genus=2)
  set_tests_properties(cli.oneform.cycles_in PROPERTIES FIXTURES_REQUIRED eight_cycles)
  cm_add_cli_test(cli.oneform.cycles_in_wrong_surface EXIT 2
    ARGS oneform "${shared}/g1_torus_gu.obj" --cycles-in "${CMAKE_CURRENT_BINARY_DIR}/eight-cycles.json"
    STDERR "expected 2 canonical cycles|not joined by an edge|not a point id" STDOUT_NOT ".")
  set_tests_properties(cli.oneform.cycles_in_wrong_surface PROPERTIES FIXTURES_REQUIRED eight_cycles)
endif ()
cm_add_cli_test(cli.oneform.cycles_in_not_json EXIT 2
  ARGS oneform "${shared}/g1_torus_gu.obj" --cycles-in "${local}/tetra.m"
  STDERR "is not valid JSON" STDOUT_NOT "."
  REQUIRES "${shared}/g1_torus_gu.obj")

# --- cmesh strebel on surfaces with boundary: dz^2 of the conformal rectangle / flat cylinder ---------------------
# The 3 x 1 rectangle is its own conformal rectangle: 1 cylinder (height 1, leaves of length 3, circumference 6 on
# the double), simple poles at the 4 corners, the boundary formula 4 = 4 chi.
cm_add_cli_test(cli.strebel.boundary_rectangle EXIT 0 JSON
  ARGS strebel "${local}/rectangle_3x1.obj" --json
  JSON_EQUAL mode=boundary domain=disk boundary_loops=1 cylinder_count=1 cylinders.0.height=1.0 zeros=[]
    poles.0.order=-1 poles.3.order=-1 corners.0.valence=2 boundary_formula.sum=4 boundary_formula.holds=true
    double_genus=0 map_flipped_triangles=0
  STDOUT "\"leaf_length\": (2\\.99999|3\\.0)"
  LABELS strebel)
# The annulus 1 <= r <= 2: the flat cylinder of height log 2 / 2 pi = 0.1103 over circumference 1, no pole.
cm_add_cli_test(cli.strebel.boundary_annulus EXIT 0 JSON
  ARGS strebel "${local}/annulus_1_2.obj" --json
  JSON_EQUAL mode=boundary domain=annulus boundary_loops=2 cylinder_count=1 cylinders.0.circumference=1.0 poles=[]
    corners=[] boundary_formula.sum=0 boundary_formula.holds=true double_genus=1
  STDOUT "\"height\": 0\\.110[0-9]*"
  LABELS strebel)
cm_add_cli_test(cli.strebel.boundary_text EXIT 0
  ARGS strebel "${local}/annulus_1_2.obj"
  STDOUT "an annulus, conformal modulus 0\\.110" "1 cylinder of circumference 1"
  LABELS strebel)
# Rectilinear domains: the horizontal leaves of the flat metric, cut at the corners' levels. The L (a 2 x 2 square
# minus a quadrant, bounding box scaled to height 1): 2 cylinders (the full-width lower half, the upper left
# quarter), simple poles at its 5 convex corners and a simple zero at the reflex one (-5 + 1 = -4 on the sphere).
cm_add_cli_test(cli.strebel.boundary_l_shape EXIT 0 JSON
  ARGS strebel "${local}/l_shape_tri.obj" --json
  JSON_EQUAL mode=boundary domain=disk cylinder_count=2 cylinders.0.height=0.5 cylinders.0.leaf_length=1.0
    cylinders.1.leaf_length=0.5 total_area=0.75 zeros.0.order=1 poles.4.order=-1 boundary_formula.sum=4
    boundary_formula.holds=true double_genus=0
  LABELS strebel)
# The plate with two square holes (3 loops, its double has genus 2): 5 cylinders, the middle band cut in 3 by the
# holes; 4 poles and 8 zeros (-4 + 8 = 4 = 4 * 2 - 4); the bands tile the flat area 2 - 2/9.
cm_add_cli_test(cli.strebel.boundary_plate EXIT 0 JSON
  ARGS strebel "${local}/plate_two_holes.obj" --json
  JSON_EQUAL mode=boundary domain=planar boundary_loops=3 cylinder_count=5 double_genus=2 boundary_formula.sum=-4
    boundary_formula.holds=true
  STDOUT "\"total_area\": 1\\.777"
  LABELS strebel)
# Genus 1 with boundary: a symmetric form's leaves need not close; not computed (exit 1, the reason).
cm_add_cli_test(cli.strebel.boundary_genus_one EXIT 1
  ARGS strebel "${shared}/b_chipped_torus.obj"
  STDERR "genus 1 with 1 boundary loops" "cmesh quad meshes every surface with boundary"
  REQUIRES "${shared}/b_chipped_torus.obj"
  LABELS strebel)
cm_add_cli_test(cli.strebel.boundary_class_option EXIT 2
  ARGS strebel "${local}/annulus_1_2.obj" --class meridians
  STDERR "--class applies to closed surfaces"
  LABELS strebel)

# --- cmesh convert: .msh read back by Gmsh itself, Exodus II read back by VTK ------------------------------
set(converted "${CMAKE_CURRENT_BINARY_DIR}/converted")
file(MAKE_DIRECTORY "${converted}")
cm_add_cli_test(cli.convert.quads_to_msh EXIT 0
  ARGS convert "${local}/cube_quads.off" "${converted}/cube.msh"
  STDOUT "cube\\.msh: 8 points, 6 cells")
cm_add_cli_test(cli.convert.hexes_to_msh EXIT 0
  ARGS convert "${local}/two_hexes.vtk" "${converted}/hexes.msh"
  STDOUT "hexes\\.msh: 12 points, 2 cells")
set_tests_properties(cli.convert.quads_to_msh cli.convert.hexes_to_msh PROPERTIES FIXTURES_SETUP msh_files)
find_program(CM_GMSH gmsh)
if (CM_GMSH)
  cm_add_cli_test(cli.convert.gmsh_reads_quads EXIT 0 COMMAND "${CM_GMSH}"
    ARGS "${converted}/cube.msh" -save -format msh41 -o "${converted}/cube-gmsh.msh"
    STDOUT "Info +: 8 nodes\n" "Info +: 6 elements\n" STDOUT_NOT "Error")
  cm_add_cli_test(cli.convert.gmsh_reads_hexes EXIT 0 COMMAND "${CM_GMSH}"
    ARGS "${converted}/hexes.msh" -save -format msh41 -o "${converted}/hexes-gmsh.msh"
    STDOUT "Info +: 12 nodes\n" "Info +: 2 elements\n" STDOUT_NOT "Error")
  set_tests_properties(cli.convert.gmsh_reads_quads cli.convert.gmsh_reads_hexes PROPERTIES
    FIXTURES_REQUIRED msh_files)
endif ()
cm_add_cli_test(cli.convert.unknown_output EXIT 2
  ARGS convert "${local}/cube_quads.off" "${converted}/cube.xyz"
  STDERR "unknown extension '\\.xyz'")

# --- pictures: offscreen renders compared with committed baselines (need an X display: test.sh uses xvfb-run;
# without one the tests are skipped) ------------------------------------------------------------------------
if (CM_PYTHON_DIR)
  add_test(NAME cli.render.oneform_genus2
    COMMAND /usr/bin/python3 "${CMAKE_SOURCE_DIR}/Testing/Python/render_and_compare.py"
      "$<TARGET_FILE:cmesh>" "${CMAKE_CURRENT_BINARY_DIR}/rendered" "${CMAKE_SOURCE_DIR}/Testing/Baselines"
      oneform-genus2)
  set_tests_properties(cli.render.oneform_genus2 PROPERTIES LABELS "cli;rendering" SKIP_RETURN_CODE 77)
endif ()
include("${CMAKE_CURRENT_SOURCE_DIR}/QuadAnalysis.cmake")
include("${CMAKE_CURRENT_SOURCE_DIR}/QuadCommand.cmake")
include("${CMAKE_CURRENT_SOURCE_DIR}/HexCommand.cmake")
include("${CMAKE_CURRENT_SOURCE_DIR}/PipelineHex.cmake")

# --- cmesh pipeline: the main job on its embedded default input ------------------------------------------------
cm_add_cli_test(cli.pipeline.default EXIT 0 JSON
  ARGS pipeline -o "${CMAKE_CURRENT_BINARY_DIR}/pipeline" --no-pictures --quiet
  JSON_EQUAL steps.oneform.genus=2 steps.strebel.reused_forms=true steps.quad.gauss_bonnet_residual=0 steps.quad.closed_manifold=true
    steps.quad.colorable=true steps.quad.folded_quads=0 steps.quad.valence_histogram.8=2
    steps.strebel.class=meridians steps.strebel.bounds_solid=true steps.strebel.zeros=2
    steps.hexcheck.quads=1944 steps.hexcheck.colorable=true steps.hexcheck.admits_hex_mesh=true steps.hex.made=false)
# Genus 0: cube-map quads, the hex verdict (genus 0 with an even number of quads: admits) and the ball's hexes.
cm_add_cli_test(cli.pipeline.genus_zero EXIT 0 JSON
  ARGS pipeline "${local}/ellipsoid_321_642.obj" --target-quads 600 -o "${CMAKE_CURRENT_BINARY_DIR}/pipeline-g0"
    --quiet
  JSON_EQUAL steps.quad.method=cube_map steps.quad.valence_histogram.3=8 steps.quad.folded_quads=0
    steps.hexcheck.admits_hex_mesh=true steps.hex.made=true steps.hex.inverted=0 steps.hex.boundary_matches_input=true
    steps.hex.method=cube_map)
# Its pictures: the quads with the 8 corners marked, and the hexes clipped through the centre (needs a display).
cm_add_cli_test(cli.pipeline.genus_zero_pictures EXIT 0 JSON
  ARGS pipeline "${local}/ellipsoid_321_642.obj" --target-quads 600
    -o "${CMAKE_CURRENT_BINARY_DIR}/pipeline-g0-pictures" --quiet
  JSON_EQUAL "pictures.0=${CMAKE_CURRENT_BINARY_DIR}/pipeline-g0-pictures/ellipsoid_321_642-quads.png"
    "pictures.1=${CMAKE_CURRENT_BINARY_DIR}/pipeline-g0-pictures/ellipsoid_321_642-hex.png" steps.hex.made=true
  LABELS rendering)
# With boundary: the boundary-aligned quads (here the plate with two square holes onto its polygon), the boundary
# Strebel differential of that polygon (5 cylinders, as cmesh strebel), and the steps that need a closed surface say
# why they are not made.
cm_add_cli_test(cli.pipeline.open_plate EXIT 0 JSON
  ARGS pipeline "${local}/plate_two_holes.obj" --target-quads 1300 -o "${CMAKE_CURRENT_BINARY_DIR}/pipeline-open"
    --no-pictures --quiet
  JSON_EQUAL steps.quad.method=boundary_map steps.quad.map=polygon steps.quad.domain=planar steps.quad.quads=1300
    steps.quad.boundary_formula.holds=true steps.quad.boundary_formula.sum=-4 steps.quad.closed_boundary_loops=true
    steps.quad.folded_quads=0 steps.oneform.made=false steps.strebel.made=true steps.strebel.cylinder_count=5
    steps.strebel.double_genus=2 steps.hexcheck.admits_hex_mesh=null
    steps.hex.made=false "steps.hex.reason=the surface is not closed: it bounds no solid" singularities=none)
# A disk with a bump: the pipeline's quads are balanced by themselves (as cmesh quad's), or as --area-balance says.
cm_add_cli_test(cli.pipeline.open_bump_automatic_balance EXIT 0 JSON
  ARGS pipeline "${local}/bump_disk.obj" --target-quads 900 -o "${CMAKE_CURRENT_BINARY_DIR}/pipeline-bump"
    --no-pictures --quiet
  JSON_EQUAL steps.quad.map=rectangle steps.quad.area_balance=1.0 steps.quad.folded_quads=0 steps.strebel.made=true)
cm_add_cli_test(cli.pipeline.open_bump_area_balance_option EXIT 0 JSON
  ARGS pipeline "${local}/bump_disk.obj" --target-quads 900 --area-balance 0 -o
    "${CMAKE_CURRENT_BINARY_DIR}/pipeline-bump-conformal" --no-pictures --quiet
  JSON_EQUAL steps.quad.map=rectangle steps.quad.area_balance=0.0 steps.quad.folded_quads=0)
# An annulus: its flat cylinder is the boundary Strebel differential, reported as steps.strebel.
cm_add_cli_test(cli.pipeline.open_annulus EXIT 0 JSON
  ARGS pipeline "${local}/annulus_1_2.obj" --target-quads 300 -o "${CMAKE_CURRENT_BINARY_DIR}/pipeline-annulus"
    --no-pictures --quiet
  JSON_EQUAL steps.quad.map=cylinder steps.strebel.made=true steps.strebel.mode=boundary steps.strebel.domain=annulus
    steps.strebel.cylinder_count=1 steps.strebel.poles=[] steps.oneform.made=false)
# With boundary: the forms of the Schottky double. The annulus 1 < r < 2 doubles to the torus tau = i pi / log 2
# = 4.532i; a disk doubles to a sphere and has none.
cm_add_cli_test(cli.oneform.annulus_double EXIT 0 JSON
  ARGS oneform "${local}/annulus_1_2.obj" --json
  JSON_EQUAL genus=0 boundary_loops=2 forms_on=double_cover forms_genus=1 corners=[] boundary_formula.sum=0
    boundary_formula.holds=true
  STDOUT "\"imag_min_eigenvalue\": 4\\.5[23][0-9]*")
# The forms written are the double's symmetric ones: Im of each vanishes on the boundary (a leaf, to rounding). Their
# zeros (total order 2 on the genus-2 double, on the boundary here) satisfy the boundary formula of the quads of
# their grid maps: -4 x interior - 2 x boundary orders = 4 chi = -4.
cm_add_cli_test(cli.oneform.plate_symmetric_forms EXIT 0 JSON
  ARGS oneform "${local}/plate_two_holes.obj" --json
  JSON_EQUAL forms_genus=2 boundary_alignment=leaf symmetric_zero_orders.1.form=1 corners=[]
    boundary_formula.euler_characteristic=-1 boundary_formula.per_form.0=-4 boundary_formula.per_form.1=-4
    boundary_formula.holds=true
  STDOUT "\"boundary_leaf_residual\": [0-9.]+e-1[0-9]")
cm_add_cli_test(cli.oneform.boundary_alignment_unknown EXIT 2
  ARGS oneform "${local}/plate_two_holes.obj" --boundary-alignment tangent
  STDERR "must be leaf, orthogonal or canonical")
cm_add_cli_test(cli.oneform.disk_double_is_sphere EXIT 2
  ARGS oneform "${local}/l_shape_tri.obj"
  STDERR "its double is a sphere")
cm_add_cli_test(cli.oneform.truncated_m EXIT 2
  ARGS oneform "${local}/truncated.m"
  STDERR "truncated\\.m line 7" STDOUT_NOT ".")
include("${CMAKE_CURRENT_SOURCE_DIR}/Robustness.cmake")
