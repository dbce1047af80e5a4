# --- cmesh quad: vtkStrebelDifferential (the class) → vtkQuadFromFoliation on its output --------------------------
set(quad_dir "${CMAKE_CURRENT_BINARY_DIR}/quad")
file(MAKE_DIRECTORY "${quad_dir}")
cm_add_cli_test(cli.quad.make_torus EXIT 0
  ARGS generate --genus 1 --resolution 30 -o "${quad_dir}/torus.vtp"
  LABELS quad)
set_tests_properties(cli.quad.make_torus PROPERTIES FIXTURES_SETUP quad_torus)

# Genus 1: no singular vertex, every invariant; the class comes from the solid the torus bounds.
cm_add_cli_test(cli.quad.torus_meridians EXIT 0 JSON
  ARGS quad "${quad_dir}/torus.vtp" --class meridians --target-quads 500 --json -o "${quad_dir}/meridians.vtu"
  JSON_EQUAL class.name=meridians class.cycle_basis=solid class.bounds_solid=true class.fallback=false
    class.periods.0=0 class.periods.1=1 foliation_source=strebel singular_vertices=[] zeros=[]
    gauss_bonnet_residual=0 closed_manifold=true colorable=true folded_quads=0 cylinder_count=1
  STDERR_NOT "warning"
  LABELS quad)
cm_add_cli_test(cli.quad.torus_longitudes EXIT 0 JSON
  ARGS quad "${quad_dir}/torus.vtp" --class longitudes --target-quads 500 --json
  JSON_EQUAL class.name=longitudes class.cycle_basis=solid class.periods.0=1 class.periods.1=0
    foliation_source=strebel singular_vertices=[] gauss_bonnet_residual=0 closed_manifold=true colorable=true
    folded_quads=0
  LABELS quad)
# Without --class: meridians (what hex sweeping needs).
cm_add_cli_test(cli.quad.torus_default_class EXIT 0 JSON
  ARGS quad "${quad_dir}/torus.vtp" --target-quads 500 --json
  JSON_EQUAL class.name=meridians class.cycle_basis=solid class.fallback=false foliation_source=strebel
    singular_vertices=[] sweepable=false
  STDOUT_NOT "leaf_edges"
  LABELS quad)
cm_add_cli_test(cli.quad.torus_text EXIT 0
  ARGS quad "${quad_dir}/torus.vtp" --class longitudes --target-quads 300
  STDOUT "torus\\.vtp: [0-9]+ quads, [0-9]+ vertices, 0 singular vertices\n"
    "class longitudes \\(solid basis\\), periods 1 0, 1 cylinders\n" "closed manifold yes, colorable yes"
  LABELS quad)
# The tree-cotree class of cmesh oneform (the default before meridians) and explicit periods on it.
cm_add_cli_test(cli.quad.torus_tree_cotree EXIT 0 JSON
  ARGS quad "${quad_dir}/torus.vtp" --tree-cotree --target-quads 500 --json
  JSON_EQUAL class.name=explicit class.cycle_basis=tree-cotree class.periods.0=0 class.periods.1=1
    foliation_source=strebel singular_vertices=[] gauss_bonnet_residual=0
  LABELS quad)
cm_add_cli_test(cli.quad.torus_explicit EXIT 0 JSON
  ARGS quad "${quad_dir}/torus.vtp" --class 1,1 --target-quads 500 --json
  JSON_EQUAL class.name=explicit class.cycle_basis=solid class.periods.0=1 class.periods.1=1
    singular_vertices=[] gauss_bonnet_residual=0 closed_manifold=true colorable=true folded_quads=0
  LABELS quad)
# Sweepable (the hex sweep's rounding): 4k edges per leaf loop, reported.
cm_add_cli_test(cli.quad.torus_sweepable EXIT 0 JSON
  ARGS quad "${quad_dir}/torus.vtp" --sweepable --target-quads 500 --json
  JSON_EQUAL sweepable=true class.name=meridians singular_vertices=[] gauss_bonnet_residual=0
  STDOUT "\"leaf_edges\": [1-9][0-9]*,\n" "\"rows\": [1-9][0-9]*,\n" "\"twist\": [0-9]+"
  LABELS quad)
