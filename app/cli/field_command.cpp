// `dtf field mesh|fit|eval|export|bench-mesh`: using a trained deformable template field.
//   mesh        marching cubes of a category template, a training instance, a code file, or a blend
//   fit         code inference from an observed point cloud (canonical frame) -> code JSON
//   eval        the shape benchmark -> FIELD.json and a table
//   export      the weights in the plain .dtfw format (nets/field/weights_format.md)
//   bench-mesh  mesh extraction time at 64^3 and 128^3, dense vs sparse, in one run
//   pictures    templates, reconstructions beside the truth, an interpolation strip (PNG)
//   thin-parts  do reconstructions keep the truth's thin walls, lids and handles? -> JSON and a table
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <opencv2/imgproc.hpp>

#include "app/cli/command.h"
#include "app/cli/shared_options.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json_file.h"
#include "core/common/median.h"
#include "core/common/number_format.h"
#include "core/field/dense_layer.h"
#include "core/field/field_mesh.h"
#include "core/field/field_weights.h"
#include "core/field/mesh_snapshot.h"
#include "core/io/gltf_export.h"
#include "core/io/gltf_scene.h"
#include "core/io/image_file.h"
#include "core/io/mesh_file.h"
#include "core/training/progress_bar.h"
#include "nets/field/code_inference.h"
#include "nets/field/model_io.h"
#include "nets/field/query.h"
#include "nets/field/shape_benchmark.h"
#include "nets/field/thin_parts.h"
#include "nets/field/weights_export.h"
#include "nets/training/torch_runtime.h"

