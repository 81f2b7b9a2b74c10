# seafuse_add_plugin(<name> SOURCES <file>... [LINK <target>...])
#
# Builds a seafuse plugin: a MODULE library named exactly <name>.so (the name a
# vessel file gives as `plugin: <name>`), linked against the SDK. In the seafuse
# tree it lands in the build's plugin folder and installs beside the runtime's
# plugins; out of tree (after find_package(seafuse)) it builds into the
# project's own build folder and installs into <prefix>/lib/seafuse/plugins.
function(seafuse_add_plugin name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LINK")
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "seafuse_add_plugin(${name}): SOURCES is required")
  endif()
  add_library(${name} MODULE ${arg_SOURCES})
  # The list of plugins a project builds (in tree: the `programs` target's).
  set_property(GLOBAL APPEND PROPERTY SEAFUSE_PLUGINS ${name})
  target_link_libraries(${name} PRIVATE seafuse::sdk ${arg_LINK})
  set_target_properties(${name} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                                           VISIBILITY_INLINES_HIDDEN ON)
  target_compile_features(${name} PRIVATE cxx_std_20)
  if(DEFINED SEAFUSE_PLUGIN_OUTPUT_DIR)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${SEAFUSE_PLUGIN_OUTPUT_DIR}")
  endif()
  if(DEFINED SEAFUSE_PLUGIN_INSTALL_DIR)
    install(TARGETS ${name} LIBRARY DESTINATION "${SEAFUSE_PLUGIN_INSTALL_DIR}")
  else()
    install(TARGETS ${name} LIBRARY DESTINATION "lib/seafuse/plugins")
  endif()
endfunction()