cm_add_cli_test(cli.quad.tree_cotree_needs_periods EXIT 2
  ARGS quad "${quad_dir}/torus.vtp" --tree-cotree --class meridians
  STDERR "--tree-cotree takes explicit periods" STDOUT_NOT "."
  LABELS quad)
cm_add_cli_test(cli.quad.bad_class EXIT 2
  ARGS quad "${quad_dir}/torus.vtp" --class 0,x
  STDERR "--class must be meridians, longitudes or comma-separated integer periods" STDOUT_NOT "."
  LABELS quad)
cm_add_cli_test(cli.quad.wrong_period_count EXIT 2
  ARGS quad "${quad_dir}/torus.vtp" --class 0,1,1
  STDERR "needs 2 periods" STDOUT_NOT "."
  LABELS quad)
# Area balancing: the same regular grid (no singular vertex, same sweepable lattice), reported.
cm_add_cli_test(cli.quad.torus_area_balance EXIT 0 JSON
  ARGS quad "${quad_dir}/torus.vtp" --area-balance 1 --sweepable --target-quads 500 --json
  JSON_EQUAL area_balance.balance=1.0 singular_vertices=[] gauss_bonnet_residual=0 closed_manifold=true
    colorable=true folded_quads=0 sweepable=true
  STDOUT "\"distortion_after\": [0-9.e+-]+,\n *\"distortion_before\": [0-9.e+-]+,\n *\"iterations\": [1-9]"
  LABELS quad)
cm_add_cli_test(cli.quad.torus_area_balance_text EXIT 0
  ARGS quad "${quad_dir}/torus.vtp" --area-balance 0.5 --target-quads 300
  STDOUT "area balance 0\\.5: [1-9][0-9]* iterations, area distortion [0-9.e+-]+ -> [0-9.e+-]+\n"
    "closed manifold yes, colorable yes"
  LABELS quad)
cm_add_cli_test(cli.quad.bad_area_balance EXIT 2
  ARGS quad "${quad_dir}/torus.vtp" --area-balance 1.5
  STDERR "--area-balance must be between 0 and 1" STDOUT_NOT "."
  LABELS quad)
set_tests_properties(cli.quad.torus_meridians cli.quad.torus_longitudes cli.quad.torus_default_class
  cli.quad.torus_text cli.quad.torus_tree_cotree cli.quad.torus_explicit cli.quad.torus_sweepable
  cli.quad.tree_cotree_needs_periods cli.quad.bad_class cli.quad.wrong_period_count cli.quad.torus_area_balance
  cli.quad.torus_area_balance_text cli.quad.bad_area_balance
  PROPERTIES FIXTURES_REQUIRED quad_torus)

# An immersed torus (does not bound a solid): the default class falls back to the tree-cotree periods, with a
# warning on stderr and in the JSON; an explicit --class meridians is an input error.
cm_add_cli_test(cli.quad.no_solid_falls_back EXIT 0 JSON
  ARGS quad "${local}/lemniscate_tube.obj" --target-quads 300 --json
  JSON_EQUAL class.name=explicit class.cycle_basis=tree-cotree class.fallback=true class.bounds_solid=false
    foliation_source=strebel singular_vertices=[] gauss_bonnet_residual=0 closed_manifold=true colorable=true
  STDOUT "\"strebel_warnings\": .\n *\"the surface does not bound a solid"
  STDERR "warning: the surface does not bound a solid \\(the surface intersects itself"
  LABELS quad)
cm_add_cli_test(cli.quad.no_solid_meridians EXIT 2
  ARGS quad "${local}/lemniscate_tube.obj" --class meridians
  STDERR "the meridians class needs the solid the surface bounds" STDOUT_NOT "."
  LABELS quad)
