# ADCS1: Cortex-M0, no FPU (soft float ABI, and no float code at all: checked at link),
# QEMU machine "microbit" (nRF51: 256 KB flash at 0x0, 16 KB RAM at 0x20000000).
set(ADCS_CPU_FLAGS "-mcpu=cortex-m0 -mthumb -mfloat-abi=soft")
set(ADCS_BOARD_INIT adcs1)
set(ADCS_LINKER_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/microbit.ld CACHE FILEPATH "")
set(ADCS_QEMU_MACHINE microbit CACHE STRING "")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
