# DTF-Net: category-level 6D pose and shape with a deformable template field.
# Targets, with one direction of dependency:
#   dtf_core   (core/, no GL, no libtorch)   <- dtf_nets (nets/, the only libtorch code)
#   dtf_core   <- dtf_render (render/, OpenGL: EGL, OSMesa, GLFW)
#   dtf (command line) and dtf-viewer (GUI) in app/ use all three.
cmake_minimum_required(VERSION 3.25)
project(dtf_net LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(DTF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DTF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DTF_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; see scripts/fuzz.sh)" OFF)
if(DTF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DTF_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # Coverage instrumentation for everything the fuzz targets link; they add -fsanitize=fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(Dependencies)
include(EmbedShaders)

add_subdirectory(core)
add_subdirectory(nets)
add_subdirectory(render)
add_subdirectory(app)

# `cmake --install build --prefix P`: P/bin/dtf, P/bin/dtf-viewer and P/share/dtf/assets, the
# layout in which both programs find the shipped models and demo frames (core/common/shipped_assets.h).
# Fixed folder names, not GNUInstallDirs', so that the programs' search (EXE/../share/dtf/assets)
# matches whatever the prefix.
install(TARGETS dtf dtf-viewer RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION share/dtf/assets)
if(DTF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