# Genus 0: box-type cube-map quads (vtkQuadFromCubeMap), exactly 8 vertices of valence 3, counts in proportion to
# the shape (a 3:2:1 ellipsoid: 16 : 10 : 5), held to the gate.
cm_add_cli_test(cli.quad.genus_zero_sphere EXIT 0 JSON
  ARGS quad "${local}/icosphere_642.obj" --target-quads 600 --json -o "${quad_dir}/sphere_quads.vtp"
  JSON_EQUAL method=cube_map genus=0 quads=600 counts.0=10 counts.1=10 counts.2=10 valence_histogram.3=8
    valence_histogram.4=594 closed_manifold=true gauss_bonnet_residual=0 folded_quads=0
  LABELS quad)
cm_add_cli_test(cli.quad.genus_zero_ellipsoid EXIT 0 JSON
  ARGS quad "${local}/ellipsoid_321_642.obj" --target-quads 600 --json
  JSON_EQUAL method=cube_map genus=0 counts.0=16 counts.1=10 counts.2=5 valence_histogram.3=8 closed_manifold=true
    gauss_bonnet_residual=0 folded_quads=0
  LABELS quad)
cm_add_cli_test(cli.quad.genus_zero_text EXIT 0
  ARGS quad "${local}/icosphere_642.obj" --target-quads 600 --no-hausdorff
  STDOUT "icosphere_642\\.obj: 600 box-type quads \\(counts 10 x 10 x 10\\), 602 vertices, 8 of valence 3\n"
  LABELS quad)
# A tetrahedron: too coarse for the spherical map's overlapping caps (a cap boundary vertex at its chart's pole);
# the linear map is kept there and the box quads still pass the gate.
cm_add_cli_test(cli.quad.genus_zero_tetrahedron EXIT 0 JSON
  ARGS quad "${local}/tetra.m" --target-quads 1000 --no-hausdorff --json
  JSON_EQUAL method=cube_map genus=0 valence_histogram.3=8 closed_manifold=true gauss_bonnet_residual=0
    folded_quads=0
  LABELS quad)
cm_add_cli_test(cli.quad.genus_zero_class EXIT 2
  ARGS quad "${local}/icosphere_642.obj" --class meridians
  STDERR "--class applies to surfaces of genus >= 1" STDOUT_NOT "."
  LABELS quad)
cm_add_cli_test(cli.quad.help EXIT 0
  ARGS quad --help
  STDOUT "^usage: cmesh quad IN \\[--size H \\| --target-quads N\\] \\[--class meridians\\|longitudes\\|P1,...,P2g\\]"
  LABELS quad)

# The shared genus-2 "eight": singular vertices exactly at the zeros (valence 8).
cm_add_cli_test(cli.quad.shared.eight EXIT 0 JSON
  REQUIRES "${shared}/g2_eight_gu.obj"
  ARGS quad "${shared}/g2_eight_gu.obj" --target-quads 2000 --no-hausdorff --json
  JSON_EQUAL class.name=meridians class.cycle_basis=solid foliation_source=strebel genus=2
    valence_histogram.8=2 gauss_bonnet_residual=0 closed_manifold=true colorable=true folded_quads=0
  LABELS quad)
cm_add_cli_test(cli.quad.shared.eight_sweepable EXIT 2
  REQUIRES "${shared}/g2_eight_gu.obj"
  ARGS quad "${shared}/g2_eight_gu.obj" --sweepable
  STDERR "Sweepable needs a genus-1 surface" STDOUT_NOT "."
  LABELS quad)

# Genus 3 with the (default) meridian class: two zeros of ω lie about one quad edge apart at the first rounding;
# the retry that keeps zeros two grid steps apart (IntegerGridMapOptions::SeparateZeros) gives a closed manifold.
cm_add_cli_test(cli.quad.shared.three_holes_meridians EXIT 0 JSON
  REQUIRES "${shared}/g3_3holes_2k.obj"
  ARGS quad "${shared}/g3_3holes_2k.obj" --target-quads 3000 --no-hausdorff --json
  JSON_EQUAL closed_manifold=true colorable=true gauss_bonnet_residual=0 folded_quads=0 class.name=meridians
    valence_histogram.8=4
  STDERR_NOT "warning"
  LABELS quad)

