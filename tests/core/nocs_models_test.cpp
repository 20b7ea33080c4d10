// The obj_models readers on fixture trees in the published CAMERA and REAL layouts, written from
// the project's procedural shapes re-expressed as the real files are (CAMERA: z flipped, any
// scale and offset; REAL: metres with the .txt of box extents; a scan: z up, metres), so that the
// canonical result is known exactly; and mesh instances in a data set's index.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <opencv2/imgcodecs.hpp>

#include "core/common/error.h"
#include "core/data/instance_set.h"
#include "core/data/shape_instance.h"
#include "core/geometry/triangle_bvh.h"
#include "core/geometry/winding_number.h"
#include "core/io/mesh_file.h"
#include "core/nocs/nocs_models.h"
#include "io_test_util.h"

namespace dtf {
namespace {

namespace fs = std::filesystem;
using test::freshTestDir;
using test::writeAllBytes;

ShapeInstance shape(Category c, uint64_t seed) {
  ShapeMeshOptions mesh;
  mesh.resolution = 32;
  return generateShape(c, seed, mesh);
}

// Writes the mesh with vertex p stored as f(p), triangles reversed when `reverse` (a reflection
// keeps them counter-clockwise from outside only so), with an optional mtllib/usemtl header.
void writeObj(const fs::path& file, const TriangleMesh& mesh, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& f,
              bool reverse, const std::string& header = "") {
  fs::create_directories(file.parent_path());
  std::string text = header;
  char buf[128];
  for (const auto& v : mesh.vertices) {
    const Eigen::Vector3d p = f(v.cast<double>());
    std::snprintf(buf, sizeof(buf), "v %.9g %.9g %.9g\n", p.x(), p.y(), p.z());
    text += buf;
  }
  for (const auto& t : mesh.triangles) {
    std::snprintf(buf, sizeof(buf), "f %d %d %d\n", t[0] + 1, (reverse ? t[2] : t[1]) + 1, (reverse ? t[1] : t[2]) + 1);
    text += buf;
  }
  writeAllBytes(file, text);
}

// The procedural mesh centred on its own tight box and divided by `scale` (its own diagonal when 0):
// what canonicalisation must give back.
std::vector<Eigen::Vector3d> expectedVertices(const TriangleMesh& mesh, double scale) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = -lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v.cast<double>());
    hi = hi.cwiseMax(v.cast<double>());
  }
  if (scale == 0) scale = (hi - lo).norm();
  std::vector<Eigen::Vector3d> out;
  for (const auto& v : mesh.vertices) out.push_back((v.cast<double>() - 0.5 * (lo + hi)) / scale);
  return out;
}

double maxDeviation(const TriangleMesh& got, const std::vector<Eigen::Vector3d>& expected) {
  EXPECT_EQ(got.vertices.size(), expected.size());
  double worst = 0;
  for (size_t i = 0; i < std::min(got.vertices.size(), expected.size()); ++i)
    worst = std::max(worst, (got.vertices[i].cast<double>() - expected[i]).cwiseAbs().maxCoeff());
  return worst;
}

MeshInstanceOptions smallOptions() {
  MeshInstanceOptions o;
  o.samples.volumeSamples = 2000;
  o.samples.surfaceSamples = 500;
  return o;
}

const NocsSplit& split(const std::string& name) { return nocsSplitByName(name); }

