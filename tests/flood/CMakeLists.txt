# flood acceptance test (issue E): see flood_test.cpp
