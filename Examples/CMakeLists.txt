add_subdirectory(cmesh)
