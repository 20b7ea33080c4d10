// Both offscreen back-ends make a 4.x core context here, DTF_GL picks one, and each runs the
// same drawing code and ImGui.
#include <gtest/gtest.h>
#include <imgui.h>

#include <cstdlib>

#include "gl_test_context.h"
#include "render/gl_api.h"
#include "render/imgui_layer.h"
#include "render/offscreen_renderer.h"
#include "test_scenes.h"

namespace dtf::render {
namespace {

// Draws a lit sphere and an ImGui window; returns the picture.
cv::Mat drawSphereAndImGui() {
  OffscreenRenderer renderer(96, 72);
  renderer.setCamera({90, 90, 47.5, 35.5, 96, 72}, 0.05f, 5.f);
  renderer.setBackground({0.f, 0.f, 0.f});
  renderer.clear();
  GpuMesh mesh(test::icosphere(2));
  renderer.drawMesh(mesh, test::pose({0, 0, 0}, {0, 0, 1}, 0.3f), 1);
  ImGuiLayer imgui;
  for (int frame = 0; frame < 2; ++frame) {  // the first frame only measures the window
    imgui.newFrame(renderer.width(), renderer.height(), 1.f / 60.f);
    ImGui::SetNextWindowPos(ImVec2(2, 2));
    ImGui::Begin("t", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::TextUnformatted("hi");
    ImGui::End();
    renderer.bindColorOnly();
    imgui.render();
  }
  return renderer.readColor();
}

void expectDrawsSphereAndImGui(GlContext& context) {
  int major = 0;
  gl::GetIntegerv(GL_MAJOR_VERSION, &major);
  EXPECT_GE(major, 4) << context.description();
  cv::Mat image = drawSphereAndImGui();
  EXPECT_NE(image.at<cv::Vec3b>(36, 48), cv::Vec3b(0, 0, 0)) << "no sphere in the middle";
  EXPECT_NE(image.at<cv::Vec3b>(4, 4), cv::Vec3b(0, 0, 0)) << "no ImGui window in the corner";
}

TEST(GlContext, EglSurfacelessDrawsMeshesAndImGui) {
  std::unique_ptr<GlContext> context;
  try {
    context = createEglSurfacelessContext();
  } catch (const GlUnavailable& e) {
    GTEST_SKIP() << "EGL surfaceless unavailable: " << e.what();
  }
  EXPECT_EQ(context->backend(), GlBackend::EglSurfaceless);
  RecordProperty("context", context->description());
  expectDrawsSphereAndImGui(*context);
}

TEST(GlContext, OsMesaDrawsMeshesAndImGui) {
  std::unique_ptr<GlContext> context;
  try {
    context = createOsMesaContext();
  } catch (const GlUnavailable& e) {
    GTEST_SKIP() << "OSMesa unavailable: " << e.what();
  }
  EXPECT_EQ(context->backend(), GlBackend::OsMesa);
  RecordProperty("context", context->description());
  expectDrawsSphereAndImGui(*context);
}

TEST(GlContext, BothBackendsDrawTheSamePicture) {
  cv::Mat egl, osmesa;
  try {
    auto a = createEglSurfacelessContext();
    egl = drawSphereAndImGui();
    auto b = createOsMesaContext();
    osmesa = drawSphereAndImGui();
  } catch (const GlUnavailable& e) {
    GTEST_SKIP() << "needs both EGL and OSMesa: " << e.what();
  }
  cv::Mat diff;
  cv::absdiff(egl, osmesa, diff);
  // Both are llvmpipe: the same rasteriser, so the same pixels up to rounding.
  EXPECT_LE(cv::mean(diff)[0], 0.5);
}

TEST(GlContext, DtfGlForcesTheBackendAndRejectsUnknownNames) {
  const char* old = std::getenv("DTF_GL");
  std::string saved = old ? old : "";
  setenv("DTF_GL", "osmesa", 1);
  try {
    EXPECT_EQ(createOffscreenContext()->backend(), GlBackend::OsMesa);
  } catch (const GlUnavailable& e) {
    std::cout << "OSMesa unavailable: " << e.what() << "\n";
  }
  setenv("DTF_GL", "vulkan", 1);
  EXPECT_THROW(createOffscreenContext(), GlUnavailable);
  if (old) setenv("DTF_GL", saved.c_str(), 1); else unsetenv("DTF_GL");
}

TEST(GlContext, DefaultIsEglWhenItWorks) {
  DTF_REQUIRE_GL();
  const char* forced = std::getenv("DTF_GL");
  if (forced) GTEST_SKIP() << "DTF_GL=" << forced << " is set";
  bool eglWorks = true;
  try {
    createEglSurfacelessContext();
  } catch (const GlUnavailable&) {
    eglWorks = false;
  }
  auto context = createOffscreenContext();
  std::cout << "offscreen context: " << context->description() << "\n";
  EXPECT_EQ(context->backend(), eglWorks ? GlBackend::EglSurfaceless : GlBackend::OsMesa);
}

}  // namespace
}  // namespace dtf::render
