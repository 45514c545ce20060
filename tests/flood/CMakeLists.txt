# Flood acceptance test (issue E): random first fragments on the udp:PORT loopback bus
# against a CSP node, ping during the flood, pool recovery (flood_test.cpp).
if(ADCS_FUZZ)
  return()
endif()
find_package(Threads REQUIRED)
add_executable(csp_flood_test flood_test.cpp)
adcs_host_flags(csp_flood_test)
target_link_libraries(csp_flood_test PRIVATE adcs_can_protocol adcs_can_host Threads::Threads)
foreach(v v1 v2)
  add_test(NAME csp.flood.${v} COMMAND csp_flood_test ${v})
  set_tests_properties(csp.flood.${v} PROPERTIES TIMEOUT 300 LABELS flood)
endforeach()
