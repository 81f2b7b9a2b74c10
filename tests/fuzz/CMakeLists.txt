# Fuzz targets: one fuzz_<name>.cpp per parser, each defining LLVMFuzzerTestOneInput.
#
#  - Normal build (any compiler): each target links replay_main.cpp and runs as the
#    ctest fuzz_regression_<name> over corpus/<name>/ (seeds) and regressions/<name>/
#    (every reproducer ever found, kept forever).
#  - SEAFUSE_FUZZ=ON (clang only, what scripts/fuzz configures in build-fuzz/): each
#    target links libFuzzer with AddressSanitizer and UndefinedBehaviorSanitizer.
#    The parser libraries it links must carry the same instrumentation, so the whole
#    build dir is compiled with
#      CMAKE_CXX_FLAGS="-fsanitize=address,undefined -fsanitize=fuzzer-no-link ..."
#    and only the fuzz targets are built (`ninja fuzz_targets`).
option(SEAFUSE_FUZZ "Build the fuzz targets with libFuzzer, ASan and UBSan (clang)" OFF)

if(SEAFUSE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SEAFUSE_FUZZ needs clang (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}. "
                        "Use scripts/fuzz, which configures build-fuzz/ with clang.")
  endif()
  if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*fuzzer-no-link" OR
     NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
    message(FATAL_ERROR "SEAFUSE_FUZZ needs the whole build instrumented: configure with "
                        "CMAKE_CXX_FLAGS=\"-fsanitize=address,undefined -fsanitize=fuzzer-no-link\" "
                        "(scripts/fuzz does).")
  endif()
endif()

add_custom_target(fuzz_targets)
if(NOT SEAFUSE_FUZZ)
  add_library(sf_fuzz_replay_main OBJECT replay_main.cpp)
  target_link_libraries(sf_fuzz_replay_main PRIVATE seafuse::sdk)  # fuzz_harness.hpp
endif()

# sf_fuzz_target(<name> LINK <target>...): fuzz_<name> from fuzz_<name>.cpp.
function(sf_fuzz_target name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LINK")
  set(target fuzz_${name})
  add_executable(${target} fuzz_${name}.cpp)
  target_link_libraries(${target} PRIVATE ${arg_LINK})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(fuzz_targets ${target})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  if(SEAFUSE_FUZZ)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                               "${PROJECT_BINARY_DIR}/fuzz")
    # libFuzzer's own main replays files with -runs=0.
    add_test(NAME fuzz_regression_${name} COMMAND ${target} -runs=0 ${corpus} ${regressions})
  else()
    target_link_libraries(${target} PRIVATE sf_fuzz_replay_main)
    add_test(NAME fuzz_regression_${name} COMMAND ${target} ${corpus} ${regressions})
  endif()
  set_tests_properties(fuzz_regression_${name} PROPERTIES TIMEOUT 120 LABELS fuzz)
endfunction()

sf_fuzz_target(nmea_framing LINK seafuse::sdk)
sf_fuzz_target(nmea_gps LINK sf_nmea_gps_parser)
sf_fuzz_target(nmea_epochs LINK sf_nmea_gps_parser)
sf_fuzz_target(nmea_compass LINK sf_compass_parser)
sf_fuzz_target(gx2 LINK sf_gx2_parser)
sf_fuzz_target(ysi_six_series LINK sf_ysi_parser)
sf_fuzz_target(ysi_sdi12 LINK sf_ysi_parser)
sf_fuzz_target(nmea_depth LINK sf_depth_parser)
sf_fuzz_target(nmea_speed_log LINK sf_speed_log_parser)
sf_fuzz_target(dataset_csv LINK seafuse_tools)
sf_fuzz_target(sfcap LINK seafuse_pipeline)
sf_fuzz_target(dds_input LINK seafuse_dds)
sf_fuzz_target(survey_report LINK seafuse_tools)
sf_fuzz_target(vessel_config LINK seafuse_pipeline sf_compass_parser sf_gx2_parser
               sf_ysi_parser)