TEST(NocsModels, CameraLayoutListsBySynsetAndUndoesTheZFlip) {
  const fs::path root = freshTestDir();
  const fs::path models = root / "obj_models" / "val";
  const ShapeInstance bottle = shape(Category::Bottle, 1), mug = shape(Category::Mug, 2);
  // ShapeNet-like: arbitrary scale and offset, z the other way from NOCS.
  auto toFile = [](const Eigen::Vector3d& p) { return Eigen::Vector3d(0.7 * p.x() + 0.1, 0.7 * p.y() - 0.2, -0.7 * p.z() + 0.3); };
  writeObj(models / "02876657" / "b0000001" / "model.obj", bottle.mesh, toFile, true);
  writeObj(models / "03797390" / "a0000002" / "model.obj", mug.mesh, toFile, true,
           "mtllib model.mtl\nusemtl skin\n");
  writeAllBytes(models / "03797390" / "a0000002" / "model.mtl", "newmtl skin\nKd 1 1 1\nmap_Kd texture.jpg\n");
  {
    cv::Mat texture(8, 8, CV_8UC3, cv::Scalar(20, 200, 40));
    std::vector<unsigned char> png;
    ASSERT_TRUE(cv::imencode(".png", texture, png));
    fs::create_directories(models / "03797390" / "a0000002" / "images");
    writeAllBytes(models / "03797390" / "a0000002" / "images" / "texture.jpg", std::string(png.begin(), png.end()));
  }
  fs::create_directories(models / "03797390" / "c0000003");        // no model.obj: listed, fails alone
  fs::create_directories(models / "04379243" / "d0000004");        // a table: no evaluated category
  writeAllBytes(models / "README.txt", "not a synset\n");

  const std::vector<NocsModelRef> list = listNocsModels(root, split("camera_val"));
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[0].name, "a0000002");
  EXPECT_EQ(list[0].category, Category::Mug);
  EXPECT_EQ(list[1].name, "b0000001");
  EXPECT_EQ(list[1].category, Category::Bottle);
  EXPECT_EQ(list[1].objFile, models / "02876657" / "b0000001" / "model.obj");
  EXPECT_EQ(list[2].name, "c0000003");
  EXPECT_EQ(list[0].source, NocsSource::Camera);
  EXPECT_FALSE(list[0].metricSize);

  const PreparedInstance b = prepareMeshInstance(list[1], smallOptions());
  EXPECT_LT(maxDeviation(b.canonicalMesh, expectedVertices(bottle.mesh, 0)), 1e-5);
  EXPECT_EQ(b.canonicalMesh.triangles, bottle.mesh.triangles);  // still counter-clockwise from outside
  EXPECT_NEAR(b.canonicalExtents.norm(), 1.0, 1e-5);
  EXPECT_NEAR(b.metricScale, 1.0, 1e-5);
  EXPECT_TRUE(b.warnings.empty());
  EXPECT_EQ(b.samples.points.size(), 2000u);

  // The mug keeps its tight-box centre (no re-centring on the body), handle towards +x.
  const PreparedInstance m = prepareMeshInstance(list[0], smallOptions());
  EXPECT_LT(maxDeviation(m.canonicalMesh, expectedVertices(mug.mesh, 0)), 1e-5);
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
  float maxX = -1, minX = 1;
  for (const auto& v : m.canonicalMesh.vertices) maxX = std::max(maxX, v.x()), minX = std::min(minX, v.x());
  EXPECT_NEAR(maxX, -minX, 1e-5);

  EXPECT_INPUT_ERROR(prepareMeshInstance(list[2], smallOptions()), (models / "03797390" / "c0000003" / "model.obj").string());
  EXPECT_INPUT_ERROR(listNocsModels(root, split("camera_train")), (root / "obj_models" / "train").string());
}

TEST(NocsModels, RealLayoutScalesByTheTxtAndWarnsWhenItIsMissing) {
  const fs::path root = freshTestDir();
  const fs::path models = root / "obj_models" / "real_test";
  const ShapeInstance can = shape(Category::Can, 3), bowl = shape(Category::Bowl, 4);
  for (const auto& [name, s] : {std::pair<std::string, const ShapeInstance*>{"can_tall_norm", &can}, {"bowl_white_norm", &bowl}}) {
    const double L = s->metricScale;
    writeObj(models / (name + ".obj"), s->mesh, [L](const Eigen::Vector3d& p) { return Eigen::Vector3d(p * L + Eigen::Vector3d(0.01, -0.02, 0.005)); },
             false);
  }
  char buf[128];
  std::snprintf(buf, sizeof(buf), "%.9g %.9g\n%.9g\n", can.metricSize.x(), can.metricSize.y(), can.metricSize.z());
  writeAllBytes(models / "can_tall_norm.txt", buf);
  writeObj(models / "teapot_blue_norm.obj", can.mesh, [](const Eigen::Vector3d& p) { return p; }, false);
  writeObj(models / "mug_broken_norm.obj", can.mesh, [](const Eigen::Vector3d& p) { return p; }, false);
  writeAllBytes(models / "mug_broken_norm.txt", "0.1 0.2\n");

  const std::vector<NocsModelRef> list = listNocsModels(root, split("real_test"));
  ASSERT_EQ(list.size(), 3u);  // the teapot is of no evaluated category
  EXPECT_EQ(list[0].name, "bowl_white_norm");
  EXPECT_EQ(list[0].category, Category::Bowl);
  EXPECT_FALSE(list[0].metricSize);
  EXPECT_EQ(list[1].name, "can_tall_norm");
  ASSERT_TRUE(list[1].metricSize);
  EXPECT_NEAR((*list[1].metricSize - can.metricSize).norm(), 0, 1e-7);
  EXPECT_EQ(list[2].name, "mug_broken_norm");
  EXPECT_FALSE(list[2].metricSize);

  const PreparedInstance c = prepareMeshInstance(list[1], smallOptions());
  // Divided by the .txt diagonal, which is the procedural metric scale.
  EXPECT_LT(maxDeviation(c.canonicalMesh, expectedVertices(can.mesh, 1.0)), 1e-5);
  EXPECT_NEAR((c.metricSize - can.metricSize).norm(), 0, 1e-7);
  EXPECT_NEAR(c.metricScale, can.metricScale, 1e-7);
  EXPECT_TRUE(c.warnings.empty()) << c.warnings.front();

  const PreparedInstance b = prepareMeshInstance(list[0], smallOptions());
  ASSERT_EQ(b.warnings.size(), 1u);
  EXPECT_NE(b.warnings[0].find((models / "bowl_white_norm.txt").string()), std::string::npos) << b.warnings[0];
  EXPECT_LT(maxDeviation(b.canonicalMesh, expectedVertices(bowl.mesh, 0)), 1e-5);
  {
    // The mesh's own box in metres (the marching-cubes mesh of a thin rim is a little inside the
    // analytic box, so this is not the procedural metric size).
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = -lo;
    for (const auto& v : bowl.mesh.vertices) lo = lo.cwiseMin(v.cast<double>()), hi = hi.cwiseMax(v.cast<double>());
    EXPECT_LT((b.metricSize - (hi - lo) * bowl.metricScale).norm(), 1e-6);
  }

  EXPECT_INPUT_ERROR(prepareMeshInstance(list[2], smallOptions()), (models / "mug_broken_norm.txt").string(), "2 numbers");
}

