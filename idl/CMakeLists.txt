# DDS types: one IDL source of truth, compiled by fastddsgen at build time into
# the build tree (never committed).
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(idl_files FusedState.idl WaterQualitySample.idl Measurements.idl Ros2Messages.idl Diagnostics.idl)
set(gen_dir "${CMAKE_CURRENT_BINARY_DIR}/gen")
set(gen_sources)
foreach(idl IN LISTS idl_files)
  get_filename_component(stem "${idl}" NAME_WE)
  set(outputs "${gen_dir}/${stem}.cxx" "${gen_dir}/${stem}.h"
              "${gen_dir}/${stem}PubSubTypes.cxx" "${gen_dir}/${stem}PubSubTypes.h")
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory "${gen_dir}"
    # No -typeobject: Cyclone DDS rejects Fast DDS's type objects (docs/dds-interoperability.md).
    # -cs: ROS-style member names may equal type names ignoring case.
    COMMAND ${FASTDDSGEN} -replace -cs -d "${gen_dir}" "${CMAKE_CURRENT_SOURCE_DIR}/${idl}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${idl}"
    COMMENT "fastddsgen ${idl}"
    VERBATIM)
  list(APPEND gen_sources "${gen_dir}/${stem}.cxx" "${gen_dir}/${stem}PubSubTypes.cxx")
endforeach()

add_library(seafuse_idl STATIC ${gen_sources})
target_include_directories(seafuse_idl PUBLIC "${gen_dir}")
target_link_libraries(seafuse_idl PUBLIC fastrtps fastcdr)
# Generated code is not ours to warn about.
target_compile_options(seafuse_idl PRIVATE -w)
