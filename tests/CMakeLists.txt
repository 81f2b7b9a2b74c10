# sf_test() and sf_test_support come from cmake/SeafuseTesting.cmake and
# tests/support/CMakeLists.txt, set up before the plugins so their folders can
# hold their own tests.

# Plugins that are wrong on purpose, for the loader's error paths and the
# runtime's guards against a plugin that throws or breaks the measurement contract.
foreach(fixture abi_mismatch_plugin not_a_plugin misbehaving_gnss)
  add_library(${fixture} MODULE support/${fixture}.cpp)
  target_link_libraries(${fixture} PRIVATE seafuse::sdk)
  set_target_properties(${fixture} PROPERTIES PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/fixture_plugins")
endforeach()

# GeographicLib is an independent reference for our geodesy (Debian ships its
# find module, not a config file).
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)

sf_test(test_sdk sdk/time_test.cpp sdk/geodesy_test.cpp sdk/params_test.cpp
        sdk/chi_square_test.cpp sdk/horizontal_95_test.cpp sdk/nmea_test.cpp sdk/geoid_test.cpp
        sdk/validate_test.cpp sdk/iho_s44_test.cpp
        LINK ${GeographicLib_LIBRARIES})
target_include_directories(test_sdk PRIVATE ${GeographicLib_INCLUDE_DIRS})

sf_test(test_topcon_gps plugins/topcon_gps_test.cpp LINK sf_nmea_gps_parser)
sf_test(test_linear_kf plugins/linear_kf_test.cpp
        LINK sf_linear_kf_math sf_nmea_gps_parser seafuse_sim seafuse_runtime)

sf_test(test_core core/vessel_config_test.cpp core/dds_config_test.cpp core/measurement_queue_test.cpp
        core/sample_georeferencer_test.cpp core/clock_offset_test.cpp
        core/plugin_loader_test.cpp core/pipeline_test.cpp plugins/linear_kf_plugin_test.cpp
        core/dataset_stream_test.cpp
        core/capture_file_test.cpp core/survey_lines_test.cpp
        LINK seafuse_runtime seafuse_tools)
# The shipped vessel files load every in-tree plugin.
add_dependencies(test_core abi_mismatch_plugin not_a_plugin programs)

sf_test(test_calibrate core/allan_test.cpp core/imu_capture_test.cpp core/timing_calibration_test.cpp
  LINK seafuse_calibrate seafuse_sim seafuse_tools)

sf_test(test_transports core/serial_transport_test.cpp core/udp_transport_test.cpp
        core/tcp_transport_test.cpp LINK seafuse_runtime util)

sf_test(test_dds core/dds_round_trip_test.cpp core/dds_water_quality_test.cpp LINK seafuse_runtime)

sf_test(test_runtime core/runtime_replay_test.cpp core/navigation_scenarios_test.cpp
        core/survey_test.cpp core/diagnostics_test.cpp core/plugin_contract_test.cpp
        LINK seafuse_runtime seafuse_sim)
add_dependencies(test_runtime programs misbehaving_gnss)

add_subdirectory(interop)
add_subdirectory(links)
add_subdirectory(collect)
add_subdirectory(security)
add_subdirectory(fuzz)
add_subdirectory(faults)
add_subdirectory(soak)

# `seafuse evaluate` on the independent datasets, against the navigation aims
# (tests/datasets/independent_datasets_test.py says each).
foreach(case dev_survey_mems dev_survey_rtk dev_outage_90s walk_0827 walk_0827_degraded three_times_the_noise
             smoothed)
  add_test(NAME independent_${case}
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/datasets/independent_datasets_test.py $<TARGET_FILE:seafuse>
                   ${PROJECT_SOURCE_DIR} ${SEAFUSE_SHARED_DATA} ${case})
  set_tests_properties(independent_${case} PROPERTIES TIMEOUT 300)
endforeach()
add_test(NAME evaluate_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/evaluate_test.sh $<TARGET_FILE:seafuse>
         ${PROJECT_SOURCE_DIR})

# End to end through the installed program and the README's commands.
add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/cli_test.sh $<TARGET_FILE:seafuse>)
add_test(NAME out_of_tree_plugin
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/out_of_tree_plugin_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME demo COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/demo_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
add_test(NAME survey_sigkill COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/survey_kill_test.sh $<TARGET_FILE:seafuse>)
add_test(NAME survey_sigterm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/survey_sigterm_test.sh $<TARGET_FILE:seafuse>)
add_test(NAME bus_tools COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/bus_tools_test.sh $<TARGET_FILE:seafuse>)
add_test(NAME import_sonde COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/import_sonde_test.sh $<TARGET_FILE:seafuse>)
add_test(NAME smooth COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/e2e/smooth_test.py $<TARGET_FILE:seafuse>)
add_test(NAME calibrate_timing_recordings
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/e2e/calibrate_timing_test.py $<TARGET_FILE:seafuse>)
# Two vessels, the shore collector and a throwaway PostgreSQL/PostGIS server; the
# collector killed, the database crashed and the radio cut mid-survey (as root, in
# a network namespace of its own).
add_test(NAME collect COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/e2e/collect_test.py $<TARGET_FILE:seafuse>)
set_tests_properties(cli out_of_tree_plugin demo survey_sigkill survey_sigterm bus_tools import_sonde smooth
                     calibrate_timing_recordings collect PROPERTIES TIMEOUT 300)
# The demo replays at 20× real time on domain 42; run it alone so the
# loopback-only DDS it uses is quiet.
set_tests_properties(demo PROPERTIES RUN_SERIAL TRUE)