# Surfaces with boundary: disks and annuli get boundary-aligned quads of their conformal rectangle / cylinder
# (vtkQuadFromBoundaryMap), held to a gate (each boundary loop one closed quad loop, the boundary formula
# Σ_int (4 − k) + Σ_bdry (3 − k) = 4χ, no interior singular vertex, boundary points on the input boundary, no fold).
cm_add_cli_test(cli.quad.boundary_rectangle EXIT 0 JSON
  ARGS quad "${local}/rectangle_3x1.obj" --target-quads 300 --json
  JSON_EQUAL method=boundary_map domain=disk quads=300 counts.0=30 counts.1=10 boundary_loops=1
    corners.0.vertex=0 corners.1.vertex=30 corners.2.vertex=340 corners.3.vertex=310 corners.0.valence=2
    valence_histogram.2=4 interior_singular_vertices=0 boundary_formula.holds=true boundary_formula.sum=4
    boundary_formula.euler_characteristic=1 closed_boundary_loops=true folded_quads=0
  STDOUT "\"conformal_modulus\": (2\\.99999|3\\.00000)"
  LABELS quad)
cm_add_cli_test(cli.quad.boundary_annulus EXIT 0 JSON
  ARGS quad "${local}/annulus_1_2.obj" --target-quads 300 --json
  JSON_EQUAL method=boundary_map domain=annulus boundary_loops=2 corners=[] interior_singular_vertices=0
    boundary_formula.holds=true boundary_formula.sum=0 closed_boundary_loops=true folded_quads=0
  STDOUT "\"conformal_modulus\": 0\\.110[0-9]*"
  LABELS quad)
# Right-angle boundary turns that make rectilinear polygons: the L (area 3, 300 quads: the grid of step 1/10,
# 5 corners of valence 2 and a reflex one of valence 4) and a plate with two square holes (genus 0, 3 loops,
# 4 + 8 corners, Σ = −4 = 4χ; 1300 quads).
cm_add_cli_test(cli.quad.boundary_l_shape EXIT 0 JSON
  ARGS quad "${local}/l_shape_tri.obj" --target-quads 300 --json
  JSON_EQUAL method=boundary_map domain=disk map=polygon quads=300 valence_histogram.2=5 valence_histogram.3=74 valence_histogram.4=262
    interior_singular_vertices=0 boundary_formula.holds=true boundary_formula.sum=4 closed_boundary_loops=true
    folded_quads=0
  LABELS quad)
cm_add_cli_test(cli.quad.boundary_plate_two_holes EXIT 0 JSON
  ARGS quad "${local}/plate_two_holes.obj" --target-quads 1300 --json
  JSON_EQUAL method=boundary_map domain=planar map=polygon boundary_loops=3 quads=1300 valence_histogram.2=4
    interior_singular_vertices=0 boundary_formula.holds=true boundary_formula.sum=-4
    boundary_formula.euler_characteristic=-1 closed_boundary_loops=true folded_quads=0
  LABELS quad)
cm_add_cli_test(cli.quad.boundary_foliation_option EXIT 2
  ARGS quad "${local}/annulus_1_2.obj" --class meridians
  STDERR "--class applies to closed surfaces"
  LABELS quad)
cm_add_cli_test(cli.quad.boundary_disk_area_balance EXIT 0 JSON
  ARGS quad "${local}/open_square.obj" --target-quads 100 --area-balance 1 --no-hausdorff --json
  JSON_EQUAL method=boundary_map domain=disk map=rectangle interior_singular_vertices=0 boundary_formula.holds=true
    closed_boundary_loops=true folded_quads=0
  LABELS quad)
