# libFuzzer targets (CM_ENABLE_FUZZING=ON, clang): one per mesh format read by vtkMeshReader, one for
# cm::ValidateSurface and one for cmesh's argument parsing. scripts/fuzz.sh builds them in build-fuzz, makes
# seed corpora from ../shared/data (plus truncated and mutated copies) and runs each for a given time.
set(cm_fuzz_targets)
foreach (format IN ITEMS off m obj ply stl vtk vtp vtu)
  set(target cmFuzzRead_${format})
  add_executable(${target} FuzzReader.cxx)
  target_compile_definitions(${target} PRIVATE "CM_FUZZ_EXTENSION=\".${format}\"")
  target_link_libraries(${target} PRIVATE ConformalMeshing::IO ConformalMeshing::Common ConformalMeshing::Core
    VTK::CommonCore VTK::CommonDataModel)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  vtk_module_autoinit(TARGETS ${target} MODULES ConformalMeshing::IO)
  list(APPEND cm_fuzz_targets ${target})
endforeach ()

add_executable(cmFuzzValidateSurface FuzzValidateSurface.cxx)
target_link_libraries(cmFuzzValidateSurface PRIVATE ConformalMeshing::Core)
target_link_options(cmFuzzValidateSurface PRIVATE -fsanitize=fuzzer)
list(APPEND cm_fuzz_targets cmFuzzValidateSurface)

# The argument parser alone (CommandLine.cxx, built without rendering): the commands themselves are not linked.
add_executable(cmFuzzArguments FuzzArguments.cxx "${CMAKE_SOURCE_DIR}/Examples/cmesh/CommandLine.cxx")
target_include_directories(cmFuzzArguments PRIVATE "${CMAKE_SOURCE_DIR}/Examples/cmesh")
target_link_libraries(cmFuzzArguments PRIVATE ConformalMeshing::Core VTK::nlohmannjson VTK::CommonCore)
target_link_options(cmFuzzArguments PRIVATE -fsanitize=fuzzer)
list(APPEND cm_fuzz_targets cmFuzzArguments)

add_custom_target(cmFuzzTargets DEPENDS ${cm_fuzz_targets})
