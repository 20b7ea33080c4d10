# dtf_nets: the neural networks (template field, detector, pose), the only code that includes
# libtorch. A precompiled header keeps each file's compile time reasonable (torch.h is heavy).
file(GLOB DTF_NETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(dtf_nets STATIC ${DTF_NETS_SOURCES})
target_include_directories(dtf_nets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dtf_nets PUBLIC dtf_core ${TORCH_LIBRARIES})
target_precompile_headers(dtf_nets PRIVATE <torch/torch.h>)
target_compile_options(dtf_nets PRIVATE -Wall)
