# The two programs: `dtf` (command line, one file per subcommand in cli/) and `dtf-viewer` (GUI).
# Both read the flags they share from options/ (header-only).
# The subcommands are an object library (every file but main.cpp, each registering itself when
# linked in) so that tests/app can parse their command lines.
file(GLOB DTF_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(REMOVE_ITEM DTF_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
add_library(dtf_cli OBJECT ${DTF_CLI_SOURCES})
target_link_libraries(dtf_cli PUBLIC dtf_nets dtf_render dtf_core CLI11::CLI11)
target_compile_options(dtf_cli PRIVATE -Wall -Wextra)
add_executable(dtf ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
target_link_libraries(dtf PRIVATE dtf_cli)
target_compile_options(dtf PRIVATE -Wall -Wextra)

# The viewer is a library (everything but main.cpp) so tests/app can step its frame loop headless.
file(GLOB DTF_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp)
list(REMOVE_ITEM DTF_VIEWER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/viewer/main.cpp)
add_library(dtf_viewer STATIC ${DTF_VIEWER_SOURCES})
target_link_libraries(dtf_viewer PUBLIC dtf_nets dtf_render dtf_core CLI11::CLI11)
target_compile_options(dtf_viewer PRIVATE -Wall -Wextra)
add_executable(dtf-viewer ${CMAKE_CURRENT_SOURCE_DIR}/viewer/main.cpp)
target_link_libraries(dtf-viewer PRIVATE dtf_viewer CLI11::CLI11)
target_compile_options(dtf-viewer PRIVATE -Wall -Wextra)
