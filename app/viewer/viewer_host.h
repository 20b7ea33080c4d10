// Where the viewer's frames go: a GLFW window, or an offscreen context (headless). Both draw the
// scene and ImGui into the same OffscreenRenderer; the window then shows its colour target.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "render/gl_context.h"
#include "render/imgui_layer.h"
#include "render/offscreen_renderer.h"

namespace dtf::viewer {

class ViewerHost {
 public:
  virtual ~ViewerHost() = default;
  // Polls input, sizes the renderer to the framebuffer and starts the ImGui frame. Returns false
  // when the user closed the window.
  virtual bool beginFrame(float deltaSeconds) = 0;
  // Draws ImGui over the scene and shows the result.
  virtual void endFrame() = 0;
  virtual render::OffscreenRenderer& renderer() = 0;
  virtual const render::GlContext& context() const = 0;
  // The UI layer, for its scale (--ui-scale, high-DPI screens).
  virtual render::ImGuiLayer& imgui() = 0;
  // The window's input events the last beginFrame gave ImGui, in order (empty headless).
  virtual const std::vector<render::InputEvent>& inputEvents() const = 0;
  // The paths dropped onto the window since the last call, one list per drop (none headless).
  virtual std::vector<std::vector<std::string>> takeDroppedPaths() { return {}; }
};

// Throws render::GlUnavailable when no window can open (no display). iniPath: where ImGui keeps
// the window layout between runs (its folder is created); empty keeps none.
std::unique_ptr<ViewerHost> makeWindowHost(int width, int height, const std::string& iniPath = "");
// Throws render::GlUnavailable when neither EGL nor OSMesa works.
std::unique_ptr<ViewerHost> makeHeadlessHost(int width, int height);

}  // namespace dtf::viewer
