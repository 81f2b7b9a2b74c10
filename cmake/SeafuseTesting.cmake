# Test helpers, available to every folder (plugins keep their tests beside them).
find_package(GTest REQUIRED)
include(GoogleTest)

# Datasets seafuse did not make (an independent INS simulator's surveys, a real
# walk): beside the repository, where CI has them too.
set(SEAFUSE_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder of the independent datasets the navigation tests run on")

# sf_test(<name> <source>... [LINK <target>...] [TIMEOUT <s>]): one GoogleTest
# binary; each test case is registered with CTest on its own (so `ctest -j`
# spreads them), each allowed TIMEOUT seconds (default 120).
function(sf_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "TIMEOUT" "LINK")
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 120)
  endif()
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  set_target_properties(${name} PROPERTIES UNITY_BUILD OFF)
  target_link_libraries(${name} PRIVATE sf_test_support ${arg_LINK})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT ${arg_TIMEOUT})
endfunction()