# A disk with a tall bump (z = 0.4 exp(-r^2 / 0.02)): the conformal rectangle gives the bump few quads (Hausdorff
# 3.4% of the diagonal at 900 quads), so cmesh retries with area balancing (the density-equalizing flow) and keeps
# it: 0.37%, no fold. --area-balance 0 asks for the conformal quads and gets them.
cm_add_cli_test(cli.quad.boundary_disk_automatic_balance EXIT 0 JSON
  ARGS quad "${local}/bump_disk.obj" --target-quads 900 --json
  JSON_EQUAL method=boundary_map domain=disk map=rectangle area_balance=1.0 area_balance_automatic=true
    interior_singular_vertices=0 boundary_formula.holds=true closed_boundary_loops=true folded_quads=0
  STDOUT "\"hausdorff_relative\": 0\.00[0-9]+"
  LABELS quad)
cm_add_cli_test(cli.quad.boundary_disk_conformal_when_asked EXIT 0 JSON
  ARGS quad "${local}/bump_disk.obj" --target-quads 900 --area-balance 0 --json
  JSON_EQUAL area_balance=0.0 area_balance_automatic=false folded_quads=0
  STDOUT "\"hausdorff_relative\": 0\.0[1-9][0-9]+"
  LABELS quad)
# An annulus with a bump (1 <= r <= 2, z = 0.4 exp(-|p - (1.5, 0)|^2 / 0.045)): the flat cylinder's quads miss it
# (2.1% at 900 quads); the periodic density-equalizing flow of the cylinder brings it to 0.49%, no fold, no
# singular vertex.
cm_add_cli_test(cli.quad.boundary_annulus_automatic_balance EXIT 0 JSON
  ARGS quad "${local}/bump_annulus.obj" --target-quads 900 --json
  JSON_EQUAL domain=annulus map=cylinder area_balance=1.0 area_balance_automatic=true interior_singular_vertices=0
    corners=[] boundary_formula.holds=true closed_boundary_loops=true folded_quads=0
  STDOUT "\"hausdorff_relative\": 0\\.00[0-9]+"
  LABELS quad)
cm_add_cli_test(cli.quad.boundary_open_square_text EXIT 0
  ARGS quad "${local}/open_square.obj" --target-quads 100 --no-hausdorff
  STDOUT "open_square\\.obj: [0-9]+ boundary-aligned quads \\(disk onto its rectangle, modulus 1"
  LABELS quad)
# Genus 1 with one boundary loop, a chip with 4 reflex turns: the symmetric part of the cone grid map of the genus-2
# double with cones of valence 6 there, i.e. the flat torus minus a rectangle: 4 corners of 3 quads (edge valence 4),
# no other singular vertex, -1 x 4 = 4 chi.
cm_add_cli_test(cli.quad.shared.chipped_torus_corners EXIT 0 JSON
  REQUIRES "${shared}/b_chipped_torus.obj"
  ARGS quad "${shared}/b_chipped_torus.obj" --target-quads 4000 --json
  JSON_EQUAL domain=general map=symmetric_form forms_genus=2 corner_cones=true boundary_formula.holds=true
    boundary_formula.sum=-4 closed_boundary_loops=true folded_quads=0 interior_singular_vertices=0
    singular_at_zeros=true
  LABELS quad)
cm_add_cli_test(cli.quad.shared.vase_disk EXIT 0 JSON
  REQUIRES "${shared}/b_vase.off"
  ARGS quad "${shared}/b_vase.off" --target-quads 4000 --json
  JSON_EQUAL domain=disk interior_singular_vertices=0 boundary_formula.holds=true closed_boundary_loops=true
    folded_quads=0 valence_histogram.2=4
  LABELS quad)

# --singularities adaptive: cones placed where the resolution must change (vtkQuadFromConeMetric).
cm_add_cli_test(cli.quad.adaptive_torus EXIT 0 JSON
  ARGS quad "${quad_dir}/torus.vtp" --singularities adaptive --target-quads 500 --json
  JSON_EQUAL method=cone_metric singularities=adaptive cones_placed=true closed_manifold=true
    gauss_bonnet_residual=0 folded_quads=0
  LABELS quad)
