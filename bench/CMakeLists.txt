# Benchmarks (Google Benchmark): built with the project, run by scripts/bench in Release.
find_package(benchmark REQUIRED)

# A dense, dynamic-size reference of the EKF's propagation and update: the fast
# filter is checked against it (test below) and timed against it (ekf_bench).
add_library(sf_reference_ekf STATIC reference_ekf.cpp)
target_include_directories(sf_reference_ekf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sf_reference_ekf PUBLIC sf_gps_ins_math)

if(BUILD_TESTING)
  sf_test(test_reference_ekf reference_ekf_test.cpp LINK sf_reference_ekf)
endif()

# Timings under the sanitizers mean nothing (scripts/bench builds in Release): the
# sanitized test build (scripts/test, CI) leaves the benchmark programs out.
if(SEAFUSE_SANITIZE)
  return()
endif()

add_executable(ekf_bench ekf_bench.cpp reference_ekf_bench.cpp)
target_link_libraries(ekf_bench PRIVATE sf_reference_ekf benchmark::benchmark)

add_executable(linear_kf_bench linear_kf_bench.cpp)
target_link_libraries(linear_kf_bench PRIVATE sf_linear_kf_math benchmark::benchmark)

add_executable(queue_bench queue_bench.cpp)
target_link_libraries(queue_bench PRIVATE seafuse_runtime benchmark::benchmark)

# Each sensor's parser library on a capture the simulator writes in-process.
add_executable(parser_bench parser_bench.cpp)
target_link_libraries(parser_bench PRIVATE
  sf_nmea_gps_parser sf_compass_parser sf_gx2_parser sf_ysi_parser seafuse_sim benchmark::benchmark)

# DDS latency and rate of the fused state (scripts/bench prints its table). The
# Cyclone DDS receiver is built when Cyclone is installed (scripts/setup-deps).
add_executable(dds_latency dds_latency.cpp)
target_link_libraries(dds_latency PRIVATE seafuse_runtime fmt::fmt)
# A sensor's bytes (UDP) to the fused state on a DDS subscriber, through `seafuse run`.
add_executable(e2e_latency e2e_latency.cpp)
target_link_libraries(e2e_latency PRIVATE seafuse_runtime fmt::fmt util)

find_package(CycloneDDS QUIET)
if(CycloneDDS_FOUND)
  enable_language(C)
  idlc_generate(TARGET seafuse_bench_cyclone_types FILES ${PROJECT_SOURCE_DIR}/idl/FusedState.idl)
  add_executable(cyclone_pong cyclone_pong.c)
  target_link_libraries(cyclone_pong PRIVATE
    seafuse_bench_cyclone_types CycloneDDS::ddsc Threads::Threads)
  target_compile_definitions(dds_latency PRIVATE SF_CYCLONE_PONG="$<TARGET_FILE:cyclone_pong>")
  add_dependencies(dds_latency cyclone_pong)
endif()

# A fleet's water-quality samples on DDS, for `seafuse collect`'s figures (scripts/bench-collect).
add_executable(fleet_load fleet_load.cpp)
target_link_libraries(fleet_load PRIVATE seafuse_dds fmt::fmt)
