# Finds SuiteSparse CHOLMOD (Debian: libsuitesparse-dev), which ships no CMake config in SuiteSparse 5.
# Defines CHOLMOD::CHOLMOD (cholmod + suitesparseconfig, headers in .../suitesparse) and CHOLMOD_FOUND.
# CHOLMOD is fast only with an optimized BLAS: on Debian install libopenblas0-pthread (DESIGN.md §5).
find_path(CHOLMOD_INCLUDE_DIR NAMES cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY NAMES cholmod)
find_library(CHOLMOD_SUITESPARSECONFIG_LIBRARY NAMES suitesparseconfig)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CHOLMOD
  REQUIRED_VARS CHOLMOD_LIBRARY CHOLMOD_SUITESPARSECONFIG_LIBRARY CHOLMOD_INCLUDE_DIR)
if (CHOLMOD_FOUND AND NOT TARGET CHOLMOD::CHOLMOD)
  add_library(CHOLMOD::SuiteSparseConfig UNKNOWN IMPORTED)
  set_target_properties(CHOLMOD::SuiteSparseConfig PROPERTIES
    IMPORTED_LOCATION "${CHOLMOD_SUITESPARSECONFIG_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${CHOLMOD_INCLUDE_DIR}")
  add_library(CHOLMOD::CHOLMOD UNKNOWN IMPORTED)
  set_target_properties(CHOLMOD::CHOLMOD PROPERTIES
    IMPORTED_LOCATION "${CHOLMOD_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${CHOLMOD_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES CHOLMOD::SuiteSparseConfig)
endif ()
mark_as_advanced(CHOLMOD_INCLUDE_DIR CHOLMOD_LIBRARY CHOLMOD_SUITESPARSECONFIG_LIBRARY)
