# The SDK: what a plugin author links against. Depends on Eigen, yaml-cpp and the
# standard library only.
add_library(seafuse_sdk SHARED
  src/sdk/chi_square.cpp
  src/sdk/config_error.cpp
  src/sdk/device_clock.cpp
  src/sdk/fused_state.cpp
  src/sdk/geodesy.cpp
  src/sdk/geoid.cpp
  src/sdk/measurement.cpp
  src/sdk/mounting.cpp
  src/sdk/nmea.cpp
  src/sdk/params.cpp
  src/sdk/time.cpp
  src/sdk/validate.cpp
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

# The runtime: config loading, plugin loading, transports, the queue, outputs.
add_library(seafuse_runtime STATIC
  src/cli/bus_tools.cpp
  src/cli/decode.cpp
  src/cli/import_sonde.cpp
  src/cli/echo.cpp
  src/cli/evaluate.cpp
  src/cli/logging.cpp
  src/cli/topic_catalog.cpp
  src/config/dds_config.cpp
  src/config/dds_security_config.cpp
  src/config/vessel_config.cpp
  src/dataset/csv_table.cpp
  src/dataset/dataset_reader.cpp
  src/dds/fused_state_topic.cpp
  src/dds/measurement_topics.cpp
  src/dds/participant.cpp
  src/dds/participant_links.cpp
  src/dds/ros2_messages.cpp
  src/dds/security.cpp
  src/dds/topic.cpp
  src/dds/water_quality_topic.cpp
  src/evaluation/accuracy_table.cpp
  src/evaluation/scoring_windows.cpp
  src/evaluation/truth_evaluator.cpp
  src/evaluation/truth_trajectory.cpp
  src/json/json_conversion.cpp
  src/output/async_output.cpp
  src/output/csv_state_output.cpp
  src/output/dds_outputs.cpp
  src/output/output_set.cpp
  src/plugins/plugin_loader.cpp
  src/queue/measurement_queue.cpp
  src/report/survey_data.cpp
  src/report/survey_report.cpp
  src/runtime/dds_input.cpp
  src/runtime/capture_replay.cpp
  src/runtime/diagnostics.cpp
  src/runtime/diagnostics_publisher.cpp
  src/runtime/filter_channel.cpp
  src/runtime/filter_factory.cpp
  src/runtime/pipeline.cpp
  src/runtime/replay_driver.cpp
  src/runtime/runtime.cpp
  src/runtime/sensor_channel.cpp
  src/runtime/sensor_rate_log.cpp
  src/survey/clock_offset.cpp
  src/survey/sample_georeferencer.cpp
  src/survey/survey_database.cpp
  src/survey/survey_output.cpp
  src/survey/survey_placement.cpp
  src/transport/capture_file.cpp
  src/transport/replay_transport.cpp
  src/transport/serial_transport.cpp
  src/transport/tcp_transport.cpp
  src/transport/transport.cpp
  src/transport/udp_transport.cpp
)
target_include_directories(seafuse_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
# OpenSSL checks the DDS-Security files before Fast DDS sees them (dds/security.cpp).
find_package(OpenSSL REQUIRED)
target_link_libraries(seafuse_runtime PRIVATE OpenSSL::Crypto)
target_link_libraries(seafuse_runtime PUBLIC
  seafuse::sdk seafuse_idl spdlog::spdlog Boost::headers Boost::filesystem
  nlohmann_json::nlohmann_json GDAL::GDAL Threads::Threads ${CMAKE_DL_LIBS})

# The simulator behind `seafuse sim`, also used by tests to make their data.
add_library(seafuse_sim STATIC
  src/sim/compass_writer.cpp
  src/sim/gx2_writer.cpp
  src/sim/imu_error_model.cpp
  src/sim/lawnmower_trajectory.cpp
  src/sim/nmea_writer.cpp
  src/sim/survey_scenario.cpp
  src/sim/survey_simulator.cpp
  src/sim/vessel_motion.cpp
  src/sim/ysi_writer.cpp
)
target_include_directories(seafuse_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(seafuse_sim PUBLIC seafuse_runtime fmt::fmt)
