# Cortex-M board support for the two QEMU boards: reset/vector table, SysTick clock,
# semihosting console and exit status, runtime traps.
adcs_flight_library(adcs_hal_cortexm semihosting.cpp systick.cpp)
target_link_libraries(adcs_hal_cortexm PUBLIC adcs_hal)

# The vector table and reset handler must be in every image even though nothing calls
# them: an object library is linked whole (adcs_board_image() in firmware/ adds it).
add_library(adcs_startup OBJECT startup.cpp)
adcs_flight_flags(adcs_startup)

add_library(adcs_board_halt STATIC runtime.cpp)
adcs_flight_flags(adcs_board_halt)
target_link_libraries(adcs_board_halt PUBLIC adcs_hal_cortexm)
