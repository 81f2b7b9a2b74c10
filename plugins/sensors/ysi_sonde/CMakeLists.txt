# The parsers (and the plugin class that wraps them) are a static library of their
# own so tests can use them without loading the module; the module adds only the
# export macro.
add_library(sf_ysi_parser STATIC
  lagged_sample_emitter.cpp
  sdi12_session.cpp
  six_series_fields.cpp
  six_series_parser.cpp
  text_decoder.cpp
  ysi_columns.cpp
  ysi_config.cpp
  ysi_line_tally.cpp
  ysi_sonde_plugin.cpp
  ysi_text.cpp
  ysi_timestamps.cpp
)
target_include_directories(sf_ysi_parser PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sf_ysi_parser PUBLIC seafuse::sdk)

seafuse_add_plugin(ysi_sonde SOURCES ysi_sonde_export.cpp LINK sf_ysi_parser)

if(BUILD_TESTING)
  # seafuse_sim for the test that reads the simulator's YSI writer back.
  sf_test(test_ysi_sonde
          tests/ysi_sonde_test.cpp
          tests/ysi_config_test.cpp
          tests/ysi_sdi12_test.cpp
          tests/ysi_writer_round_trip_test.cpp
          tests/ysi_files_test.cpp
          tests/ysi_units_test.cpp
          tests/text_decoder_test.cpp
          LINK sf_ysi_parser seafuse_sim)
  target_compile_definitions(test_ysi_sonde PRIVATE
                             YSI_TEST_FILES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tests/files")
endif()
