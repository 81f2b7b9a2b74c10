# The SDK: what a plugin author links against. Depends on Eigen, yaml-cpp and the
# standard library only.
add_library(seafuse_sdk SHARED
  sdk/chi_square.cpp
  sdk/config_error.cpp
  sdk/device_clock.cpp
  sdk/fused_state.cpp
  sdk/geodesy.cpp
  sdk/geoid.cpp
  sdk/iho_s44.cpp
  sdk/measurement.cpp
  sdk/mounting.cpp
  sdk/nmea.cpp
  sdk/params.cpp
  sdk/time.cpp
  sdk/validate.cpp
)
add_library(seafuse::sdk ALIAS seafuse_sdk)
target_include_directories(seafuse_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(seafuse_sdk PUBLIC Eigen3::Eigen yaml-cpp)
target_compile_features(seafuse_sdk PUBLIC cxx_std_20)
# The SDK's symbols are its interface: export them all.
set_target_properties(seafuse_sdk PROPERTIES
  CXX_VISIBILITY_PRESET default VISIBILITY_INLINES_HIDDEN OFF
  EXPORT_NAME sdk VERSION ${PROJECT_VERSION} SOVERSION 1)

# The libraries below show the architecture (docs/architecture.md, "Libraries"):
#   pipeline ← output ← dds, survey;  pipeline ← evaluation;
#   runtime (the `run` command) ← pipeline, dds, survey, evaluation;
#   tools (the other commands) and sim ← what they use; nothing links tools.
# Each folder under core/ is one include root: "config/…" is core/pipeline/config/….

# Sources to filters: the vessel file, the plugin loader, transports, the
# time-ordered queue, sensor and filter channels, and the Pipeline that joins them.
add_library(seafuse_pipeline STATIC
  pipeline/config/dds_config.cpp
  pipeline/config/dds_security_config.cpp
  pipeline/config/security_files.cpp
  pipeline/config/vessel_config.cpp
  pipeline/plugins/plugin_loader.cpp
  pipeline/queue/measurement_queue.cpp
  pipeline/transport/capture_file.cpp
  pipeline/transport/replay_transport.cpp
  pipeline/transport/serial_transport.cpp
  pipeline/transport/tcp_transport.cpp
  pipeline/transport/transport.cpp
  pipeline/transport/udp_transport.cpp
  pipeline/fusion/capture_replay.cpp
  pipeline/fusion/filter_channel.cpp
  pipeline/fusion/filter_factory.cpp
  pipeline/fusion/pipeline.cpp
  pipeline/fusion/replay_driver.cpp
  pipeline/fusion/sensor_channel.cpp
)
target_include_directories(seafuse_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/pipeline)
# OpenSSL checks the DDS-Security files when the vessel file is read (config/security_files.cpp).
find_package(OpenSSL REQUIRED)
target_link_libraries(seafuse_pipeline PRIVATE OpenSSL::Crypto)
target_link_libraries(seafuse_pipeline PUBLIC
  seafuse::sdk spdlog::spdlog Boost::headers Boost::filesystem Threads::Threads ${CMAKE_DL_LIBS})

# What fusion hands on: the Output interface, its thread (AsyncOutput), the state
# files and their selection, the JSON form of every type.
add_library(seafuse_output STATIC
  outputs/output/async_output.cpp
  outputs/output/csv_state_output.cpp
  outputs/output/georeferenced_sample.cpp
  outputs/output/output_set.cpp
  outputs/output/state_interpolation.cpp
  outputs/json/json_conversion.cpp
)
target_include_directories(seafuse_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/outputs)
target_link_libraries(seafuse_output PUBLIC seafuse_pipeline nlohmann_json::nlohmann_json)

# DDS: participants and links, every topic's writer and reader, the ROS 2 types.
add_library(seafuse_dds STATIC
  outputs/dds/dds_outputs.cpp
  outputs/dds/fused_state_topic.cpp
  outputs/dds/measurement_topics.cpp
  outputs/dds/participant.cpp
  outputs/dds/participant_links.cpp
  outputs/dds/ros2_messages.cpp
  outputs/dds/security.cpp
  outputs/dds/topic.cpp
  outputs/dds/water_quality_topic.cpp
)
target_link_libraries(seafuse_dds PUBLIC seafuse_output seafuse_idl)

# The survey database (GeoPackage through GDAL) and the georeferencer.
add_library(seafuse_survey STATIC
  outputs/survey/clock_offset.cpp
  outputs/survey/sample_georeferencer.cpp
  outputs/survey/survey_database.cpp
  outputs/survey/survey_output.cpp
  outputs/survey/survey_placement.cpp
)
target_link_libraries(seafuse_survey PUBLIC seafuse_output GDAL::GDAL)

# Scoring against a truth trajectory (outputs.truth, `seafuse evaluate`).
add_library(seafuse_evaluation STATIC
  outputs/evaluation/accuracy_table.cpp
  outputs/evaluation/csv_reader.cpp
  outputs/evaluation/csv_table.cpp
  outputs/evaluation/scoring_windows.cpp
  outputs/evaluation/truth_evaluator.cpp
  outputs/evaluation/truth_trajectory.cpp
)
target_include_directories(seafuse_evaluation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/outputs)
target_link_libraries(seafuse_evaluation PUBLIC seafuse_pipeline)

# The runtime of `seafuse run`: builds a vessel's parts, runs them, reports.
add_library(seafuse_runtime STATIC
  runtime/run/dds_input.cpp
  runtime/run/diagnostics.cpp
  runtime/run/diagnostics_publisher.cpp
  runtime/run/runtime.cpp
  runtime/run/sensor_rate_log.cpp
  runtime/run/host_clock_watch.cpp
)
target_include_directories(seafuse_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/runtime)
target_link_libraries(seafuse_runtime PUBLIC seafuse_pipeline seafuse_dds seafuse_survey seafuse_evaluation)

# `seafuse evaluate` and the dataset reader: kept apart from DDS and GDAL, so that
# the program runs evaluate without loading them (apps/seafuse/main.cpp).
add_library(seafuse_evaluate STATIC
  tools/cli/evaluate.cpp
  tools/cli/logging.cpp
  tools/dataset/dataset_reader.cpp
  tools/smooth/smoothed_scoring.cpp
  tools/smooth/smoothed_states.cpp
)
target_include_directories(seafuse_evaluate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(seafuse_evaluate PUBLIC seafuse_output seafuse_evaluation sf_gps_ins_math)

# `seafuse calibrate`: Allan deviation and noise-term fits (imu), time shifts
# between sensors (timing).
add_library(seafuse_calibrate STATIC
  tools/calibrate/allan_deviation.cpp
  tools/calibrate/imu_calibration.cpp
  tools/calibrate/noise_fit.cpp
  tools/calibrate/time_shift.cpp
  tools/calibrate/timing_calibration.cpp
)
target_include_directories(seafuse_calibrate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(seafuse_calibrate PUBLIC seafuse_evaluate fmt::fmt)

# The other commands: decode, import-sonde, the bus tools, report.
add_library(seafuse_tools STATIC
  tools/cli/bus_tools.cpp
  tools/cli/decode.cpp
  tools/cli/echo.cpp
  tools/cli/imu_capture.cpp
  tools/cli/recordings.cpp
  tools/cli/timing_recordings.cpp
  tools/cli/import_sonde.cpp
  tools/cli/topic_catalog.cpp
  tools/report/fleet_survey_data.cpp
  tools/report/survey_data.cpp
  tools/report/survey_lines.cpp
  tools/report/survey_report.cpp
  tools/smooth/smooth_survey.cpp
)
target_include_directories(seafuse_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(seafuse_tools PUBLIC seafuse_evaluate seafuse_pipeline seafuse_dds seafuse_survey
                      seafuse_calibrate seafuse_runtime)

# `seafuse collect`: the shore station's collector into PostgreSQL/PostGIS, through
# libpq (its upserts and transactions: docs/fleet.md says why not GDAL's driver).
add_library(seafuse_collect STATIC
  tools/collect/fleet_collector.cpp
  tools/collect/fleet_database.cpp
  tools/collect/fleet_rows.cpp
  tools/collect/fleet_schema.cpp
  tools/collect/pg_connection.cpp
  tools/collect/shore_config.cpp
  tools/collect/survey_backfill.cpp
)
target_include_directories(seafuse_collect PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(seafuse_collect PUBLIC seafuse_pipeline seafuse_dds seafuse_survey PostgreSQL::PostgreSQL)

# The simulator behind `seafuse sim`, also used by tests to make their data.
add_library(seafuse_sim STATIC
  tools/sim/compass_writer.cpp
  tools/sim/flicker_noise.cpp
  tools/sim/gx2_writer.cpp
  tools/sim/imu_error_model.cpp
  tools/sim/lawnmower_trajectory.cpp
  tools/sim/nmea_writer.cpp
  tools/sim/survey_scenario.cpp
  tools/sim/survey_simulator.cpp
  tools/sim/vessel_motion.cpp
  tools/sim/ysi_writer.cpp
)
target_include_directories(seafuse_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(seafuse_sim PUBLIC seafuse_pipeline fmt::fmt)
