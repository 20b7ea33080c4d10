// Compiles Dear ImGui's GLFW platform backend (Debian ships it as a source file); it feeds the
// window's input to ImGui and needs no OpenGL function itself.
#define GLFW_INCLUDE_NONE
#include "imgui_impl_glfw.cpp"
