# The hex-existence check (Erickson 2014): linking numbers, integer kernels, Z2 homology of TetGen meshes, the
# check on exact generated quad surfaces with both algorithms, the VTK filter and the cmesh hexcheck command.
add_library(cmTopologyTestSurfaces STATIC QuadSurfaces.cxx)
target_include_directories(cmTopologyTestSurfaces PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(cmTopologyTestSurfaces PUBLIC ConformalMeshing::Core)

cm_add_gtest(cmTopologyTests
  SOURCES
    TestLinkingNumbers.cxx
    TestZ2Homology.cxx
    TestSelfIntersections.cxx
    TestHexExistence.cxx
    TestHexExistenceSharedData.cxx
  LIBRARIES
    ConformalMeshingTopologyMath
    cmTopologyTestSurfaces
    ConformalMeshing::IO
    ConformalMeshing::Common
    VTK::CommonCore
    VTK::CommonDataModel
  LABELS topology)

cm_add_gtest(cmTopologyFilterTests
  SOURCES TestHexExistenceFilter.cxx
  LIBRARIES
    ConformalMeshing::FiltersTopology
    ConformalMeshing::Common
    cmTopologyTestSurfaces
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
  LABELS topology)

# cmesh hexcheck: verdicts, JSON and exit codes on small files (Data/), and the shared bad_* inputs.
set(hexdata "${CMAKE_CURRENT_SOURCE_DIR}/Data")
set(shared "${CM_SHARED_DATA_DIR}")
cm_add_cli_test(cli.hexcheck.ring_of_three_cubes EXIT 0 JSON
  ARGS hexcheck "${hexdata}/ring_of_three_cubes.obj" --json
  JSON_EQUAL admits_hex_mesh=true quads=12 even_quad_count=true boundary_components=1 genus.0=1
    bipartite=false colorable=true handle_loops.0.edges=4 handle_loops.0.odd=false witness=null
    method=linking reason=admits
  LABELS topology)
cm_add_cli_test(cli.hexcheck.triangle_tube EXIT 0 JSON
  ARGS hexcheck "${hexdata}/triangle_tube.obj" --json --method both
  JSON_EQUAL admits_hex_mesh=false quads=12 even_quad_count=true genus.0=1 handle_loops.0.edges=3
    handle_loops.0.odd=true method=both "reason=odd cycle bounding in the domain"
  LABELS topology)
cm_add_cli_test(cli.hexcheck.triangle_tube_text EXIT 0
  ARGS hexcheck "${hexdata}/triangle_tube.obj" --method homology
  STDOUT "admits hex mesh +no\n" "reason +odd cycle bounding in the domain\n" "witness +3 edges: "
  LABELS topology)
cm_add_cli_test(cli.hexcheck.triangles EXIT 2
  ARGS hexcheck "${hexdata}/cube_triangles.obj"
  STDERR "^cmesh hexcheck: [^\n]*12 faces are not quads, first is face 0 with 3 vertices"
  STDOUT_NOT "."
  LABELS topology)
cm_add_cli_test(cli.hexcheck.open EXIT 2
  ARGS hexcheck "${hexdata}/open_box_quads.obj" --json
  STDERR "surface is open" STDOUT_NOT "."
  LABELS topology)
cm_add_cli_test(cli.hexcheck.self_intersecting EXIT 2
  ARGS hexcheck "${hexdata}/overlapping_cubes.obj"
  STDERR "the surface intersects itself: [0-9]+ pairs? of quads intersect"
  LABELS topology)
cm_add_cli_test(cli.hexcheck.bad_method EXIT 2
  ARGS hexcheck "${hexdata}/ring_of_three_cubes.obj" --method magic
  STDERR "--method must be linking, homology or both"
  LABELS topology)
cm_add_cli_test(cli.hexcheck.no_input EXIT 2
  ARGS hexcheck
  STDERR "missing the input file"
  LABELS topology)
cm_add_cli_test(cli.hexcheck.write_output EXIT 0
  ARGS hexcheck "${hexdata}/triangle_tube.obj" -o "${CMAKE_CURRENT_BINARY_DIR}/triangle_tube_hexcheck.vtp"
  STDOUT "wrote "
  LABELS topology)
foreach (bad IN ITEMS bad_beetle_nonmanifold_edges bad_cow_pinched_vertex bad_moebius_nonorientable
    bad_teapot_open_multicomp bad_two_spheres_2comp)
  cm_add_cli_test(cli.hexcheck.${bad} EXIT 2
    ARGS hexcheck "${shared}/${bad}.obj"
    STDERR "faces are not quads"
    STDOUT_NOT "."
    REQUIRES "${shared}/${bad}.obj"
    LABELS topology)
endforeach ()
cm_add_cli_test(cli.hexcheck.bamboo_pen EXIT 0 JSON
  ARGS hexcheck "${shared}/bad_bamboo_pen_quads.obj" --json --method both
  JSON_EQUAL quads=1160 boundary_components=1 genus.0=8 method=both
  REQUIRES "${shared}/bad_bamboo_pen_quads.obj"
  LABELS topology)

# Benchmark (not a ctest test): cmTopologyBenchmark times the default method on a ~100k-quad genus-3 surface.
if (CM_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if (benchmark_FOUND)
    add_executable(cmTopologyBenchmark BenchmarkHexExistence.cxx)
    target_link_libraries(cmTopologyBenchmark PRIVATE ConformalMeshingTopologyMath cmTopologyTestSurfaces
      benchmark::benchmark)
  endif ()
endif ()
