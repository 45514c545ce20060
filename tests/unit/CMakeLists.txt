# One folder per layer; each folder's CMakeLists declares its tests with adcs_unit_test().
add_subdirectory(common)
