# dtf_render: OpenGL drawing (meshes, point clouds, boxes, ImGui) into an offscreen EGL or OSMesa
# context or a GLFW window. Depends on dtf_core only.
file(GLOB DTF_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB DTF_SHADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
dtf_embed_shaders(DTF_EMBEDDED_SHADERS ${DTF_SHADERS})
add_library(dtf_render STATIC ${DTF_RENDER_SOURCES} ${DTF_EMBEDDED_SHADERS})
target_include_directories(dtf_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dtf_render
  PUBLIC dtf_core OpenGL::OpenGL OpenGL::EGL glfw PkgConfig::IMGUI
  PRIVATE PkgConfig::OSMESA ${CMAKE_DL_LIBS})
target_compile_options(dtf_render PRIVATE -Wall -Wextra)
