// A mesh of the user's own in the shape view: reading (OBJ / PLY / glTF) and normalising it,
// clear errors for bad files, the fit of the field's code to a shape the field can make (it must
// come back close), and a golden picture of the fitted mesh in the shape view. They use the
// shipped field (assets/field/field.dtfw and assets/field/model).
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "../render/gl_test_context.h"
#include "../render/golden_image.h"
#include "app/viewer/scene_view.h"
#include "app/viewer/user_mesh.h"
#include "app/viewer/user_mesh_fit_job.h"
#include "app/viewer/user_mesh_layer.h"
#include "app/viewer/viewer_app.h"
#include "app/viewer/viewer_host.h"
#include "core/field/field_evaluator.h"
#include "core/field/field_mesh.h"
#include "core/field/shape_code.h"
#include "core/io/gltf_export.h"
#include "core/io/gltf_mesh_file.h"
#include "core/io/mesh_file.h"

namespace dtf::viewer {
namespace {

namespace fs = std::filesystem;

const fs::path kFieldFolder = fs::path(DTF_SOURCE_DIR) / "assets/field/model";

std::shared_ptr<const field::FieldWeights> shippedWeights() {
  static const auto w = std::make_shared<const field::FieldWeights>(
      field::readFieldWeights(fs::path(DTF_SOURCE_DIR) / "assets/field/field.dtfw"));
  return w;
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("dtf_user_mesh_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The field's shape of training instance `k`, as a mesh a user might have: in centimetres, moved
// off the origin and +z up (the canonical +y turned onto +z).
TriangleMesh fieldInstanceAsUserFile(const field::FieldWeights& w, int k, TriangleMesh* canonical) {
  const field::FieldEvaluator f(w, field::instanceShape(w, k));
  TriangleMesh m = field::extractShapeMesh(f, {96, true, 1.5f, 2, false, 0});
  if (canonical) *canonical = m;
  for (Eigen::Vector3f& p : m.vertices) p = Eigen::Vector3f(p.x(), -p.z(), p.y()) * 40.f + Eigen::Vector3f(12, -3, 70);
  return m;
}

TriangleMesh box(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back({i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z()});
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

TEST(UserMesh, NormalisedOntoItsTightBoxWithDiagonalOneAndYUp) {
  const TriangleMesh m = box({1, 2, 3}, {3, 6, 9});  // extents 2, 4, 6
  const TriangleMesh y = normaliseUserMesh(m, MeshUpAxis::Y, "box.obj");
  Eigen::Vector3f lo = y.vertices[0], hi = y.vertices[0];
  for (const auto& p : y.vertices) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  EXPECT_NEAR((hi - lo).norm(), 1.f, 1e-5f);
  EXPECT_TRUE((0.5f * (lo + hi)).isZero(1e-5f));
  EXPECT_NEAR((hi - lo).y() / (hi - lo).x(), 2.f, 1e-4f);
  // +z up: the file's z extent (the largest) becomes the height.
  const TriangleMesh z = normaliseUserMesh(m, MeshUpAxis::Z, "box.obj");
  lo = hi = z.vertices[0];
  for (const auto& p : z.vertices) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  EXPECT_NEAR((hi - lo).y() / (hi - lo).x(), 3.f, 1e-4f);
  EXPECT_NEAR((hi - lo).z() / (hi - lo).x(), 2.f, 1e-4f);
}

TEST(UserMesh, CategoryComesFromTheFileName) {
  EXPECT_EQ(categoryFromFileName("/x/My_Laptop-scan.PLY"), Category::Laptop);
  EXPECT_EQ(categoryFromFileName("mug_0003.obj"), Category::Mug);
  EXPECT_EQ(categoryFromFileName("thing.glb"), std::nullopt);
  EXPECT_TRUE(isUserMeshFile("a.GLTF"));
  EXPECT_FALSE(isUserMeshFile("a.stl"));
}

TEST(UserMesh, BadFilesSayWhichFileAndWhatIsWrongAndKeepThePreviousMesh) {
  const fs::path dir = freshDir("bad");
  ViewerState state;
  state.field = shippedWeights();
  writeTriangleMesh(dir / "good_bowl.obj", box({0, 0, 0}, {1, 1, 1}));
  ASSERT_TRUE(openUserMesh(state, dir / "good_bowl.obj")) << state.error;
  EXPECT_EQ(state.userMesh.category, Category::Bowl);
  EXPECT_TRUE(state.userMesh.fitRequested);
  EXPECT_EQ(state.viewMode, ViewMode::Shape);
  const long version = state.userMesh.version;
  {
    std::ofstream(dir / "empty.obj");
    std::ofstream(dir / "points.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    std::ofstream(dir / "flat.obj") << "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n";
    std::ofstream(dir / "junk.glb") << "this is not a binary glTF file";
    std::ofstream(dir / "junk.gltf") << "{ \"asset\": ";
    std::ofstream(dir / "model.stl") << "solid x\nendsolid x\n";
  }
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"missing.ply", "no such file"},       {"model.stl", "expected .obj, .ply, .glb or .gltf"},
      {"empty.obj", "empty.obj"},            {"points.obj", "no triangles"},
      {"flat.obj", "zero size"},             {"junk.glb", "not a readable glTF file"},
      {"junk.gltf", "not a readable glTF file"}};
  for (const auto& [name, why] : cases) {
    state.error.clear();
    EXPECT_FALSE(openUserMesh(state, dir / name)) << name;
    EXPECT_NE(state.error.find((dir / name).string()), std::string::npos) << state.error;
    EXPECT_NE(state.error.find(why), std::string::npos) << name << ": " << state.error;
    EXPECT_EQ(state.userMesh.file, (dir / "good_bowl.obj").string());
    EXPECT_EQ(state.userMesh.version, version);
  }
  fs::remove_all(dir);
}

TEST(GltfMeshFile, ReadsTheTrianglesExportWritesWithTheirNodeTransforms) {
  const fs::path dir = freshDir("gltf");
  TriangleMesh m = box({0, 0, 0}, {1, 2, 3});
  GltfScene scene;
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.topRightCorner<3, 1>() = Eigen::Vector3d(5, 6, 7);
  scene.nodes.push_back({"box", t, m});
  for (const char* name : {"b.glb", "b.gltf"}) {
    exportGltf(dir / name, scene);
    const TriangleMesh back = readGltfTriangleMesh(dir / name);
    ASSERT_EQ(back.triangles.size(), m.triangles.size()) << name;
    // The exporter may split vertices per triangle; positions must be the moved ones.
    for (const Eigen::Vector3i& tri : back.triangles)
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3f p = back.vertices[static_cast<size_t>(tri[k])] - Eigen::Vector3f(5, 6, 7);
        EXPECT_TRUE((p.array() == 0.f || p.array() == 1.f || p.array() == 2.f || p.array() == 3.f).all()) << p.transpose();
      }
  }
  fs::remove_all(dir);
}

TEST(UserMeshLayer, EachEdgeOnce) {
  TriangleMesh quad;
  quad.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  quad.triangles = {{0, 1, 2}, {0, 2, 3}};
  EXPECT_EQ(uniqueEdgeEndpoints(quad).size(), 2u * 5u);
  EXPECT_EQ(uniqueEdgeEndpoints(box({0, 0, 0}, {1, 1, 1})).size(), 2u * 18u);
}

// A shape the field can make exactly (a training instance's g + v), given as a user's file in
// other units, position and up axis: the fit from the template must find it again.
TEST(UserMeshFit, AFieldShapeInAnotherFrameFitsBackCloselyAndGoesToTheEditor) {
  const auto w = shippedWeights();
  // The mug among the first six that is furthest from the template (v = 0, where the fit starts).
  int mug = -1;
  double farthest = -1;
  const std::vector<int> mugs = w->instancesOf(Category::Mug);
  for (size_t i = 0; i < 6 && i < mugs.size(); ++i) {
    const int k = mugs[i];
    TriangleMesh m;
    fieldInstanceAsUserFile(*w, k, &m);
    const double cd = userMeshChamferX1e3(*w, normaliseUserMesh(m, MeshUpAxis::Y, "mug"), Category::Mug, std::vector<float>(static_cast<size_t>(w->deformCodes.cols()), 0.f));
    if (cd > farthest) farthest = cd, mug = k;
  }
  const fs::path dir = freshDir("fit");
  TriangleMesh canonical;
  writeTriangleMesh(dir / "scan.obj", fieldInstanceAsUserFile(*w, mug, &canonical));
  ViewerState state;
  state.field = w;
  state.userMesh.up = MeshUpAxis::Z;
  ASSERT_TRUE(openUserMesh(state, dir / "scan.obj")) << state.error;
  EXPECT_FALSE(state.userMesh.categoryFromName);
  setUserMeshCategory(state, Category::Mug);
  // The template alone (v = 0, where the fit starts), against the same mesh.
  const double templateCd = userMeshChamferX1e3(*w, state.userMesh.mesh, Category::Mug,
                                                std::vector<float>(static_cast<size_t>(w->deformCodes.cols()), 0.f));
  UserMeshFitJob job(kFieldFolder, w);
  finishUserMeshFit(state, job);
  ASSERT_TRUE(state.error.empty()) << state.error;
  ASSERT_TRUE(state.userMesh.fitted) << state.userMesh.fitStatus;
  std::cout << "user mesh fit: template Chamfer x1e3 " << templateCd << ", fitted " << state.userMesh.chamferX1e3 << " ("
            << state.userMesh.fitSteps << " steps, " << state.userMesh.fitMs << " ms)\n";
  // Two samplings of one surface already differ by ~0.8 (docs/PROTOCOL.md section 6).
  EXPECT_LT(state.userMesh.chamferX1e3, 2.0);
  EXPECT_LT(state.userMesh.chamferX1e3, templateCd);
  EXPECT_TRUE(state.editor.active());
  EXPECT_EQ(state.editor.category(), Category::Mug);
  EXPECT_EQ(state.editor.code(), state.userMesh.code);
  EXPECT_TRUE(editorOnUserMesh(state));
  // A stale outcome (the mesh changed since) is dropped.
  UserMeshFitOutcome stale;
  stale.version = state.userMesh.version - 1;
  EXPECT_FALSE(applyUserMeshFit(state, stale));
  fs::remove_all(dir);
}

// Golden picture (default tolerance, golden_image.h): the fitted mesh's reconstruction with
// correspondence colours under the user's mesh's grey edges, and the panel with the Chamfer line.
TEST(ViewerApp, UserMeshFittedLooksRight) {
  DTF_REQUIRE_GL();
  const auto w = shippedWeights();
  const fs::path dir = freshDir("golden");
  writeTriangleMesh(dir / "my_mug.obj", fieldInstanceAsUserFile(*w, w->instancesOf(Category::Mug).at(2), nullptr));
  auto host = makeHeadlessHost(800, 500);
  SceneView scene;
  ViewerOptions options;
  options.noDemo = true;
  options.mesh = (dir / "my_mug.obj").string();
  options.meshUp = "z";
  options.panels = {"editor"};
  ViewerApp app(options);
  ASSERT_TRUE(app.state().error.empty()) << app.state().error;
  ASSERT_TRUE(app.state().userMesh.fitted);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(app.frame(*host, scene, 1.f / 60.f));
  render::test::expectMatchesGolden(host->renderer().readColor(), "viewer_user_mesh");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dtf::viewer
