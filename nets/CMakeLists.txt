# dtf_nets: the method's networks and the pipeline built from them, the only code that includes
# libtorch. One folder per concern (docs/ARCHITECTURE.md has the order in which they may include
# each other; tests/layers.cmake checks it). A precompiled header keeps each file's compile time
# reasonable (torch.h is heavy).
file(GLOB DTF_NETS_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/distributed/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/training/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pointnet/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/field/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/detector/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/classifier/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pose/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/*.cpp)
add_library(dtf_nets STATIC ${DTF_NETS_SOURCES})
target_include_directories(dtf_nets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dtf_nets PUBLIC dtf_core ${TORCH_LIBRARIES})
target_precompile_headers(dtf_nets PRIVATE <torch/torch.h>)
target_compile_options(dtf_nets PRIVATE -Wall)
