add_executable(seafuse seafuse/main.cpp seafuse/commands.cpp seafuse/bus_commands.cpp)
target_link_libraries(seafuse PRIVATE seafuse_runtime seafuse_tools seafuse_sim CLI11::CLI11)
target_compile_definitions(seafuse PRIVATE SEAFUSE_VERSION="${PROJECT_VERSION}")
# The plugins are loaded at run time, but building the program builds every
# in-tree plugin (plugins/ is configured first: the list is complete here).
get_property(in_tree_plugins GLOBAL PROPERTY SEAFUSE_PLUGINS)
add_dependencies(seafuse ${in_tree_plugins})
install(TARGETS seafuse RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
