# The speed-log plugin, written against the installed SDK only (sf/ headers,
# seafuse::sdk): it builds the same in the seafuse tree and out of it,
#
#   cmake -S plugins/sensors/nmea_speed_log -B build -DCMAKE_PREFIX_PATH=<seafuse prefix>
cmake_minimum_required(VERSION 3.25)
project(nmea_speed_log LANGUAGES CXX)

if(NOT TARGET seafuse::sdk)
  find_package(seafuse REQUIRED)
endif()

# The parser is a library of its own so its tests need no plugin loading.
add_library(sf_speed_log_parser STATIC speed_log_config.cpp nmea_speed_log_parser.cpp)
target_include_directories(sf_speed_log_parser PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sf_speed_log_parser PUBLIC seafuse::sdk)
set_target_properties(sf_speed_log_parser PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden)
target_compile_features(sf_speed_log_parser PUBLIC cxx_std_20)

seafuse_add_plugin(nmea_speed_log SOURCES nmea_speed_log_plugin.cpp LINK sf_speed_log_parser)

if(BUILD_TESTING AND COMMAND sf_test)
  sf_test(test_nmea_speed_log tests/speed_log_parser_test.cpp LINK sf_speed_log_parser)
endif()
