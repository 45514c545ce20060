# Target benchmark images: bench_adcs1.elf / bench_adcs2.elf (instruction counts under QEMU).
include(AdcsImage)
set(_srcs bench_main.cpp bench_harness.cpp kernels_core.cpp)
set(_libs adcs_common)
if(ADCS_BOARD STREQUAL "adcs2")
  list(APPEND _srcs kernels_core_float.cpp kernels_models.cpp)
  list(APPEND _libs adcs_est_sgp4 adcs_est_igrf adcs_est_sun)
endif()
adcs_board_image(bench_${ADCS_BOARD} SOURCES ${_srcs} LIBS ${_libs})
