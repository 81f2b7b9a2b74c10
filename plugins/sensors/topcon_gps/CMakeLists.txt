# The parser is a static library of its own so tests can use it without the plugin.
add_library(sf_nmea_gps_parser STATIC fix_epoch.cpp nmea_gps_parser.cpp nmea_sentences.cpp)
target_include_directories(sf_nmea_gps_parser PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sf_nmea_gps_parser PUBLIC seafuse::sdk)

seafuse_add_plugin(topcon_gps SOURCES topcon_gps_plugin.cpp LINK sf_nmea_gps_parser)
