# Cross-vendor checks: clients written with Eclipse Cyclone DDS, with types
# compiled from our IDL by Cyclone's idlc (the same files fastddsgen compiles).
find_package(CycloneDDS REQUIRED)
enable_language(C)

idlc_generate(TARGET seafuse_cyclone_types FILES
  ${PROJECT_SOURCE_DIR}/idl/FusedState.idl ${PROJECT_SOURCE_DIR}/idl/WaterQualitySample.idl
  ${PROJECT_SOURCE_DIR}/idl/Measurements.idl ${PROJECT_SOURCE_DIR}/idl/Ros2Messages.idl)
add_executable(cyclone_echo cyclone_echo.c)
target_link_libraries(cyclone_echo PRIVATE seafuse_cyclone_types CycloneDDS::ddsc)
add_executable(cyclone_gnss_pub cyclone_gnss_pub.c)
target_link_libraries(cyclone_gnss_pub PRIVATE seafuse_cyclone_types CycloneDDS::ddsc)

sf_test(test_interop cyclone_interop_test.cpp ros2_mirror_test.cpp dds_input_test.cpp LINK seafuse_runtime)
target_compile_definitions(test_interop PRIVATE SF_CYCLONE_ECHO="$<TARGET_FILE:cyclone_echo>"
                                               SF_CYCLONE_GNSS_PUB="$<TARGET_FILE:cyclone_gnss_pub>")
add_dependencies(test_interop cyclone_echo cyclone_gnss_pub topcon_gps linear_kf)
