# Cross-vendor checks: clients written with Eclipse Cyclone DDS, with types
# compiled from our IDL by Cyclone's idlc (the same files fastddsgen compiles).
find_package(CycloneDDS REQUIRED)
enable_language(C)

add_executable(cyclone_echo cyclone_echo.c)
idlc_generate(TARGET seafuse_cyclone_types FILES
  ${PROJECT_SOURCE_DIR}/idl/FusedState.idl ${PROJECT_SOURCE_DIR}/idl/WaterQualitySample.idl)
target_link_libraries(cyclone_echo PRIVATE seafuse_cyclone_types CycloneDDS::ddsc)

sf_test(test_interop cyclone_interop_test.cpp LINK seafuse_runtime)
target_compile_definitions(test_interop PRIVATE SF_CYCLONE_ECHO="$<TARGET_FILE:cyclone_echo>")
add_dependencies(test_interop cyclone_echo)
