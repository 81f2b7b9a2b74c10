# The program: evaluate built in, every other command in a library it loads
# when asked for (seafuse/main.cpp says why).
# evaluate's command line is in both (evaluate_command.cpp says why), compiled once.
add_library(seafuse_evaluate_command OBJECT seafuse/evaluate_command.cpp)
target_link_libraries(seafuse_evaluate_command PRIVATE seafuse_evaluate CLI11::CLI11)

add_library(seafuse_commands SHARED
  seafuse/commands_main.cpp seafuse/commands.cpp seafuse/bus_commands.cpp seafuse/collect_command.cpp)
target_link_libraries(seafuse_commands PRIVATE seafuse_evaluate_command seafuse_runtime seafuse_tools seafuse_sim
  seafuse_collect CLI11::CLI11)
target_compile_definitions(seafuse_commands PRIVATE SEAFUSE_VERSION="${PROJECT_VERSION}")
set_target_properties(seafuse_commands PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/seafuse"
  INSTALL_RPATH "$ORIGIN/..")

add_executable(seafuse seafuse/main.cpp)
target_link_libraries(seafuse PRIVATE seafuse_evaluate_command seafuse_evaluate CLI11::CLI11 ${CMAKE_DL_LIBS})
# The plugins and the commands are loaded at run time, but building the program
# builds them all (plugins/ is configured first: the list is complete here).
get_property(in_tree_plugins GLOBAL PROPERTY SEAFUSE_PLUGINS)
add_dependencies(seafuse seafuse_commands ${in_tree_plugins})
install(TARGETS seafuse RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS seafuse_commands LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}/seafuse")
