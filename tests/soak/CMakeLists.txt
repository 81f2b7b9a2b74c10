# The soak (issue 17): seafuse_soak runs a live vessel with faults on a schedule
# and judges its memory, descriptors and recovery. scripts/soak runs it for
# hours; here the slope fit it judges by has its test.
add_library(sf_soak_report STATIC soak_report.cpp)
target_link_libraries(sf_soak_report PUBLIC fmt::fmt)

add_executable(seafuse_soak soak_main.cpp)
target_link_libraries(seafuse_soak PRIVATE sf_soak_report sf_live_vessel CLI11::CLI11)
add_dependencies(seafuse_soak seafuse topcon_gps microstrain_gx2 nmea_compass ysi_sonde gps_ins_ekf)

sf_test(test_soak soak_report_test.cpp LINK sf_soak_report)

# The 3-minute soak of scripts/test: the runtime in the test's process, whose heap in
# use is exact (allocated and not freed; under AddressSanitizer too), without the
# survey and the truth scoring (SQLite's page cache and the 120 s truth window fill
# for minutes: warm-ups, not leaks), with every fault of the schedule once a minute.
# The bound is the fitted slope's own 3 standard errors above 1 MiB/h, not the long
# soak's 0.5: after a 60 s warm-up, the few KiB a subscriber leaves on each join
# (measured: 3–7 KiB) alone make 0.3–0.4 MiB/h over two minutes. A leak of 3 bytes per
# state (100 Hz) is 1 MiB/h; the run also fails on a descriptor leak, an unplug not
# reconnected, or a sensor not ok at the end.
add_test(NAME soak_3min
         COMMAND seafuse_soak --in-process --minutes 3 --sample-s 5 --cycle-s 60 --warmup-s 60 --no-survey
                 --no-truth --aim 1.0 --out ${CMAKE_CURRENT_BINARY_DIR}/soak-3min)
# COST: started first, so its 3 minutes overlap the rest of the suite.
set_tests_properties(soak_3min PROPERTIES TIMEOUT 420 LABELS soak COST 1000)
