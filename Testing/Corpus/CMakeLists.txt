# The quad-meshing corpus (issue 12, requirement 6): scripts/corpus.py runs cmesh quad on each mesh of the corpus
# at a target quad count and checks the gate, the quad count (within 10%) and prints the time of each run.
# ctest runs the CI subset listed in ci_subset.txt (which says why it is that subset); scripts/corpus.sh runs the
# whole corpus and writes Documentation/Corpus.md. Label `corpus`.
set(CM_PYTHON_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH "Python that can import VTK")
set(cm_corpus "${CMAKE_SOURCE_DIR}/scripts/corpus.py")
set(cm_corpus_subset "${CMAKE_CURRENT_SOURCE_DIR}/ci_subset.txt")

# Generated surfaces (vtkGenusSurfaceSource, clean and damaged): needs nothing outside the build.
add_test(NAME corpus.generated
  COMMAND "${CM_PYTHON_EXECUTABLE}" "${cm_corpus}" --cmesh "$<TARGET_FILE:cmesh>" --only generated
    --subset "${cm_corpus_subset}" --work "${CMAKE_CURRENT_BINARY_DIR}/work-generated")
# The shared meshes: exits 77 (skipped) when ../shared/data is absent, as in users' clones.
add_test(NAME corpus.shared
  COMMAND "${CM_PYTHON_EXECUTABLE}" "${cm_corpus}" --cmesh "$<TARGET_FILE:cmesh>" --only shared
    --shared "${CM_SHARED_DATA_DIR}" --subset "${cm_corpus_subset}" --work "${CMAKE_CURRENT_BINARY_DIR}/work-shared")
set_tests_properties(corpus.generated corpus.shared PROPERTIES LABELS corpus TIMEOUT 300 SKIP_RETURN_CODE 77
  RUN_SERIAL TRUE)
