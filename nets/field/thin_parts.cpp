#include "nets/field/thin_parts.h"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <map>
#include <memory>
#include <sstream>

#include "core/common/error.h"
#include "core/data/instance_set.h"
#include "core/data/metric_shape.h"
#include "core/field/field_evaluator.h"
#include "core/field/field_weights.h"
#include "core/io/mesh_file.h"
#include "nets/field/code_inference.h"
#include "nets/field/query.h"
#include "nets/field/weights_export.h"

namespace dtf::nets {

ThinPartsExtraction thinPartsExtraction(const std::string& mode, int resolution) {
  ThinPartsExtraction e;
  e.name = mode + "-" + std::to_string(resolution);
  e.mesh.resolution = resolution;
  e.mesh.normals = false;
  if (mode == "dense") {
    e.mesh.sparse = false;
  } else if (mode == "walk" || mode == "walk+grid") {
    e.mesh.walkLevels = 1;
    e.templateGrid = mode == "walk+grid";
  } else if (mode != "sparse") {
    throw std::invalid_argument("unknown extraction '" + mode + "' (sparse, dense, walk, walk+grid)");
  }
  return e;
}

std::vector<ThinPartsInstance> loadThinPartsInstances(const std::filesystem::path& data, const std::string& split,
                                                      int maxPerCategory) {
  const auto wanted = splitFromName(split);
  if (!wanted) throw InputError("--split", "unknown split '" + split + "' (train, val, test)");
  std::vector<ThinPartsInstance> out;
  std::map<Category, int> perCategory;
  for (const InstanceRecord& r : readInstanceIndex(data)) {
    if (r.split != *wanted) continue;
    // The thin-part truth is the generator's analytic SDF and parts, which a mesh instance
    // (a NOCS model, a scan) does not have.
    if (r.source != "procedural" || r.params.empty()) continue;
    if (maxPerCategory > 0 && perCategory[r.category] >= maxPerCategory) continue;
    ++perCategory[r.category];
    ThinPartsInstance i;
    i.name = r.name;
    i.data = data.string();
    i.category = r.category;
    i.truth = readTriangleMesh(r.meshFile);
    i.samples = readSdfSamples(r.samplesFile);
    i.params = r.params;
    i.metricScale = r.metricScale;
    out.push_back(std::move(i));
  }
  if (out.empty()) throw InputError((data / "instances" / "index.json").string(), "has no procedural instance (one with shape parameters) of split '" + split + "'");
  return out;
}

namespace {

nlohmann::json median(std::vector<double> v);

struct Totals {
  int instances = 0, truthPieces = 0, reconPieces = 0, piecesMatch = 0;
  long samples = 0, covered = 0, thinSamples = 0, thinCovered = 0, fieldOpen = 0, fieldTested = 0;
  std::map<std::string, std::pair<long, long>> parts;  // name -> thin samples, covered
  std::vector<double> wallRatio, fieldMinMm;           // per instance with thin samples (medians)
  double meshMs = 0;
  void add(const ThinStructureResult& r, double ms) {
    ++instances;
    truthPieces += r.truthPieces;
    reconPieces += r.reconPieces;
    piecesMatch += r.truthPieces == r.reconPieces;
    samples += r.samples;
    covered += r.covered;
    thinSamples += r.thinSamples;
    thinCovered += r.thinCovered;
    for (const auto& p : r.parts) {
      parts[p.name].first += p.thinSamples;
      parts[p.name].second += p.thinCovered;
    }
    meshMs += ms;
  }
  nlohmann::json json() const {
    auto share = [](long a, long b) { return b > 0 ? nlohmann::json(static_cast<double>(a) / b) : nlohmann::json(nullptr); };
    nlohmann::json j{{"instances", instances},
                     {"truth_pieces_mean", instances ? static_cast<double>(truthPieces) / instances : 0.0},
                     {"recon_pieces_mean", instances ? static_cast<double>(reconPieces) / instances : 0.0},
                     {"pieces_match", piecesMatch},
                     {"thin_samples", thinSamples},
                     {"thin_coverage", share(thinCovered, thinSamples)},
                     {"coverage", share(covered, samples)},
                     {"thin_field_open", share(fieldOpen, fieldTested)},
                     {"field_wall_ratio_median", median(wallRatio)},
                     {"field_min_mm_median", median(fieldMinMm)},
                     {"mesh_ms_mean", instances ? meshMs / instances : 0.0}};
    for (const auto& [name, p] : parts) j["thin_coverage_by_part"][name] = share(p.second, p.first);
    return j;
  }
};

nlohmann::json median(std::vector<double> v) {
  if (v.empty()) return nullptr;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

nlohmann::json resultJson(const ThinStructureResult& r) {
  nlohmann::json j{{"truth_pieces", r.truthPieces},      {"recon_pieces", r.reconPieces},
                   {"truth_pieces_all", r.truthPiecesAll}, {"recon_pieces_all", r.reconPiecesAll},
                   {"samples", r.samples},               {"covered", r.covered},
                   {"thin_samples", r.thinSamples},      {"thin_covered", r.thinCovered}};
  for (const auto& p : r.parts) j["thin_by_part"][p.name] = {{"samples", p.thinSamples}, {"covered", p.thinCovered}};
  return j;
}

}  // namespace

nlohmann::json runThinPartsBenchmark(FieldModel& model, const std::vector<ThinPartsInstance>& instances,
                                     const ThinPartsOptions& o) {
  if (o.extractions.empty()) throw std::invalid_argument("runThinPartsBenchmark: no extraction to measure");
  if (o.codes != "fit" && o.codes != "trained") throw std::invalid_argument("codes must be fit or trained");
  const field::FieldWeights weights = field::parseFieldWeights(fieldWeightsBytes(model), "field model in memory");
  std::map<Category, std::shared_ptr<const field::TemplateGrid>> grids;
  std::map<std::string, std::map<std::string, Totals>> totals;  // extraction -> category -> totals
  nlohmann::json perInstance = nlohmann::json::array();
  const int savedSteps = model.net->config.inferenceSteps;
  if (o.fitSteps > 0) model.net->config.inferenceSteps = o.fitSteps;
  double fitMs = 0;
  try {
    for (size_t k = 0; k < instances.size(); ++k) {
      const ThinPartsInstance& inst = instances[k];
      const std::string cat = categoryName(inst.category);
      FieldCode code;
      if (o.codes == "trained") {
        const int index = model.instanceIndex(inst.name);
        if (index < 0) throw InputError(inst.data, "instance " + inst.name + " is not one the model was trained on");
        code = instanceFieldCode(model, index);
      } else {
        const CodeFitResult fit = fitCode(model, inst.category, FitTarget::DeformationCode,
                                          fitDataFromSdfSamples(inst.samples), o.device);
        fitMs += fit.milliseconds;
        code = fit.code;
      }
      // The exact SDF and parts of the truth, as its generator defines them (shape_instance.cpp).
      auto metric = std::make_shared<MetricShape>(buildMetricShape(inst.category, inst.params));
      const Eigen::Vector3f centre = metric->bounds.center();
      const float L = metric->bounds.sizes().norm();
      ThinStructureTruth truth;
      truth.mesh = &inst.truth;
      truth.sdf = [metric, centre, L](const Eigen::Vector3f& p) { return metric->eval(p * L + centre, nullptr) / L; };
      truth.part = [metric, centre, L](const Eigen::Vector3f& p) {
        int part = 0;
        metric->eval(p * L + centre, &part);
        return part;
      };
      truth.partNames = metric->partNames;
      truth.metricScale = inst.metricScale;
      const field::FieldEvaluator exact(weights, code);
      const BatchedField exactField = exact.batched();
      nlohmann::json row{{"name", inst.name}, {"category", cat}, {"data", inst.data}};
      for (size_t e = 0; e < o.extractions.size(); ++e) {
        const ThinPartsExtraction& x = o.extractions[e];
        auto t0 = std::chrono::steady_clock::now();
        std::unique_ptr<field::FieldEvaluator> withGrid;
        if (x.templateGrid) {
          auto& grid = grids[inst.category];
          if (!grid) grid = field::FieldEvaluator::buildTemplateGrid(weights, code.templateCode, {}, x.mesh.threads);
          withGrid = std::make_unique<field::FieldEvaluator>(weights, code, grid);
        }
        const TriangleMesh mesh = field::extractShapeMesh(withGrid ? *withGrid : exact, x.mesh);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        // The field test does not depend on the extraction: once per instance.
        const ThinStructureResult r = measureThinStructure(truth, mesh, o.measure, e == 0 ? &exactField : nullptr);
        Totals& t = totals[x.name][cat];
        t.add(r, ms);
        if (r.thinFieldOpen >= 0) {
          row["thin_field_open"] = r.thinFieldOpen;
          row["field_wall_ratio_median"] = r.fieldWallRatioMedian;
          row["field_min_mm_median"] = r.fieldMinMmMedian;
          for (const ThinPartsExtraction& y : o.extractions) {
            Totals& u = totals[y.name][cat];
            u.fieldOpen += r.thinFieldOpen;
            u.fieldTested += r.thinSamples;
            if (r.thinSamples > 0) {
              u.wallRatio.push_back(r.fieldWallRatioMedian);
              u.fieldMinMm.push_back(r.fieldMinMmMedian);
            }
          }
        }
        row["extractions"][x.name] = resultJson(r);
        row["extractions"][x.name]["mesh_ms"] = ms;
      }
      perInstance.push_back(row);
      if (o.progress) o.progress(static_cast<int>(k + 1), static_cast<int>(instances.size()));
    }
  } catch (...) {
    model.net->config.inferenceSteps = savedSteps;
    throw;
  }
  nlohmann::json out;
  out["protocol"] = {{"codes", o.codes},
                     {"fit_steps", model.net->config.inferenceSteps},
                     {"surface_samples", o.measure.surfaceSamples},
                     {"thin_mm", o.measure.thinMm},
                     {"within_mm", o.measure.withinMm},
                     {"speck_fraction", o.measure.speckFraction},
                     {"instances", instances.size()},
                     {"fit_ms_mean", fitMs / std::max<size_t>(1, instances.size())}};
  model.net->config.inferenceSteps = savedSteps;
  for (const ThinPartsExtraction& x : o.extractions) {
    out["protocol"]["extractions"].push_back({{"name", x.name},
                                              {"resolution", x.mesh.resolution},
                                              {"sparse", x.mesh.sparse},
                                              {"walk_levels", x.mesh.walkLevels},
                                              {"template_grid", x.templateGrid}});
    Totals all;
    for (const auto& [cat, t] : totals[x.name]) {
      out["summary"][x.name][cat] = t.json();
      all.instances += t.instances, all.truthPieces += t.truthPieces, all.reconPieces += t.reconPieces;
      all.piecesMatch += t.piecesMatch, all.samples += t.samples, all.covered += t.covered;
      all.thinSamples += t.thinSamples, all.thinCovered += t.thinCovered, all.fieldOpen += t.fieldOpen;
      all.fieldTested += t.fieldTested, all.meshMs += t.meshMs;
      all.wallRatio.insert(all.wallRatio.end(), t.wallRatio.begin(), t.wallRatio.end());
      all.fieldMinMm.insert(all.fieldMinMm.end(), t.fieldMinMm.begin(), t.fieldMinMm.end());
    }
    out["summary"][x.name]["all"] = all.json();
  }
  out["per_instance"] = perInstance;
  return out;
}

std::string thinPartsTable(const nlohmann::json& r) {
  std::ostringstream s;
  auto percent = [](const nlohmann::json& v) {
    if (v.is_null()) return std::string("-");
    std::ostringstream p;
    p << std::fixed << std::setprecision(1) << 100 * v.get<double>();
    return p.str();
  };
  auto ratio = [](const nlohmann::json& v) {
    if (v.is_null()) return std::string("-");
    std::ostringstream p;
    p << std::fixed << std::setprecision(2) << v.get<double>();
    return p.str();
  };
  const auto& protocol = r.at("protocol");
  s << "thin = local thickness under " << protocol.at("thin_mm").get<double>() << " mm; covered = within "
    << protocol.at("within_mm").get<double>() << " mm of the reconstruction; pieces of at least "
    << 100 * protocol.at("speck_fraction").get<double>() << "% of the area; codes: " << protocol.at("codes").get<std::string>()
    << "\n";
  for (const auto& x : protocol.at("extractions")) {
    const std::string name = x.at("name").get<std::string>();
    s << "\n" << name << "\n"
      << std::left << std::setw(9) << "category" << std::right << std::setw(6) << "inst" << std::setw(13) << "pieces t/r"
      << std::setw(8) << "match" << std::setw(10) << "thin %" << std::setw(9) << "all %" << std::setw(12) << "field open"
      << std::setw(12) << "wall ratio" << std::setw(9) << "mesh ms" << "  thin % by part\n";
    for (const auto& [cat, t] : r.at("summary").at(name).items()) {
      if (cat == "all") continue;
      std::ostringstream pieces, parts;
      pieces << std::fixed << std::setprecision(2) << t.at("truth_pieces_mean").get<double>() << "/"
             << t.at("recon_pieces_mean").get<double>();
      if (t.contains("thin_coverage_by_part"))
        for (const auto& [part, v] : t.at("thin_coverage_by_part").items())
          if (!v.is_null()) parts << part << " " << percent(v) << "  ";
      s << std::left << std::setw(9) << cat << std::right << std::setw(6) << t.at("instances").get<int>() << std::setw(13)
        << pieces.str() << std::setw(8) << t.at("pieces_match").get<int>() << std::setw(10) << percent(t.at("thin_coverage"))
        << std::setw(9) << percent(t.at("coverage")) << std::setw(12) << percent(t.at("thin_field_open")) << std::setw(12)
        << ratio(t.at("field_wall_ratio_median")) << std::setw(9) << std::fixed << std::setprecision(0) << t.at("mesh_ms_mean").get<double>() << "  " << parts.str() << "\n";
    }
    const auto& a = r.at("summary").at(name).at("all");
    std::ostringstream pieces;
    pieces << std::fixed << std::setprecision(2) << a.at("truth_pieces_mean").get<double>() << "/"
           << a.at("recon_pieces_mean").get<double>();
    s << std::left << std::setw(9) << "all" << std::right << std::setw(6) << a.at("instances").get<int>() << std::setw(13)
      << pieces.str() << std::setw(8) << a.at("pieces_match").get<int>() << std::setw(10) << percent(a.at("thin_coverage"))
      << std::setw(9) << percent(a.at("coverage")) << std::setw(12) << percent(a.at("thin_field_open")) << std::setw(12)
      << ratio(a.at("field_wall_ratio_median")) << std::setw(9) << std::fixed << std::setprecision(0) << a.at("mesh_ms_mean").get<double>() << "\n";
  }
  return s.str();
}

}  // namespace dtf::nets
