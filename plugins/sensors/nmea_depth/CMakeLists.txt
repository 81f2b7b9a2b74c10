# The echo-sounder plugin, written against the installed SDK only (sf/ headers,
# seafuse::sdk): it builds the same in the seafuse tree and out of it,
#
#   cmake -S plugins/sensors/nmea_depth -B build -DCMAKE_PREFIX_PATH=<seafuse prefix>
#
# which tests/e2e/out_of_tree_plugin_test.sh does.
cmake_minimum_required(VERSION 3.25)
project(nmea_depth LANGUAGES CXX)

if(NOT TARGET seafuse::sdk)
  find_package(seafuse REQUIRED)
endif()

# The parser is a library of its own so its tests need no plugin loading.
add_library(sf_depth_parser STATIC depth_config.cpp nmea_depth_parser.cpp)
target_include_directories(sf_depth_parser PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sf_depth_parser PUBLIC seafuse::sdk)
set_target_properties(sf_depth_parser PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden)
target_compile_features(sf_depth_parser PUBLIC cxx_std_20)

seafuse_add_plugin(nmea_depth SOURCES nmea_depth_plugin.cpp LINK sf_depth_parser)

if(BUILD_TESTING AND COMMAND sf_test)
  sf_test(test_nmea_depth tests/depth_parser_test.cpp LINK sf_depth_parser)
endif()
