# dtf_render: OpenGL drawing (meshes, point clouds, boxes, ImGui) into an offscreen EGL or OSMesa
# context or a GLFW window. Depends on dtf_core only.
# All GL calls go through function pointers loaded from the current context (render/gl_api.h), so
# neither libGL/libOpenGL nor libOSMesa is linked (OSMesa is dlopen'ed as the fallback).
file(GLOB DTF_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB DTF_SHADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
dtf_embed_shaders(DTF_EMBEDDED_SHADERS ${DTF_SHADERS})
add_library(dtf_render STATIC ${DTF_RENDER_SOURCES} ${DTF_EMBEDDED_SHADERS})
target_include_directories(dtf_render PUBLIC ${PROJECT_SOURCE_DIR})
# Dear ImGui's OpenGL3 renderer backend is compiled from Debian's example sources
# (imgui_opengl3_backend.cpp includes it, without our warnings). The GLFW platform side is the
# project's own (imgui_glfw_backend.cpp: its input queue keeps every key press at any frame rate).
set(DTF_IMGUI_BACKEND_SOURCES /usr/share/doc/libimgui-dev/examples/backends)
target_include_directories(dtf_render PUBLIC /usr/include/imgui/backends PRIVATE ${DTF_IMGUI_BACKEND_SOURCES})
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/imgui_opengl3_backend.cpp PROPERTIES COMPILE_OPTIONS "-w")
target_link_libraries(dtf_render
  PUBLIC dtf_core glfw PkgConfig::IMGUI
  PRIVATE OpenGL::EGL ${CMAKE_DL_LIBS})
target_compile_options(dtf_render PRIVATE -Wall -Wextra)
