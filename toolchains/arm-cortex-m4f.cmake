# ADCS2: Cortex-M4F with single-precision FPU (hard float ABI), QEMU machine "mps2-an386"
# (code RAM at 0x0, data RAM at 0x20000000). Budgets enforced by the linker script:
# 512 KB flash, 128 KB RAM.
set(ADCS_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(ADCS_BOARD_INIT adcs2)
set(ADCS_LINKER_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/mps2-an386.ld CACHE FILEPATH "")
set(ADCS_QEMU_MACHINE mps2-an386 CACHE STRING "")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
