# Faults injected into a running vessel, end to end through the runtime, with
# real pseudo-terminals, sockets and processes (issue 6).
add_library(sf_live_vessel STATIC live_survey.cpp live_vessel.cpp)
target_include_directories(sf_live_vessel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sf_live_vessel PUBLIC sf_test_support seafuse_runtime seafuse_sim util)
target_compile_definitions(sf_live_vessel PRIVATE SF_SEAFUSE="$<TARGET_FILE:seafuse>")

# Real time: the longest (a 60 s GPS outage inside a 90 s survey) runs ~95 s.
sf_test(test_faults device_faults_test.cpp navigation_faults_test.cpp
        load_faults_test.cpp output_faults_test.cpp clock_step_test.cpp LINK sf_live_vessel TIMEOUT 300)
add_dependencies(test_faults seafuse topcon_gps microstrain_gx2 nmea_compass ysi_sonde gps_ins_ekf)
