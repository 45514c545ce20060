# Host implementations: steady clock, stdout console, file-backed NVM, abort on fault.
add_library(adcs_hal_host STATIC host_clock.cpp host_console.cpp file_nvm.cpp)
adcs_host_flags(adcs_hal_host)
target_include_directories(adcs_hal_host PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(adcs_hal_host PUBLIC adcs_hal)

# The platform's last-resort halt that common/ links (see common/core/board_halt.hpp).
add_library(adcs_board_halt STATIC board_halt_host.cpp)
adcs_host_flags(adcs_board_halt)
add_subdirectory(can)
