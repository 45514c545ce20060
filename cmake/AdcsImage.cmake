# adcs_board_image(NAME SOURCES ... LIBS ... [EXCLUDE_FROM_ALL])
# Links NAME.elf for the current board with the startup code and linker script, then runs
# toolchains/check_image.sh as part of the link step: the image is deleted and the build
# fails if it pulls in malloc/new, exception or RTTI support, any float routine on ADCS1, or
# exceeds the board's flash/RAM budget. The check's report is in NAME.size.txt.
if(ADCS_BOARD STREQUAL "adcs1")
  set(ADCS_FLASH_BUDGET 262144)
  set(ADCS_RAM_BUDGET 16384)
else()
  set(ADCS_FLASH_BUDGET 524288)
  set(ADCS_RAM_BUDGET 131072)
endif()

function(adcs_board_image name)
  cmake_parse_arguments(I "EXCLUDE_FROM_ALL" "" "SOURCES;LIBS" ${ARGN})
  set(excl "")
  if(I_EXCLUDE_FROM_ALL)
    set(excl EXCLUDE_FROM_ALL)
  endif()
  add_executable(${name} ${excl} ${I_SOURCES} $<TARGET_OBJECTS:adcs_startup>)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  adcs_flight_flags(${name})
  target_link_libraries(${name} PRIVATE ${I_LIBS} adcs_hal_cortexm adcs_board_halt m)
  target_link_options(${name} PRIVATE -L${PROJECT_SOURCE_DIR}/toolchains -T${ADCS_LINKER_SCRIPT}
                      -Wl,-Map=$<TARGET_FILE:${name}>.map)
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${PROJECT_SOURCE_DIR}/toolchains/check_image.sh $<TARGET_FILE:${name}> ${ADCS_BOARD}
            ${ADCS_FLASH_BUDGET} ${ADCS_RAM_BUDGET}
    VERBATIM)
endfunction()
