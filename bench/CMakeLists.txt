# Host benchmarks (Google Benchmark). Target instruction counts: bench/target (board builds).
find_package(benchmark REQUIRED)
add_executable(adcs_bench_host host/bench_core_math.cpp host/bench_models.cpp host/bench_csp.cpp
               host/bench_attitude.cpp)
adcs_host_flags(adcs_bench_host)
target_link_libraries(adcs_bench_host PRIVATE adcs_common adcs_est_sgp4 adcs_est_igrf adcs_est_sun adcs_est_attitude
                      adcs_can_protocol benchmark::benchmark)
# Sun-vector algorithms and rate EKF (issue G).
target_sources(adcs_bench_host PRIVATE host/bench_sun_rate.cpp)
target_link_libraries(adcs_bench_host PRIVATE adcs_est_sunsensor adcs_est_rate_ekf)
# One B-dot period, float and Q16 (issue D).
target_sources(adcs_bench_host PRIVATE host/bench_bdot.cpp)
target_link_libraries(adcs_bench_host PRIVATE adcs_bdot)
# One pointing control step and the ground-station reference (issue H).
target_sources(adcs_bench_host PRIVATE host/bench_pointing.cpp)
target_link_libraries(adcs_bench_host PRIVATE adcs_pointing)
