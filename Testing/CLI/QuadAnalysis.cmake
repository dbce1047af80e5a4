# --- cmesh analyze (vtkQuadMeshAnalysis, DESIGN.md §4.9) ------------------------------------------------------
cm_add_cli_test(cli.analyze.cube_json EXIT 0 JSON
  ARGS analyze "${local}/cube_quads.off" --json
  JSON_EQUAL command=analyze valence_histogram.3=8 gauss_bonnet_residual=0 colorable=false bipartite=true
    euler_characteristic=2 boundary_formula=[] abel_jacobi_residual=null
  STDOUT "\"abel_jacobi_status\": \"genus 0\""
  LABELS analysis)
cm_add_cli_test(cli.analyze.cube_text EXIT 0
  ARGS analyze "${local}/cube_quads.off"
  STDOUT "valences 3:8\n" "gauss-bonnet residual 0\n" "colorable no, bipartite yes\n"
    "abel-jacobi residual n/a \\(genus 0\\)"
  LABELS analysis)
cm_add_cli_test(cli.analyze.l_shape EXIT 0 JSON
  ARGS analyze "${local}/l_shape_quads.obj" --json
  JSON_EQUAL valence_histogram.2=5 valence_histogram.3=10 valence_histogram.4=6 gauss_bonnet_residual=0
    boundary_formula.0.euler_characteristic=1 boundary_formula.0.predicted=0 boundary_formula.0.found=0
    boundary_formula.0.corners=6 boundary_formula.0.holds=true abel_jacobi_residual=null
  LABELS analysis)
cm_add_cli_test(cli.analyze.triangle EXIT 0 JSON
  ARGS analyze "${local}/triangle_3_quads.obj" --json
  JSON_EQUAL valence_histogram.3=4 boundary_formula.0.predicted=-1 boundary_formula.0.found=-1
    boundary_formula.0.holds=true colorable=false
  LABELS analysis)
cm_add_cli_test(cli.analyze.triangles_rejected EXIT 2
  ARGS analyze "${local}/tetra.m" --json
  STDERR "4 faces are not quads" STDOUT_NOT "."
  LABELS analysis)
cm_add_cli_test(cli.analyze.missing_file EXIT 2
  ARGS analyze "${local}/does_not_exist.off"
  STDERR "does_not_exist\\.off" STDOUT_NOT "."
  LABELS analysis)
cm_add_cli_test(cli.analyze.no_input EXIT 2
  ARGS analyze
  STDERR "missing the input file"
  LABELS analysis)
cm_add_cli_test(cli.analyze.help EXIT 0
  ARGS analyze --help
  STDOUT "^usage: cmesh analyze QUADS \\[--json\\]"
  LABELS analysis)
cm_add_cli_test(cli.analyze.shared.bamboo_genus8 EXIT 0 JSON
  REQUIRES "${shared}/bad_bamboo_pen_quads.obj"
  ARGS analyze "${shared}/bad_bamboo_pen_quads.obj" --json
  STDOUT "\"abel_jacobi_residual\": [0-9]"
  JSON_EQUAL genus=8 gauss_bonnet_residual=0 boundary_formula=[]
  LABELS analysis)
# The closed genus-2 quad mesh of the pipeline (cmesh quad, ~3000 quads), then its analysis.
if (EXISTS "${shared}/g2_eight_gu.obj")
  set(analysis_dir "${CMAKE_CURRENT_BINARY_DIR}/analysis")
  file(MAKE_DIRECTORY "${analysis_dir}")
  cm_add_cli_test(cli.analyze.make_eight_quads EXIT 0
    ARGS quad "${shared}/g2_eight_gu.obj" --target-quads 3000 --no-hausdorff -o "${analysis_dir}/eight_quads.vtp"
    LABELS analysis)
  set_tests_properties(cli.analyze.make_eight_quads PROPERTIES FIXTURES_SETUP eight_quads)
  cm_add_cli_test(cli.analyze.eight_quads EXIT 0 JSON
    ARGS analyze "${analysis_dir}/eight_quads.vtp" --json
    STDOUT "\"abel_jacobi_residual\": [0-9]"
    JSON_EQUAL genus=2 gauss_bonnet_residual=0 valence_histogram.8=2 boundary_formula=[]
    LABELS analysis)
  set_tests_properties(cli.analyze.eight_quads PROPERTIES FIXTURES_REQUIRED eight_quads)
endif ()
