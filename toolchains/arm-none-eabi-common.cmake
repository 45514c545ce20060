# Shared part of the two board toolchains (included by arm-cortex-m0.cmake / arm-cortex-m4f.cmake,
# which set ADCS_CPU_FLAGS, ADCS_BOARD_INIT and ADCS_LINKER_SCRIPT first).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_OBJCOPY arm-none-eabi-objcopy CACHE FILEPATH "")
set(CMAKE_SIZE arm-none-eabi-size CACHE FILEPATH "")
set(CMAKE_NM arm-none-eabi-nm CACHE FILEPATH "")
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(ADCS_BOARD ${ADCS_BOARD_INIT} CACHE STRING "host, adcs1 or adcs2" FORCE)

# Flight rules are compiler flags for everything on the board, including libstdc++ headers.
set(_common "${ADCS_CPU_FLAGS} -ffunction-sections -fdata-sections -fno-common")
set(CMAKE_C_FLAGS_INIT "${_common}")
set(CMAKE_CXX_FLAGS_INIT "${_common} -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
set(CMAKE_ASM_FLAGS_INIT "${ADCS_CPU_FLAGS}")
# nano newlib for memcpy/memset/libm; no crt0 (hal/cortexm/startup.cpp is the reset handler);
# nosys stubs so nothing pulls in a syscall layer. The image check rejects malloc & co.
set(CMAKE_EXE_LINKER_FLAGS_INIT
    "${ADCS_CPU_FLAGS} -nostartfiles --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections -Wl,--print-memory-usage")

# Eigen is header-only: take it from the build machine (Debian's libeigen3-dev).
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