namespace dtf::cli {
namespace {

struct FieldArgs {
  std::string model, category, instance, code, interpolate, out, points, data, split = "test", from = "sdf";
  std::vector<std::string> dataDirs;  // pictures and thin-parts: one data set per seed
  std::string device = "cpu", viewDir, outDir, pair;
  int resolution = 64, threads = 0, maxPerCategory = 0, repeats = 3;
  // Meshes a user looks at: at 64^3 the field's mug walls and laptop lids (about one 64^3 cell
  // thick) fall between grid points and show as slats; 128^3 resolves them (`dtf field
  // thin-parts`, assets/field/COMMAND.md).
  // `field eval` keeps 64^3, its protocol.
  int viewResolution = 128;
  std::vector<int> benchResolutions = {32, 64, 128};
  float t = 0.5f;
  bool dense = false;
};

Category parseCategory(const std::string& name) {
  auto c = categoryFromName(name);
  if (!c || *c == Category::Distractor) throw InputError("--category", "unknown category '" + name + "'");
  return *c;
}

nlohmann::json readJson(const std::string& file) {
  return readJsonFile(file);
}

// --category C | --instance NAME | --code FILE, optionally blended towards --interpolate NAME by --t.
nets::FieldCode chooseCode(nets::FieldModel& model, const FieldArgs& a) {
  auto byName = [&](const std::string& name) {
    int i = model.instanceIndex(name);
    if (i < 0) throw InputError(a.model, "model has no instance '" + name + "'");
    return nets::instanceFieldCode(model, i);
  };
  int given = !a.category.empty() + !a.instance.empty() + !a.code.empty();
  if (given != 1) throw std::invalid_argument("give exactly one of --category, --instance, --code");
  nets::FieldCode code = !a.category.empty() ? nets::categoryTemplateCode(model, parseCategory(a.category))
                         : !a.instance.empty() ? byName(a.instance)
                                               : nets::fieldCodeFromJson(readJson(a.code), model, a.code);
  if (!a.interpolate.empty()) code = nets::interpolateCodes(code, byName(a.interpolate), a.t);
  return code;
}

// Checked before any work, so a typo in --out does not cost a meshing run.
void requireMeshExtension(const std::string& file) {
  const std::string ext = std::filesystem::path(file).extension().string();
  if (ext != ".glb" && ext != ".gltf" && ext != ".ply" && ext != ".obj")
    throw InputError(file, "unsupported mesh format '" + ext + "' (use .glb, .gltf, .ply or .obj)");
}

// Code inference fits the field's canonical frame (NOCS scale: the object's diagonal is 1, so it
// lies inside [-0.5, 0.5]^3). A cloud in camera metres or millimetres would "fit" to the clamp
// value with a zero code, a silent wrong answer: refuse it, and too few points to say anything.
void checkCanonicalPoints(const std::vector<Eigen::Vector3f>& points, const std::string& file) {
  constexpr size_t kMinPoints = 16;
  if (points.size() < kMinPoints)
    throw InputError(file, "has " + std::to_string(points.size()) + " point(s); code inference needs at least " +
                               std::to_string(kMinPoints));
  size_t outside = 0;
  for (const Eigen::Vector3f& p : points) outside += p.cwiseAbs().maxCoeff() > 1.0f;
  if (2 * outside > points.size())
    throw InputError(file, std::to_string(outside) + " of " + std::to_string(points.size()) +
                               " points lie outside the canonical cube [-1, 1]^3: the points must be in the "
                               "object's canonical frame (centred, diagonal 1), not in camera coordinates");
}

void writeMesh(const std::string& file, const TriangleMesh& mesh) {
  std::string ext = std::filesystem::path(file).extension().string();
  if (ext == ".glb" || ext == ".gltf") {
    GltfScene scene;  // canonical frame, written as is (+y up)
    scene.nodes.push_back({"field_mesh", Eigen::Matrix4d::Identity(), mesh});
    exportGltf(file, scene);
    return;
  }
  writeTriangleMesh(file, mesh);
}

void runMesh(const FieldArgs& a) {
  requireMeshExtension(a.out);
  torch::Device device = nets::parseDevice(a.device);
  nets::FieldModel model = nets::loadFieldModel(a.model, device);
  nets::FieldCode code = chooseCode(model, a);
  MarchingCubesStats stats;
  auto t0 = std::chrono::steady_clock::now();
  TriangleMesh mesh = nets::extractFieldMesh(model, code, {a.viewResolution, !a.dense}, device, &stats);
  double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (mesh.empty()) throw InputError(a.out, "the field's zero level set is empty for this code");
  writeMesh(a.out, mesh);
  std::cout << "wrote " << a.out << ": " << mesh.vertices.size() << " vertices, " << mesh.triangles.size()
            << " triangles (" << a.viewResolution << "^3 " << (a.dense ? "dense" : "sparse") << ", " << stats.fieldEvaluations
            << " field evaluations, " << std::fixed << std::setprecision(1) << ms << " ms)\n";
}

void runFit(const FieldArgs& a) {
  torch::Device device = nets::parseDevice(a.device);
  nets::FieldModel model = nets::loadFieldModel(a.model, device);
  TriangleMesh cloud = readTriangleMesh(a.points);
  for (size_t i = 0; i < cloud.vertices.size(); ++i)
    if (!cloud.vertices[i].allFinite())
      throw InputError(a.points, "point " + std::to_string(i) + " has a coordinate that is not a finite number");
  checkCanonicalPoints(cloud.vertices, a.points);
  std::optional<Eigen::Vector3f> dir;
  if (!a.viewDir.empty()) {
    Eigen::Vector3f d;
    if (std::sscanf(a.viewDir.c_str(), "%f,%f,%f", &d.x(), &d.y(), &d.z()) != 3 || d.norm() == 0)
      throw InputError("--view-dir", "expected x,y,z of non-zero length, got '" + a.viewDir + "'");
    dir = d.normalized();
  }
  nets::CodeFitData data = nets::fitDataFromObservedPoints(cloud.vertices, dir);
  const int steps = model.net->config.inferenceSteps * (a.category.empty() ? static_cast<int>(kCategories.size()) : 1);
  TrainingProgressBar bar(a.category.empty() ? "fit (all six categories)" : "fit", steps, std::cerr);
  bar.update(0);
  const nets::CodeFitProgress progress = [&](int done, int) { bar.update(done); };
  nets::CodeFitResult r =
      a.category.empty()
          ? nets::fitCodeAnyCategory(model, nets::FitTarget::DeformationCode, data, device, 1, progress)
          : nets::fitCode(model, parseCategory(a.category), nets::FitTarget::DeformationCode, data, device, 1, progress);
  bar.finish();
  nlohmann::json j = nets::fieldCodeToJson(r.code);
  j["fit"] = {{"points", cloud.vertices.size()}, {"steps", r.steps}, {"final_loss", r.finalLoss}, {"milliseconds", r.milliseconds}};
  writeBytesAtomically(a.out, j.dump(1) + "\n");
  std::cout << "fitted a " << categoryName(r.code.category) << " code to " << cloud.vertices.size() << " points in "
            << r.steps << " steps" << (a.category.empty() ? " per category, " : ", ") << duration(r.milliseconds)
            << " (loss " << rounded(r.finalLoss) << "); wrote " << a.out << "\n";
}

void runEval(const FieldArgs& a) {
  torch::Device device = nets::parseDevice(a.device);
  nets::FieldModel model = nets::loadFieldModel(a.model, device);
  std::vector<nets::BenchmarkInstance> instances;
  for (auto& s : loadFieldShapes(a.data, a.split, a.maxPerCategory)) {
    auto meshFile = std::filesystem::path(a.data) / "instances" / a.split / (s.name + ".ply");
    instances.push_back({std::move(s), readTriangleMesh(meshFile)});
  }
  nets::ShapeBenchmarkOptions o;
  o.from = a.from;
  o.resolution = a.resolution;
  o.device = device;
  TrainingProgressBar bar("eval " + a.from, static_cast<int>(instances.size()), std::cerr);
  o.progress = [&](int done, int) { bar.update(done); };
  nlohmann::json result = nets::runShapeBenchmark(model, instances, o);
  bar.finish();
  result["model"] = a.model;
  result["data"] = a.data;
  result["split"] = a.split;
  writeBytesAtomically(a.out, result.dump(1) + "\n");
  std::cout << nets::shapeBenchmarkTable(result) << "fit per instance: deepsdf "
            << duration(result["timing_ms"]["fit_deepsdf_mean"].get<double>()) << ", field "
            << duration(result["timing_ms"]["fit_field_mean"].get<double>()) << "; wrote " << a.out << "\n";
}

void runExport(const FieldArgs& a) {
  nets::FieldModel model = nets::loadFieldModel(a.model);
  nets::exportFieldWeights(model, a.out);
  std::cout << "wrote " << a.out << " (" << std::filesystem::file_size(a.out) << " bytes)\n";
}

// Both evaluators on the same shape in one run: libtorch (the training code's forward pass) and
// the plain Eigen evaluator of core/field (what the viewer re-meshes with), dense and sparse.
void runBenchMesh(const FieldArgs& a) {
  torch::Device device = nets::parseDevice(a.device);
  nets::FieldModel model = nets::loadFieldModel(a.model, device);
  Category c = a.category.empty() ? Category::Mug : parseCategory(a.category);
  int instance = 0;
  for (size_t i = 0; i < model.names.size(); ++i)
    if (model.categories[i] == c) {
      instance = static_cast<int>(i);
      break;
    }
  const nets::FieldCode code = nets::instanceFieldCode(model, instance);
  // The plain weights: the model's own .dtfw when present, else exported to a temporary file.
  std::filesystem::path dtfw = std::filesystem::path(a.model) / "field.dtfw";
  if (!std::filesystem::exists(dtfw)) {
    dtfw = std::filesystem::temp_directory_path() / ("dtf-bench-" + std::to_string(::getpid()) + ".dtfw");
    nets::exportFieldWeights(model, dtfw);
  }
  const field::FieldWeights weights = field::readFieldWeights(dtfw);
  const int plainIndex = weights.instanceIndex(model.names[static_cast<size_t>(instance)]);
  if (plainIndex < 0) throw InputError(dtfw.string(), "has no instance " + model.names[static_cast<size_t>(instance)] + " (exported from another model?)");
  const field::FieldEvaluator plain(weights, field::instanceShape(weights, plainIndex));
  const int threads = a.threads > 0 ? a.threads : 1;
  std::cout << "mesh extraction of " << model.names[static_cast<size_t>(instance)] << " (full field T(p + o, g) + ds), "
            << threads << " thread(s), median of " << std::max(1, a.repeats) << "\n";
  // Every evaluator in one run: libtorch, and core/field's with each dense-layer kernel this CPU
  // has (dense_layer.h), so the speed-ups are measured on the same machine state.
  std::vector<field::DenseLayerKernel> kernels;
  for (auto k : {field::DenseLayerKernel::Portable, field::DenseLayerKernel::Avx2Fma, field::DenseLayerKernel::Avx512}) {
    field::limitDenseLayerKernel(k);
    if (field::activeDenseLayerKernel() == k) kernels.push_back(k);
  }
  // The template grid of the walk+grid mode (core/field/template_grid.h), built once with the
  // best kernel: its cost is paid once per template code, not per mesh.
  const auto g0 = std::chrono::steady_clock::now();
  const auto grid = field::FieldEvaluator::buildTemplateGrid(weights, plain.code().templateCode, {}, threads);
  std::cout << "template grid (128^3, for walk+grid): " << grid->networkEvaluations() << " evaluations, " << std::fixed
            << std::setprecision(1) << std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - g0).count()
            << " ms\n";
  const field::FieldEvaluator plainWithGrid(weights, plain.code(), grid);
  struct Mode {
    const char* name;
    bool sparse;
    int walkLevels;
    bool grid;
  };
  // dense, sparse (exact), then the viewer's speed-ups (plain evaluators only): the surface walk
  // on the finest one or two levels, and the walk with T read from the grid.
  const Mode modes[] = {{"dense", false, 0, false}, {"sparse", true, 0, false}, {"walk-1", true, 1, false},
                        {"walk-2", true, 2, false}, {"walk+grid", true, 1, true}};
  std::cout << "evaluator        res   mode         ms  evaluations  triangles\n";
  for (int res : a.benchResolutions)
    for (const Mode& mode : modes)
      for (int evaluator = -1; evaluator < static_cast<int>(kernels.size()); ++evaluator) {
        if ((mode.walkLevels > 0 || mode.grid) && evaluator < 0) continue;
        if (evaluator >= 0) field::limitDenseLayerKernel(kernels[static_cast<size_t>(evaluator)]);
        std::vector<double> ms;
        MarchingCubesStats stats;
        size_t tris = 0;
        for (int r = 0; r < std::max(1, a.repeats); ++r) {
          stats = {};
          auto t0 = std::chrono::steady_clock::now();
          TriangleMesh m = evaluator < 0 ? nets::extractFieldMesh(model, code, {res, mode.sparse, 1.5f, true}, device, &stats)
                                         : field::extractShapeMesh(mode.grid ? plainWithGrid : plain,
                                                                   {res, mode.sparse, 1.5f, threads, false, mode.walkLevels}, &stats);
          ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
          tris = m.triangles.size();
        }
        const std::string name =
            evaluator < 0 ? "libtorch" : std::string("plain-") + field::denseLayerKernelName(kernels[static_cast<size_t>(evaluator)]);
        std::cout << std::left << std::setw(15) << name << std::right << "  " << std::setw(4) << res << "  " << std::left
                  << std::setw(9) << mode.name << std::right << "  " << std::setw(8) << std::fixed << std::setprecision(1)
                  << median(ms) << "  " << std::setw(11) << stats.fieldEvaluations << "  " << tris << "\n";
      }
  field::limitDenseLayerKernel(field::DenseLayerKernel::Avx512);
}

cv::Mat labelled(cv::Mat img, const std::string& text) {
  // A long instance name (a scan's, a ShapeNet id) is drawn smaller rather than into the next tile.
  constexpr double kScale = 0.55;
  constexpr int kMargin = 8;
  int baseline = 0;
  const int width = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, kScale, 1, &baseline).width;
  const double scale = width > img.cols - 2 * kMargin ? kScale * (img.cols - 2 * kMargin) / width : kScale;
  cv::putText(img, text, {kMargin, 22}, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
  return img;
}

void writePng(const std::filesystem::path& file, const cv::Mat& img) {
  writePngAtomically(file, img);
  std::cout << "wrote " << file.string() << "\n";
}

void runPictures(const FieldArgs& a) {
  torch::Device device = nets::parseDevice(a.device);
  nets::FieldModel model = nets::loadFieldModel(a.model, device);
  const int size = 256;
  const Eigen::Vector3f fieldColor(0.85f, 0.55f, 0.25f), truthColor(0.6f, 0.6f, 0.6f), templColor(0.3f, 0.7f, 0.3f);
  std::filesystem::create_directories(a.outDir);
  nets::FieldMeshOptions mo{a.viewResolution, true};
  std::vector<cv::Mat> row;
  TrainingProgressBar templateBar("templates", static_cast<int>(kCategories.size()), std::cerr);
  templateBar.update(0);
  for (Category c : kCategories) {
    row.push_back(labelled(snapshotMesh(nets::extractFieldMesh(model, nets::categoryTemplateCode(model, c), mo, device), size, templColor),
                           "template " + categoryName(c)));
    templateBar.update(static_cast<int>(row.size()));
  }
  templateBar.finish();
  cv::Mat strip;
  cv::hconcat(row, strip);
  writePng(std::filesystem::path(a.outDir) / "field_templates.png", strip);
  // Reconstructions of unseen test instances (code fitted from their SDF samples) over the truth:
  // the first instance per category of each data set, a truth row and a fit row per data set
  // (one set per seed: a seed that happens to be kind to thin parts does not hide the others).
  std::vector<std::pair<std::string, std::vector<FieldShape>>> sets;
  int toFit = 0;
  size_t columns = 0;
  for (const std::string& dir : a.dataDirs) {
    sets.emplace_back(std::filesystem::path(dir).filename().string(), loadFieldShapes(dir, a.split, 1));
    if (sets.back().first.empty()) sets.back().first = std::filesystem::path(dir).parent_path().filename().string();
    toFit += static_cast<int>(sets.back().second.size());
    columns = std::max(columns, sets.back().second.size());
  }
  TrainingProgressBar fitBar("reconstructions (fit + mesh)", toFit, std::cerr);
  fitBar.update(0);
  int fitted = 0;
  std::vector<cv::Mat> rows;
  for (size_t d = 0; d < sets.size(); ++d) {
    std::vector<cv::Mat> top, bottom;
    for (auto& s : sets[d].second) {
      TriangleMesh truth = readTriangleMesh(std::filesystem::path(a.dataDirs[d]) / "instances" / a.split / (s.name + ".ply"));
      nets::CodeFitResult fit = nets::fitCode(model, s.category, nets::FitTarget::DeformationCode,
                                              nets::fitDataFromSdfSamples(s.samples), device);
      top.push_back(labelled(snapshotMesh(truth, size, truthColor), "truth " + s.name + ", " + sets[d].first));
      bottom.push_back(labelled(snapshotMesh(nets::extractFieldMesh(model, fit.code, mo, device), size, fieldColor),
                                "field fit"));
      fitBar.update(++fitted);
    }
    // Data sets with fewer categories are padded with white, so the rows line up.
    while (top.size() < columns) {
      top.push_back(cv::Mat(size, size, CV_8UC3, cv::Scalar(255, 255, 255)));
      bottom.push_back(top.back().clone());
    }
    cv::Mat t, b;
    cv::hconcat(top, t);
    cv::hconcat(bottom, b);
    rows.push_back(t);
    rows.push_back(b);
  }
  fitBar.finish();
  cv::Mat grid;
  cv::vconcat(rows, grid);
  writePng(std::filesystem::path(a.outDir) / "field_reconstructions.png", grid);
  // Interpolation between two training instances (default: the first two mugs).
  std::vector<int> ends;
  if (!a.pair.empty()) {
    auto comma = a.pair.find(',');
    for (const std::string& n : {a.pair.substr(0, comma), a.pair.substr(comma + 1)}) {
      int i = model.instanceIndex(n);
      if (i < 0) throw InputError(a.model, "model has no instance '" + n + "'");
      ends.push_back(i);
    }
  } else {
    for (size_t i = 0; i < model.names.size() && ends.size() < 2; ++i)
      if (model.categories[i] == Category::Mug) ends.push_back(static_cast<int>(i));
  }
  if (ends.size() < 2) throw InputError(a.model, "need two instances to interpolate (--pair A,B)");
  std::vector<cv::Mat> steps;
  TrainingProgressBar blendBar("interpolation", 6, std::cerr);
  blendBar.update(0);
  for (int k = 0; k <= 5; ++k) {
    float tk = k / 5.f;
    nets::FieldCode code = nets::interpolateCodes(nets::instanceFieldCode(model, ends[0]), nets::instanceFieldCode(model, ends[1]), tk);
    char label[32];
    std::snprintf(label, sizeof label, "t = %.1f", tk);
    steps.push_back(labelled(snapshotMesh(nets::extractFieldMesh(model, code, mo, device), size, fieldColor), label));
    blendBar.update(k + 1);
  }
  blendBar.finish();
  cv::hconcat(steps, strip);
  writePng(std::filesystem::path(a.outDir) / "field_interpolation.png", strip);
}

// `dtf field thin-parts`: the options beyond FieldArgs'.
struct ThinPartsArgs {
  std::vector<std::string> modes = {"sparse"};
  std::vector<int> resolutions = {128};
  nets::ThinPartsOptions options;
};

void runThinParts(const FieldArgs& a, ThinPartsArgs& t) {
  torch::Device device = nets::parseDevice(a.device);
  nets::FieldModel model = nets::loadFieldModel(a.model, device);
  nets::ThinPartsOptions& o = t.options;
  o.device = device;
  o.extractions.clear();
  for (const std::string& mode : t.modes)
    for (int res : t.resolutions) {
      if ((mode != "dense") && res % 8 != 0)
        throw InputError("--res", std::to_string(res) + " is not a multiple of 8 (the sparse hierarchy's coarsest level)");
      o.extractions.push_back(nets::thinPartsExtraction(mode, res));
      o.extractions.back().mesh.threads = std::max(1, a.threads);
    }
  std::vector<nets::ThinPartsInstance> instances;
  for (const std::string& dir : a.dataDirs)
    for (auto& i : nets::loadThinPartsInstances(dir, a.split, a.maxPerCategory)) instances.push_back(std::move(i));
  TrainingProgressBar bar("thin parts (fit, mesh, measure)", static_cast<int>(instances.size()), std::cerr);
  bar.update(0);
  o.progress = [&](int done, int) { bar.update(done); };
  const auto t0 = std::chrono::steady_clock::now();
  nlohmann::json result = nets::runThinPartsBenchmark(model, instances, o);
  bar.finish();
  result["model"] = a.model;
  result["data"] = a.dataDirs;
  result["split"] = a.split;
  writeBytesAtomically(a.out, result.dump(1) + "\n");
  std::cout << nets::thinPartsTable(result) << "\n" << instances.size() << " instances in "
            << duration(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count())
            << "; wrote " << a.out << "\n";
}

void registerField(CLI::App& app) {
  auto a = std::make_shared<FieldArgs>();
  CLI::App* field = app.add_subcommand("field", "use a trained deformable template field");
  field->require_subcommand(1);
  auto common = [&](CLI::App* c) {
    addFieldOption(c, a->model);
    addRenamedOption(c, "--model", "--field");
    addDeviceOption(c, a->device);
    addThreadsOption(c, a->threads);
    c->parse_complete_callback([a] {
      nets::configureTorchThreads(a->threads);
      requireOutputFolder(a->out, "--out");  // before the work, not after it
    });
  };
  CLI::App* mesh = field->add_subcommand("mesh", "marching cubes of a template, an instance or a code");
  common(mesh);
  mesh->add_option("--category", a->category, "the category template g_i");
  mesh->add_option("--instance", a->instance, "a training instance's code");
  mesh->add_option("--code", a->code, "a code JSON from `dtf field fit`");
  mesh->add_option("--interpolate", a->interpolate, "blend towards this training instance");
  mesh->add_option("--t", a->t, "blend weight 0..1 for --interpolate")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  // Any resolution gives the exact mesh; the sparse hierarchy halves it while it stays even and
  // at least 8 per axis, so 8 * 2^k skips the most field evaluations.
  mesh->add_option("--res", a->viewResolution,
                   "cells per axis (sparse is fastest at 8 * 2^k such as 64 or 128: it halves the grid while even; "
                   "an odd one evaluates every point, like --dense)")
      ->check(CLI::Range(2, 1024))
      ->capture_default_str();
  mesh->add_flag("--dense", a->dense, "dense marching cubes instead of sparse");
  mesh->add_option("--out", a->out, "mesh file (.glb, .gltf, .ply, .obj)")->required();
  mesh->callback([a] { runMesh(*a); });

  CLI::App* fit = field->add_subcommand("fit", "infer a deformation code from an observed point cloud");
  common(fit);
  fit->add_option("--points", a->points, "points in the canonical frame (.ply or .obj vertices)")->required();
  fit->add_option("--category", a->category, "category (default: try all six, keep the best)");
  fit->add_option("--view-dir", a->viewDir, "x,y,z camera viewing direction (adds free-space points)");
  fit->add_option("--out", a->out, "code JSON")->required();
  fit->callback([a] { runFit(*a); });

  CLI::App* eval = field->add_subcommand("eval", "shape benchmark on unseen instances -> FIELD.json");
  common(eval);
  eval->add_option("--data", a->data, "data set folder")->required();
  eval->add_option("--split", a->split, "instance split")->capture_default_str();
  eval->add_option("--from", a->from, "fit codes from full SDF samples or a partial view")
      ->check(CLI::IsMember({"sdf", "partial"}))
      ->capture_default_str();
  eval->add_option("--res", a->resolution, "marching-cubes resolution of the reconstructions")
      ->check(CLI::Range(2, 1024))
      ->capture_default_str();
  eval->add_option("--max-per-category", a->maxPerCategory, "at most N instances per category (0 = all)")
      ->capture_default_str();
  eval->add_option("--out", a->out, "FIELD.json")->required();
  eval->callback([a] { runEval(*a); });

  CLI::App* exp = field->add_subcommand("export", "write the weights in the plain .dtfw format");
  common(exp);
  exp->add_option("--out", a->out, "FILE.dtfw")->required();
  exp->callback([a] { runExport(*a); });

  CLI::App* bench = field->add_subcommand("bench-mesh", "time mesh extraction, 64^3 and 128^3, dense vs sparse");
  common(bench);
  bench->add_option("--category", a->category, "which category's first instance (default mug)");
  bench->add_option("--repeats", a->repeats, "runs per setting (the median is reported)")->capture_default_str();
  bench->add_option("--resolutions", a->benchResolutions, "grid resolutions to time (default 32 64 128)")
      ->check(CLI::Range(2, 512));
  bench->callback([a] { runBenchMesh(*a); });

  CLI::App* pics = field->add_subcommand("pictures", "templates, reconstructions, interpolation strip (PNG)");
  common(pics);
  pics->add_option("--data", a->dataDirs, "data set folder(s) (reconstructions of their --split; one row pair each)")->required();
  pics->add_option("--split", a->split, "instance split for the reconstructions")->capture_default_str();
  pics->add_option("--res", a->viewResolution, "marching-cubes resolution")->check(CLI::Range(2, 1024))->capture_default_str();
  pics->add_option("--pair", a->pair, "A,B: training instances to interpolate (default: the first two mugs)");
  // No default: the shipped pictures are tracked files in screenshots/, not to be overwritten by a trial run.
  pics->add_option("--out", a->outDir, "folder for the PNGs (created when missing)")->required();
  addRenamedOption(pics, "--out-dir", "--out");
  pics->callback([a] { runPictures(*a); });

  auto thin = std::make_shared<ThinPartsArgs>();
  CLI::App* parts = field->add_subcommand(
      "thin-parts", "do reconstructions keep the truth's thin walls, lids and handles? (pieces, coverage) -> JSON");
  common(parts);
  parts->add_option("--data", a->dataDirs, "data set folder(s), e.g. one per seed (instances/index.json)")->required();
  parts->add_option("--split", a->split, "instance split")->capture_default_str();
  parts->add_option("--max-per-category", a->maxPerCategory, "at most N instances per category and data set (0 = all)")
      ->capture_default_str();
  parts->add_option("--extract", thin->modes, "extraction(s): sparse, dense, walk (surface walk), walk+grid (the viewer's)")
      ->check(CLI::IsMember({"sparse", "dense", "walk", "walk+grid"}))
      ->capture_default_str();
  parts->add_option("--res", thin->resolutions, "marching-cubes resolution(s), each measured with every --extract")
      ->check(CLI::Range(8, 512))
      ->capture_default_str();
  parts->add_option("--thin-mm", thin->options.measure.thinMm, "thin structure: local thickness under this (metric mm)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  parts->add_option("--within-mm", thin->options.measure.withinMm, "covered: truth surface this close to the reconstruction")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  parts->add_option("--samples", thin->options.measure.surfaceSamples, "truth surface samples per instance")
      ->check(CLI::Range(100, 10000000))
      ->capture_default_str();
  parts->add_option("--codes", thin->options.codes, "fit (from the SDF samples) or trained (training instances' own codes)")
      ->check(CLI::IsMember({"fit", "trained"}))
      ->capture_default_str();
  parts->add_option("--fit-steps", thin->options.fitSteps, "code-fit steps (0 = the model's)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  parts->add_option("--out", a->out, "result JSON")->required();
  parts->callback([a, thin] { runThinParts(*a, *thin); });
}

}  // namespace
DTF_REGISTER_COMMAND(registerField)
}  // namespace dtf::cli
