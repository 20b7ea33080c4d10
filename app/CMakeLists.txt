# The two programs: `dtf` (command line, one file per subcommand in cli/) and `dtf-viewer` (GUI).
file(GLOB DTF_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(dtf ${DTF_CLI_SOURCES})
target_link_libraries(dtf PRIVATE dtf_nets dtf_render dtf_core CLI11::CLI11)
target_compile_options(dtf PRIVATE -Wall -Wextra)

file(GLOB DTF_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp)
add_executable(dtf-viewer ${DTF_VIEWER_SOURCES})
target_link_libraries(dtf-viewer PRIVATE dtf_nets dtf_render dtf_core CLI11::CLI11)
target_compile_options(dtf-viewer PRIVATE -Wall -Wextra)
