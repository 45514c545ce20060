add_subdirectory(bdot)
