add_subdirectory(truth)
add_subdirectory(cli)
