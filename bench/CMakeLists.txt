# Benchmarks (Google Benchmark): built with the project, run by scripts/bench in Release.
find_package(benchmark REQUIRED)

add_executable(ekf_bench ekf_bench.cpp)
target_link_libraries(ekf_bench PRIVATE sf_gps_ins_math benchmark::benchmark)

# DDS latency and rate of the fused state (scripts/bench prints its table). The
# Cyclone DDS receiver is built when Cyclone is installed (scripts/setup-deps).
add_executable(dds_latency dds_latency.cpp)
target_link_libraries(dds_latency PRIVATE seafuse_runtime fmt::fmt)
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
