# The GPS/INS EKF: the maths (no I/O) as a library of its own, the plugin as glue.
add_library(sf_gps_ins_math STATIC
  coarse_alignment.cpp
  error_state_kf.cpp
  fault_monitor.cpp
  gps_ins_filter.cpp
  gps_restart.cpp
  initial_state.cpp
  measurement_models.cpp
  navigation_equations.cpp
  noise_scale.cpp
  recent_gps.cpp
  rts_smoother.cpp
  smoothing_record.cpp
  track_monitor.cpp
  vessel_constraints.cpp
  water_current.cpp
)
target_include_directories(sf_gps_ins_math PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sf_gps_ins_math PUBLIC seafuse::sdk)

seafuse_add_plugin(gps_ins_ekf SOURCES gps_ins_ekf_plugin.cpp LINK sf_gps_ins_math)

if(BUILD_TESTING)
  sf_test(test_gps_ins_ekf tests/jacobian_test.cpp tests/propagation_test.cpp tests/track_monitor_test.cpp
          tests/initial_state_test.cpp tests/smoother_maths_test.cpp
          LINK sf_gps_ins_math)
  add_library(sf_gps_ins_scenarios STATIC tests/scenario_runner.cpp)
  target_link_libraries(sf_gps_ins_scenarios PUBLIC sf_gps_ins_math seafuse_sim)
  sf_test(test_gps_ins_scenarios tests/consistency_test.cpp tests/scenarios_test.cpp tests/aiding_paths_test.cpp
          tests/recovery_test.cpp tests/sim_motion_test.cpp tests/vessel_constraints_test.cpp
          tests/smoother_scenarios_test.cpp
          LINK sf_gps_ins_scenarios)
  # ../shared/data beside the repository (CI has it at the same place).
  sf_test(test_gps_ins_independent tests/independent_data_test.cpp LINK sf_gps_ins_math seafuse_runtime)
  target_compile_definitions(test_gps_ins_independent PRIVATE
    SEAFUSE_SHARED_DATA="${SEAFUSE_SHARED_DATA}")
endif()
