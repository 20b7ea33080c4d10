// dtf_render_bench [frames] [subdivisions]: median time of one 640x480 offscreen frame of a lit
// icosphere (subdivision 5: 20480 triangles) with all four targets, drawing alone and with the
// read-back of colour, depth, ids and attribute, on whatever context createOffscreenContext picks.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "render/gl_api.h"
#include "render/gl_context.h"
#include "render/offscreen_renderer.h"
#include "test_scenes.h"

using namespace dtf::render;

static double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 50;
  const int subdivisions = argc > 2 ? std::atoi(argv[2]) : 5;
  auto context = createOffscreenContext();
  OffscreenRenderer renderer(640, 480);
  renderer.setCamera(dtf::CameraIntrinsics::camera25(), 0.05f, 10.f);
  dtf::TriangleMesh mesh = test::icosphere(subdivisions);
  GpuMesh gpu(mesh);
  std::vector<Eigen::Vector3f> attribute(mesh.vertices.size());
  for (size_t i = 0; i < attribute.size(); ++i) attribute[i] = mesh.vertices[i] * 0.5f + Eigen::Vector3f::Constant(0.5f);
  gpu.setAttributes(attribute);
  const Eigen::Matrix4f pose = test::pose({0.3f, 0.4f, 0.f}, {0.f, 0.f, 0.8f}, 0.25f);  // ~ half the image

  using Clock = std::chrono::steady_clock;
  std::vector<double> drawMs, fullMs, readMs[4];
  for (int i = 0; i < frames + 3; ++i) {  // 3 warm-up frames (shader compile, first upload)
    auto t0 = Clock::now();
    renderer.clear();
    renderer.drawMesh(gpu, pose, 1);
    gl::Finish();
    auto t1 = Clock::now();
    auto tc = Clock::now();
    cv::Mat c = renderer.readColor();
    auto td = Clock::now();
    cv::Mat d = renderer.readDepthMetres();
    auto ti = Clock::now();
    cv::Mat ids = renderer.readIds();
    auto ta = Clock::now();
    cv::Mat a = renderer.readAttribute();
    auto t2 = Clock::now();
    if (i < 3) continue;
    auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    readMs[0].push_back(ms(tc, td));
    readMs[1].push_back(ms(td, ti));
    readMs[2].push_back(ms(ti, ta));
    readMs[3].push_back(ms(ta, t2));
    drawMs.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    fullMs.push_back(std::chrono::duration<double, std::milli>(t2 - t0).count());
  }
  std::printf("context: %s\n", context->description().c_str());
  std::printf("640x480, %d triangles, %d frames: median clear+draw %.2f ms, with 4 read-backs %.2f ms\n",
              gpu.triangleCount(), frames, median(drawMs), median(fullMs));
  std::printf("median read-back: colour %.2f ms, depth %.2f ms, ids %.2f ms, attribute %.2f ms\n", median(readMs[0]),
              median(readMs[1]), median(readMs[2]), median(readMs[3]));
  return 0;
}