set_tests_properties(cli.quad.adaptive_torus PROPERTIES FIXTURES_REQUIRED quad_torus)
# A sphere: eight valence-3 cones (Gauss–Bonnet), nothing else irregular.
cm_add_cli_test(cli.quad.adaptive_torus_wide_cones EXIT 0
  ARGS quad "${quad_dir}/torus.vtp" --singularities adaptive --target-quads 500 --cone-separation 0 --json
  STDOUT "\"cone_separation\": 0\\.08,"
  LABELS quad)
set_tests_properties(cli.quad.adaptive_torus_wide_cones PROPERTIES FIXTURES_REQUIRED quad_torus)
# --area-balance with adaptive quads: the cone grid map's target scale evened out (same checks, its value echoed).
cm_add_cli_test(cli.quad.adaptive_torus_area_balance EXIT 0 JSON
  ARGS quad "${quad_dir}/torus.vtp" --singularities adaptive --target-quads 500 --area-balance 0.5 --json
  JSON_EQUAL method=cone_metric closed_manifold=true gauss_bonnet_residual=0 folded_quads=0 area_balance=0.5
  LABELS quad)
set_tests_properties(cli.quad.adaptive_torus_area_balance PROPERTIES FIXTURES_REQUIRED quad_torus)
cm_add_cli_test(cli.quad.adaptive_bad_area_balance EXIT 2
  ARGS quad "${quad_dir}/torus.vtp" --singularities adaptive --area-balance 1.5
  STDERR "--area-balance must be between 0 and 1" STDOUT_NOT "."
  LABELS quad)
set_tests_properties(cli.quad.adaptive_bad_area_balance PROPERTIES FIXTURES_REQUIRED quad_torus)
cm_add_cli_test(cli.quad.adaptive_bad_cone_separation EXIT 2
  ARGS quad "${quad_dir}/torus.vtp" --singularities adaptive --cone-separation -1
  STDERR "--cone-separation must be at least 0"
  LABELS quad)
set_tests_properties(cli.quad.adaptive_bad_cone_separation PROPERTIES FIXTURES_REQUIRED quad_torus)
cm_add_cli_test(cli.quad.adaptive_icosphere EXIT 0 JSON
  ARGS quad "${local}/icosphere_642.obj" --singularities adaptive --target-quads 600 --json
  JSON_EQUAL method=cone_metric closed_manifold=true gauss_bonnet_residual=0 folded_quads=0 irregular_vertices=8
    valence_histogram.3=8
  LABELS quad)
# The T-mesh patch layout (--layout-out, JSON "layout"): the motorcycle graph from the 8 cones.
cm_add_cli_test(cli.quad.adaptive_layout EXIT 0 JSON
  ARGS quad "${local}/icosphere_642.obj" --singularities adaptive --target-quads 600 --json
    --layout-out "${CMAKE_CURRENT_BINARY_DIR}/icosphere-layout.vtp"
  JSON_EQUAL layout.traces=24
  STDOUT "\"rectangular_patches\": [0-9]+"
  LABELS quad)
cm_add_cli_test(cli.quad.adaptive_needs_closed EXIT 2
  ARGS quad "${local}/rectangle_3x1.obj" --singularities adaptive
  STDERR "--singularities adaptive needs a closed surface" STDOUT_NOT "."
  LABELS quad)
cm_add_cli_test(cli.quad.singularities_unknown EXIT 2
  ARGS quad "${local}/icosphere_642.obj" --singularities poles
  STDERR "--singularities must be zeros or adaptive, not 'poles'" STDOUT_NOT "."
  LABELS quad)
cm_add_cli_test(cli.quad.adaptive_option_alone EXIT 2
  ARGS quad "${local}/icosphere_642.obj" --max-singularities 4
  STDERR "--max-singularities applies to --singularities adaptive" STDOUT_NOT "."
  LABELS quad)
cm_add_cli_test(cli.quad.adaptive_kitten EXIT 0 JSON
  ARGS quad "${shared}/g1_kitten.obj" --singularities adaptive --json
  JSON_EQUAL method=cone_metric closed_manifold=true gauss_bonnet_residual=0 folded_quads=0
  REQUIRES "${shared}/g1_kitten.obj"
  LABELS quad)
