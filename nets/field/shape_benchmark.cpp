#include "nets/field/shape_benchmark.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include "core/geometry/chamfer_distance.h"
#include "core/geometry/surface_sampling.h"
#include "core/samples/partial_view.h"
#include "nets/field/code_inference.h"
#include "nets/field/query.h"

namespace dtf::nets {
namespace {

const char* kMethods[] = {"template_only", "deepsdf", "field", "floor"};

nlohmann::json stats(const std::map<std::string, std::vector<double>>& perCategory) {
  nlohmann::json j;
  std::vector<double> means;
  for (const auto& [cat, values] : perCategory) {
    double m = 0;
    for (double v : values) m += v;
    m /= static_cast<double>(values.size());
    j["per_category"][cat] = m;
    means.push_back(m);
  }
  double mean = 0, var = 0;
  for (double m : means) mean += m;
  mean /= std::max<size_t>(1, means.size());
  for (double m : means) var += (m - mean) * (m - mean);
  j["mean"] = mean;
  j["std"] = means.size() > 1 ? std::sqrt(var / static_cast<double>(means.size())) : 0.0;
  return j;
}

}  // namespace

nlohmann::json runShapeBenchmark(FieldModel& model, const std::vector<BenchmarkInstance>& instances,
                                 const ShapeBenchmarkOptions& o) {
  if (o.from != "sdf" && o.from != "partial") throw std::invalid_argument("--from must be sdf or partial");
  std::map<std::string, std::map<std::string, std::vector<double>>> sparseCd, denseCd;
  nlohmann::json perInstance = nlohmann::json::array();
  double fitMsDeepSdf = 0, fitMsField = 0, meshMs = 0;
  int meshes = 0;
  FieldMeshOptions meshOptions;
  meshOptions.resolution = o.resolution;
  for (size_t k = 0; k < instances.size(); ++k) {
    const auto& inst = instances[k];
    const std::string cat = categoryName(inst.shape.category);
    const uint32_t seed = o.seed + 1000 * static_cast<uint32_t>(k);
    CodeFitData data;
    if (o.from == "sdf") {
      data = fitDataFromSdfSamples(inst.shape.samples);
    } else {
      PartialView view = partialView(inst.truth, randomViewDirection(seed), o.partialPoints, o.partialNoise, seed);
      data = fitDataFromObservedPoints(view.points, view.viewDirection, seed);
    }
    CodeFitResult deep = fitCode(model, inst.shape.category, FitTarget::TemplateCode, data, o.device, seed);
    CodeFitResult field = fitCode(model, inst.shape.category, FitTarget::DeformationCode, data, o.device, seed);
    fitMsDeepSdf += deep.milliseconds;
    fitMsField += field.milliseconds;
    std::map<std::string, FieldCode> codes{{"template_only", categoryTemplateCode(model, inst.shape.category)},
                                           {"deepsdf", deep.code},
                                           {"field", field.code}};
    auto truthSparse = sampleSurfaceUniform(inst.truth, o.points, seed + 1);
    auto truthDense = sampleSurfaceUniform(inst.truth, o.densePoints, seed + 2);
    nlohmann::json row{{"name", inst.shape.name}, {"category", cat}};
    for (const char* method : kMethods) {
      std::vector<Eigen::Vector3f> a, b;
      if (std::string(method) == "floor") {
        a = sampleSurfaceUniform(inst.truth, o.points, seed + 3);
        b = sampleSurfaceUniform(inst.truth, o.densePoints, seed + 4);
      } else {
        auto t0 = std::chrono::steady_clock::now();
        TriangleMesh mesh = extractFieldMesh(model, codes.at(method), meshOptions, o.device);
        meshMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        ++meshes;
        if (mesh.empty()) {
          // An empty reconstruction counts as the worst case seen: a point at the centre.
          a = b = {Eigen::Vector3f::Zero()};
        } else {
          a = sampleSurfaceUniform(mesh, o.points, seed + 5);
          b = sampleSurfaceUniform(mesh, o.densePoints, seed + 6);
        }
      }
      double cd = chamferDistance(a, truthSparse).total() * 1e3;
      double dense = chamferDistance(b, truthDense).total() * 1e3;
      sparseCd[method][cat].push_back(cd);
      denseCd[method][cat].push_back(dense);
      row["chamfer_x1e3"][method] = cd;
      row["dense_chamfer_x1e3"][method] = dense;
    }
    perInstance.push_back(row);
    if (o.progress) o.progress(static_cast<int>(k + 1), static_cast<int>(instances.size()));
  }
  nlohmann::json out;
  for (const char* method : kMethods) {
    out["chamfer_x1e3"][method] = stats(sparseCd[method]);
    out["dense_chamfer_x1e3"][method] = stats(denseCd[method]);
  }
  const double n = std::max<size_t>(1, instances.size());
  out["protocol"] = {{"from", o.from},
                     {"points", o.points},
                     {"dense_points", o.densePoints},
                     {"sampler", "uniform random, area-weighted (sampleSurfaceUniform)"},
                     {"frame", "canonical, box diagonal 1"},
                     {"mesh_resolution", o.resolution},
                     {"instances", instances.size()},
                     {"mean_std_over", "the per-category means"},
                     {"inference_steps", model.net->config.inferenceSteps},
                     {"inference_points", model.net->config.inferencePoints}};
  if (o.from == "partial") {
    out["protocol"]["partial_points"] = o.partialPoints;
    out["protocol"]["partial_noise"] = o.partialNoise;
  }
  out["timing_ms"] = {{"fit_deepsdf_mean", fitMsDeepSdf / n},
                      {"fit_field_mean", fitMsField / n},
                      {"mesh_mean", meshMs / std::max(1, meshes)}};
  out["per_instance"] = perInstance;
  return out;
}

std::string shapeBenchmarkTable(const nlohmann::json& r) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3);
  for (const char* metric : {"chamfer_x1e3", "dense_chamfer_x1e3"}) {
    s << metric << " (" << r["protocol"].value("from", "") << ")\n";
    s << std::left << std::setw(15) << "method";
    std::vector<std::string> cats;
    for (auto it = r[metric]["floor"]["per_category"].begin(); it != r[metric]["floor"]["per_category"].end(); ++it)
      cats.push_back(it.key());
    for (const auto& c : cats) s << std::setw(9) << c;
    s << "mean +- std\n";
    for (const char* m : kMethods) {
      s << std::setw(15) << m;
      for (const auto& c : cats) s << std::setw(9) << r[metric][m]["per_category"][c].get<double>();
      s << r[metric][m]["mean"].get<double>() << " +- " << r[metric][m]["std"].get<double>() << "\n";
    }
    s << "\n";
  }
  return s.str();
}

}  // namespace dtf::nets
