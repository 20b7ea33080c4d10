#include "render/imgui_glfw_backend.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cfloat>

namespace dtf::render {
namespace {

// GLFW calls plain functions; the one window's platform is found here.
ImGuiGlfwPlatform* g_platform = nullptr;

struct PreviousCallbacks {
  GLFWkeyfun key = nullptr;
  GLFWcharfun character = nullptr;
  GLFWmousebuttonfun button = nullptr;
  GLFWcursorposfun cursorPos = nullptr;
  GLFWcursorenterfun cursorEnter = nullptr;
  GLFWscrollfun scroll = nullptr;
  GLFWwindowfocusfun focus = nullptr;
} g_previous;

void onKey(GLFWwindow* w, int key, int scancode, int action, int mods) {
  if (g_previous.key) g_previous.key(w, key, scancode, action, mods);
  if (action == GLFW_REPEAT || key < 0 || key >= 512 || !g_platform) return;  // ImGui repeats by itself
  InputEvent e;
  e.kind = InputEvent::Kind::Key;
  e.code = key;
  e.down = action == GLFW_PRESS;
  e.seconds = glfwGetTime();
  g_platform->push(e);
}

void onChar(GLFWwindow* w, unsigned int c) {
  if (g_previous.character) g_previous.character(w, c);
  if (!g_platform) return;
  InputEvent e;
  e.kind = InputEvent::Kind::Char;
  e.code = static_cast<int>(c);
  e.seconds = glfwGetTime();
  g_platform->push(e);
}

void onButton(GLFWwindow* w, int button, int action, int mods) {
  if (g_previous.button) g_previous.button(w, button, action, mods);
  if (button < 0 || button >= 5 || !g_platform) return;
  InputEvent e;
  e.kind = InputEvent::Kind::MouseButton;
  e.code = button;
  e.down = action == GLFW_PRESS;
  e.seconds = glfwGetTime();
  g_platform->push(e);
}

void onCursorPos(GLFWwindow* w, double x, double y) {
  if (g_previous.cursorPos) g_previous.cursorPos(w, x, y);
  if (!g_platform) return;
  InputEvent e;
  e.kind = InputEvent::Kind::MousePos;
  e.x = static_cast<float>(x);
  e.y = static_cast<float>(y);
  e.seconds = glfwGetTime();
  g_platform->push(e);
}

void onCursorEnter(GLFWwindow* w, int entered) {
  if (g_previous.cursorEnter) g_previous.cursorEnter(w, entered);
  if (!g_platform) return;
  InputEvent e;
  e.kind = InputEvent::Kind::MousePos;
  e.seconds = glfwGetTime();
  if (entered) {
    double x = 0, y = 0;
    glfwGetCursorPos(w, &x, &y);
    e.x = static_cast<float>(x);
    e.y = static_cast<float>(y);
  } else {
    e.x = e.y = -FLT_MAX;  // ImGui's "no pointer"
  }
  g_platform->push(e);
}

void onScroll(GLFWwindow* w, double dx, double dy) {
  if (g_previous.scroll) g_previous.scroll(w, dx, dy);
  if (!g_platform) return;
  InputEvent e;
  e.kind = InputEvent::Kind::Scroll;
  e.x = static_cast<float>(dx);
  e.y = static_cast<float>(dy);
  e.seconds = glfwGetTime();
  g_platform->push(e);
}

void onFocus(GLFWwindow* w, int focused) {
  if (g_previous.focus) g_previous.focus(w, focused);
  if (!g_platform) return;
  InputEvent e;
  e.kind = InputEvent::Kind::Focus;
  e.down = focused != 0;
  e.seconds = glfwGetTime();
  g_platform->push(e);
}

const char* getClipboard(void* window) { return glfwGetClipboardString(static_cast<GLFWwindow*>(window)); }
void setClipboard(void* window, const char* text) { glfwSetClipboardString(static_cast<GLFWwindow*>(window), text); }

}  // namespace

ImGuiGlfwPlatform::ImGuiGlfwPlatform(GLFWwindow* window) : window_(window) {
  ImGuiIO& io = ImGui::GetIO();
  io.BackendPlatformName = "dtf_imgui_glfw";
  io.BackendFlags |= ImGuiBackendFlags_HasMouseCursors;
  // ImGui's named keys index io.KeysDown by GLFW key codes, as shortcuts.cpp expects.
  const std::pair<ImGuiKey_, int> keys[] = {
      {ImGuiKey_Tab, GLFW_KEY_TAB},       {ImGuiKey_LeftArrow, GLFW_KEY_LEFT}, {ImGuiKey_RightArrow, GLFW_KEY_RIGHT},
      {ImGuiKey_UpArrow, GLFW_KEY_UP},     {ImGuiKey_DownArrow, GLFW_KEY_DOWN}, {ImGuiKey_PageUp, GLFW_KEY_PAGE_UP},
      {ImGuiKey_PageDown, GLFW_KEY_PAGE_DOWN}, {ImGuiKey_Home, GLFW_KEY_HOME}, {ImGuiKey_End, GLFW_KEY_END},
      {ImGuiKey_Insert, GLFW_KEY_INSERT},  {ImGuiKey_Delete, GLFW_KEY_DELETE}, {ImGuiKey_Backspace, GLFW_KEY_BACKSPACE},
      {ImGuiKey_Space, GLFW_KEY_SPACE},    {ImGuiKey_Enter, GLFW_KEY_ENTER},   {ImGuiKey_Escape, GLFW_KEY_ESCAPE},
      {ImGuiKey_KeyPadEnter, GLFW_KEY_KP_ENTER}, {ImGuiKey_A, GLFW_KEY_A},     {ImGuiKey_C, GLFW_KEY_C},
      {ImGuiKey_V, GLFW_KEY_V},            {ImGuiKey_X, GLFW_KEY_X},           {ImGuiKey_Y, GLFW_KEY_Y},
      {ImGuiKey_Z, GLFW_KEY_Z}};
  for (auto [imguiKey, glfwKey] : keys) io.KeyMap[imguiKey] = glfwKey;
  io.SetClipboardTextFn = setClipboard;
  io.GetClipboardTextFn = getClipboard;
  io.ClipboardUserData = window_;

  // Missing cursor shapes are normal on X11 (GLFW reports an error): silence it while creating.
  GLFWerrorfun previousError = glfwSetErrorCallback(nullptr);
  cursors_[ImGuiMouseCursor_Arrow] = glfwCreateStandardCursor(GLFW_ARROW_CURSOR);
  cursors_[ImGuiMouseCursor_TextInput] = glfwCreateStandardCursor(GLFW_IBEAM_CURSOR);
  cursors_[ImGuiMouseCursor_ResizeNS] = glfwCreateStandardCursor(GLFW_VRESIZE_CURSOR);
  cursors_[ImGuiMouseCursor_ResizeEW] = glfwCreateStandardCursor(GLFW_HRESIZE_CURSOR);
  cursors_[ImGuiMouseCursor_Hand] = glfwCreateStandardCursor(GLFW_HAND_CURSOR);
  glfwSetErrorCallback(previousError);

  g_platform = this;
  g_previous.key = glfwSetKeyCallback(window_, onKey);
  g_previous.character = glfwSetCharCallback(window_, onChar);
  g_previous.button = glfwSetMouseButtonCallback(window_, onButton);
  g_previous.cursorPos = glfwSetCursorPosCallback(window_, onCursorPos);
  g_previous.cursorEnter = glfwSetCursorEnterCallback(window_, onCursorEnter);
  g_previous.scroll = glfwSetScrollCallback(window_, onScroll);
  g_previous.focus = glfwSetWindowFocusCallback(window_, onFocus);
  // A window opening under a still pointer gets no move event until it moves.
  if (glfwGetWindowAttrib(window_, GLFW_HOVERED)) onCursorEnter(window_, 1);
}

ImGuiGlfwPlatform::~ImGuiGlfwPlatform() {
  glfwSetKeyCallback(window_, g_previous.key);
  glfwSetCharCallback(window_, g_previous.character);
  glfwSetMouseButtonCallback(window_, g_previous.button);
  glfwSetCursorPosCallback(window_, g_previous.cursorPos);
  glfwSetCursorEnterCallback(window_, g_previous.cursorEnter);
  glfwSetScrollCallback(window_, g_previous.scroll);
  glfwSetWindowFocusCallback(window_, g_previous.focus);
  g_previous = PreviousCallbacks{};
  g_platform = nullptr;
  for (GLFWcursor* c : cursors_)
    if (c) glfwDestroyCursor(c);
  ImGuiIO& io = ImGui::GetIO();
  io.BackendPlatformName = nullptr;
}

void ImGuiGlfwPlatform::push(const InputEvent& event) { queue_.push(event); }

void ImGuiGlfwPlatform::apply(const InputEvent& e) {
  ImGuiIO& io = ImGui::GetIO();
  switch (e.kind) {
    case InputEvent::Kind::Key:
      io.KeysDown[e.code] = e.down;
      io.KeyCtrl = io.KeysDown[GLFW_KEY_LEFT_CONTROL] || io.KeysDown[GLFW_KEY_RIGHT_CONTROL];
      io.KeyShift = io.KeysDown[GLFW_KEY_LEFT_SHIFT] || io.KeysDown[GLFW_KEY_RIGHT_SHIFT];
      io.KeyAlt = io.KeysDown[GLFW_KEY_LEFT_ALT] || io.KeysDown[GLFW_KEY_RIGHT_ALT];
      io.KeySuper = io.KeysDown[GLFW_KEY_LEFT_SUPER] || io.KeysDown[GLFW_KEY_RIGHT_SUPER];
      break;
    case InputEvent::Kind::Char:
      io.AddInputCharacter(static_cast<unsigned int>(e.code));
      break;
    case InputEvent::Kind::MouseButton:
      io.MouseDown[e.code] = e.down;
      break;
    case InputEvent::Kind::MousePos:
      io.MousePos = ImVec2(e.x, e.y);
      break;
    case InputEvent::Kind::Scroll:
      io.MouseWheelH += e.x;
      io.MouseWheel += e.y;
      break;
    case InputEvent::Kind::Focus:
      io.AddFocusEvent(e.down);
      break;
  }
}

void ImGuiGlfwPlatform::newFrame() {
  ImGuiIO& io = ImGui::GetIO();
  int w = 0, h = 0, fw = 0, fh = 0;
  glfwGetWindowSize(window_, &w, &h);
  glfwGetFramebufferSize(window_, &fw, &fh);
  io.DisplaySize = ImVec2(static_cast<float>(w), static_cast<float>(h));
  if (w > 0 && h > 0) io.DisplayFramebufferScale = ImVec2(static_cast<float>(fw) / w, static_cast<float>(fh) / h);
  const double now = glfwGetTime();
  io.DeltaTime = time_ > 0 && now > time_ ? static_cast<float>(now - time_) : 1.f / 60.f;
  time_ = now;
  fed_ = queue_.takeFrame();
  for (const InputEvent& e : fed_) apply(e);
  updateCursorShape();
}

void ImGuiGlfwPlatform::updateCursorShape() {
  ImGuiIO& io = ImGui::GetIO();
  if ((io.ConfigFlags & ImGuiConfigFlags_NoMouseCursorChange) || glfwGetInputMode(window_, GLFW_CURSOR) == GLFW_CURSOR_DISABLED)
    return;
  const ImGuiMouseCursor shape = ImGui::GetMouseCursor();
  if (shape == ImGuiMouseCursor_None || io.MouseDrawCursor) {
    glfwSetInputMode(window_, GLFW_CURSOR, GLFW_CURSOR_HIDDEN);
    return;
  }
  GLFWcursor* cursor = shape >= 0 && shape < 9 && cursors_[shape] ? cursors_[shape] : cursors_[ImGuiMouseCursor_Arrow];
  glfwSetCursor(window_, cursor);
  glfwSetInputMode(window_, GLFW_CURSOR, GLFW_CURSOR_NORMAL);
}

}  // namespace dtf::render
