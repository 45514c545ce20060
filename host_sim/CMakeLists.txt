add_subdirectory(truth)
