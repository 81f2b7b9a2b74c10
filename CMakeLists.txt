cmake_minimum_required(VERSION 3.25)
project(seafuse VERSION 0.1.0 DESCRIPTION "Sensor fusion for autonomous survey vessels" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
# The build tree mirrors the install layout, so the runtime finds its plugins at
# ../lib/seafuse/plugins relative to itself in both.
set(SEAFUSE_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/seafuse/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(SEAFUSE_PLUGIN_OUTPUT_DIR "${PROJECT_BINARY_DIR}/${SEAFUSE_PLUGIN_INSTALL_DIR}")

add_compile_options(-Wall -Wextra -Wpedantic)
# scripts/test-sanitizers: the whole suite under AddressSanitizer and
# UndefinedBehaviorSanitizer; any report fails the test that triggered it.
option(SEAFUSE_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(SEAFUSE_SANITIZE)
  # -O1: the sanitizers' advice; stacks stay readable and the build is quicker.
  # -g1: line tables only, all a sanitizer's stack trace needs (function, file:line);
  # the full -g cost a third more compile time (error_state_kf.cpp: 94 s → 64 s).
  # Debug in build/ (RelWithDebInfo) keeps the full debug information.
  add_compile_options(-O1 -g1 -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# Installed binaries find the SDK library relative to themselves.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(GDAL 3.6 REQUIRED CONFIG)
find_package(PostgreSQL REQUIRED)  # libpq: the fleet collector (seafuse collect)
find_package(Threads REQUIRED)

include(cmake/SeafusePlugin.cmake)

# Unity builds: each library's sources compile in batches of 8, so the standard
# library, Eigen, Fast DDS and spdlog headers are parsed once per batch rather
# than once per file. Parsing was half of every file's compile time: the program
# and the plugins build cold in 166 s instead of 312 s on 2 cores (Release, no
# ccache). Tests and benchmarks compile file by file (sf_test, bench/), so that a
# change to one test rebuilds one test. OFF gives the classic build, which a
# change to one library file rebuilds faster.
option(SEAFUSE_UNITY_BUILD "Compile the libraries, plugins and program in unity batches" ON)
set(CMAKE_UNITY_BUILD ${SEAFUSE_UNITY_BUILD})

include(CTest)
if(BUILD_TESTING)
  include(cmake/SeafuseTesting.cmake)
endif()

add_subdirectory(idl)
add_subdirectory(core)
if(BUILD_TESTING)
  add_subdirectory(tests/support)
endif()
add_subdirectory(plugins)
add_subdirectory(apps)
# What a user runs — the program and every in-tree plugin, no test, no benchmark:
# scripts/demo builds only this.
get_property(seafuse_plugins GLOBAL PROPERTY SEAFUSE_PLUGINS)
add_custom_target(programs)
add_dependencies(programs seafuse ${seafuse_plugins})
set(CMAKE_UNITY_BUILD OFF)
add_subdirectory(bench)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

include(cmake/Install.cmake)
