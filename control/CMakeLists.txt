add_subdirectory(bdot)
add_subdirectory(pointing)
