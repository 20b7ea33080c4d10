# dtf_core: geometry, evaluation protocol, file formats, the procedural data generator and the
# libtorch-free field evaluator (core/field).
# No OpenGL and no libtorch here (those are dtf_render and dtf_nets, in render/ and nets/).
# Sources are globbed per concern folder so that a new one-concept file needs no edit here.
file(GLOB DTF_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/geometry/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/eval/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/data/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/field/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/detection/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/samples/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/nocs/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/training/*.cpp)
add_library(dtf_core STATIC ${DTF_CORE_SOURCES})
target_include_directories(dtf_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dtf_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json ${OpenCV_LIBS} Threads::Threads
  PRIVATE OpenMeshCore OpenMeshTools TinyGLTF::TinyGLTF nanoflann::nanoflann)
target_compile_options(dtf_core PRIVATE -Wall -Wextra)
