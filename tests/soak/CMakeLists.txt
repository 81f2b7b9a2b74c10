# The soak (issue 17): seafuse_soak runs a live vessel with faults on a schedule
# and judges its memory, descriptors and recovery. scripts/soak runs it for
# hours; here the slope fit it judges by has its test.
add_library(sf_soak_report STATIC soak_report.cpp)
target_link_libraries(sf_soak_report PUBLIC fmt::fmt)

add_executable(seafuse_soak soak_main.cpp)
target_link_libraries(seafuse_soak PRIVATE sf_soak_report sf_live_vessel CLI11::CLI11)
add_dependencies(seafuse_soak seafuse topcon_gps microstrain_gx2 nmea_compass ysi_sonde gps_ins_ekf)

sf_test(test_soak soak_report_test.cpp LINK sf_soak_report)

# No soak runs in scripts/test yet: three minutes are still the runtime's
# warm-up (its heap in use grows 10 MiB/h at 1 min, 2.4 MiB/h at 3 min while
# its buffers fill; which ones is not traced yet), so a 3-minute run cannot
# hold a 0.5 MiB/h aim honestly.
