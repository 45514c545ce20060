# ./adcs model (host_sim/cli/adcs_model): runs the binary of this build tree and checks its
# JSON against named references (check_model_cli.py lists them). Needs Debian's python3 (stdlib only).
if(EXISTS /usr/bin/python3)
  foreach(case sgp4 igrf_bgs sun eclipse bad_tle unknown_option year_range bad_number help)
    add_test(NAME cli.model.${case}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_model_cli.py
                     $<TARGET_FILE:adcs_model> ${case})
  endforeach()
endif()