TEST(NocsModels, AnOpenTexturedModelGetsSignsFromItsWindingNumber) {
  const fs::path root = freshTestDir();
  const ShapeInstance bowl = shape(Category::Bowl, 5);
  TriangleMesh open = bowl.mesh;
  // Cut a hole in the bottom: ShapeNet bowls are open in places.
  open.triangles.erase(std::remove_if(open.triangles.begin(), open.triangles.end(),
                                      [&](const Eigen::Vector3i& t) {
                                        const Eigen::Vector3f c = (open.vertices[t[0]] + open.vertices[t[1]] + open.vertices[t[2]]) / 3;
                                        return std::hypot(c.x(), c.z()) < 0.05f && c.y() < 0;
                                      }),
                       open.triangles.end());
  ASSERT_LT(open.triangles.size(), bowl.mesh.triangles.size());
  const fs::path obj = root / "obj_models" / "train" / "02880940" / "e0000005" / "model.obj";
  writeObj(obj, open, [](const Eigen::Vector3d& p) { return Eigen::Vector3d(p.x(), p.y(), -p.z()); }, true,
           "mtllib model.mtl\nusemtl glaze\n");
  writeAllBytes(obj.parent_path() / "model.mtl", "newmtl glaze\nmap_Kd images/missing.jpg\n");
  const auto list = listNocsModels(root, split("camera_train"));
  ASSERT_EQ(list.size(), 1u);
  const PreparedInstance p = prepareMeshInstance(list[0], smallOptions());
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_NE(p.warnings[0].find("missing.jpg"), std::string::npos);
  // Away from the hole the sign is that of the closed mesh (whose winding number is exact) in the
  // same canonical frame.
  TriangleMesh closed = bowl.mesh;
  const auto expected = expectedVertices(bowl.mesh, 0);
  for (size_t i = 0; i < closed.vertices.size(); ++i) closed.vertices[i] = expected[i].cast<float>();
  const WindingNumberIndex closedInside(closed);
  const TriangleBvh closedDistance(closed);
  int agree = 0, checked = 0;
  for (size_t i = 0; i < p.samples.points.size(); ++i) {
    const Eigen::Vector3f q = p.samples.points[i];
    if (std::hypot(q.x(), q.z()) < 0.15f && q.y() < 0) continue;  // near the hole
    if (closedDistance.distance(q) < 1e-3f) continue;               // on the surface: either sign
    ++checked;
    agree += (p.samples.sdf[i] < 0) == closedInside.inside(q);
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(agree, 0.99 * checked) << agree << " of " << checked;
  // Samples inside the wall are there, and some of them are in the checked region.
  int insideWall = 0;
  for (float d : p.samples.sdf) insideWall += d < 0;
  EXPECT_GT(insideWall, 100);
}

TEST(NocsModels, AScanIsTurnedYUpAndItsFrontToTheCategorys) {
  const fs::path root = freshTestDir();
  const ShapeInstance mug = shape(Category::Mug, 6);
  const double L = mug.metricScale;
  // z up, metres, handle along the file's -y: canonical (x, y, z) is the file's (-z, -x, y)... i.e.
  // the file holds (x_f, y_f, z_f) = (-z, -x, y) * L.
  writeObj(root / "mug" / "textured.obj", mug.mesh,
           [L](const Eigen::Vector3d& p) { return Eigen::Vector3d(-p.z() * L, -p.x() * L, p.y() * L + 0.4); }, false);
  ScannedModelRef ref;
  ref.name = "mug_scan";
  ref.category = Category::Mug;
  ref.objFile = root / "mug" / "textured.obj";
  ref.up = MeshAxis::PlusZ;
  ref.front = MeshAxis::MinusY;
  const PreparedInstance p = prepareScannedMeshInstance(ref, smallOptions());
  EXPECT_LT(maxDeviation(p.canonicalMesh, expectedVertices(mug.mesh, 0)), 1e-5);
  EXPECT_EQ(p.canonicalMesh.triangles, mug.mesh.triangles);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = -lo;
  for (const auto& v : mug.mesh.vertices) lo = lo.cwiseMin(v.cast<double>()), hi = hi.cwiseMax(v.cast<double>());
  EXPECT_LT((p.metricSize - (hi - lo) * L).norm(), 1e-6);
  ref.front = MeshAxis::MinusZ;
  EXPECT_INPUT_ERROR(prepareScannedMeshInstance(ref, smallOptions()), "mug_scan", "parallel");
  EXPECT_EQ(meshAxisFromName("-y"), MeshAxis::MinusY);
  EXPECT_EQ(meshAxisFromName("z"), MeshAxis::PlusZ);
  EXPECT_FALSE(meshAxisFromName("up"));
}

TEST(NocsModels, ObjWithNoFacesIsAnInputErrorNamingIt) {
  const fs::path root = freshTestDir();
  const fs::path obj = root / "obj_models" / "real_train" / "laptop_air_norm.obj";
  fs::create_directories(obj.parent_path());
  writeAllBytes(obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  const auto list = listNocsModels(root, split("real_train"));
  ASSERT_EQ(list.size(), 1u);
  EXPECT_INPUT_ERROR(prepareMeshInstance(list[0], smallOptions()), obj.string(), "no faces");
}

TEST(NocsModels, MeshInstancesJoinTheIndexWithoutParameters) {
  const fs::path root = freshTestDir();
  InstanceSetOptions procedural;
  procedural.mesh.resolution = 32;
  procedural.samples.volumeSamples = 200;
  procedural.samples.surfaceSamples = 50;
  InstanceCounts counts;
  counts.perCategory[categoryIndex(Category::Can)] = 1;
  writeInstanceSet(root, Split::Train, counts, 1, procedural);

  PreparedInstance p;
  p.name = "can_real_norm";
  p.category = Category::Can;
  const ShapeInstance can = shape(Category::Can, 8);
  p.canonicalMesh = can.mesh;
  p.samples = sampleSdf(can, procedural.samples, 1);
  p.canonicalExtents = Eigen::Vector3d(0.5, 0.7, 0.5);
  p.metricSize = Eigen::Vector3d(0.06, 0.09, 0.06);
  p.metricScale = p.metricSize.norm();
  writeMeshInstance(root, Split::Test, p);
  p.metricSize *= 2;  // written again under the same name: replaced, not added
  p.metricScale = p.metricSize.norm();
  writeMeshInstance(root, Split::Test, p);

  const std::vector<InstanceRecord> index = readInstanceIndex(root);
  ASSERT_EQ(index.size(), 2u);
  EXPECT_EQ(index[0].source, "procedural");
  EXPECT_FALSE(index[0].params.empty());
  const InstanceRecord& r = index[1];
  EXPECT_EQ(r.name, "can_real_norm");
  EXPECT_EQ(r.source, "mesh");
  EXPECT_TRUE(r.params.empty());
  EXPECT_EQ(r.split, Split::Test);
  EXPECT_NEAR((r.metricSize - Eigen::Vector3d(0.12, 0.18, 0.12)).norm(), 0, 1e-12);
  EXPECT_EQ(r.meshFile, root / "instances" / "test" / "can_real_norm.ply");
  EXPECT_EQ(readTriangleMesh(r.meshFile).triangles.size(), can.mesh.triangles.size());
  EXPECT_EQ(readSdfSamples(r.samplesFile).sdf, p.samples.sdf);

  p.name = "../escape";
  EXPECT_INPUT_ERROR(writeMeshInstance(root, Split::Test, p), "not a plain file name");
}

}  // namespace
}  // namespace dtf
