#include "nets/pipeline/evaluation.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/eval/metrics_report.h"
#include "core/geometry/chamfer_distance.h"
#include "core/geometry/surface_sampling.h"
#include "core/io/mesh_file.h"
#include "core/io/nocs_frame_reader.h"

namespace dtf::nets {

namespace {
double maskIou(const cv::Mat& a, const cv::Mat& b) {
  const int inter = cv::countNonZero(a & b);
  const int uni = cv::countNonZero(a | b);
  return uni > 0 ? static_cast<double>(inter) / uni : 0.0;
}

std::pair<double, double> meanStd(const std::vector<double>& v) {
  if (v.empty()) return {NAN, NAN};
  double m = 0, s = 0;
  for (double x : v) m += x;
  m /= v.size();
  for (double x : v) s += (x - m) * (x - m);
  return {m, std::sqrt(s / v.size())};
}
}  // namespace

double PipelineEvaluation::fps() const {
  const double ms = time.totalMs();
  return ms > 0 ? frames / (ms / 1000.0) : 0.0;
}

nlohmann::json PipelineEvaluation::toJson() const {
  nlohmann::json perCat = nlohmann::json::object();
  std::vector<double> categoryMeans;
  for (const auto& [cat, values] : chamferX1e3) {
    auto [m, s] = meanStd(values);
    perCat[categoryName(cat)] = {{"mean", m}, {"std", s}, {"objects", values.size()}};
    categoryMeans.push_back(m);
  }
  auto [m, s] = meanStd(categoryMeans);  // mean +- std over the categories, as the paper's Table 2
  auto msPerFrame = [&](double total) { return frames > 0 ? total / frames : 0.0; };
  // Unscored, the metrics would read as zeros of a bad model: null says there was nothing to score.
  return {{"scored", scored},
          {"exact", scored ? nlohmann::json(metricsToJson(exact)) : nlohmann::json(nullptr)},
          {"nocs", scored ? nlohmann::json(metricsToJson(nocs)) : nlohmann::json(nullptr)},
          {"chamfer_x1e3", {{"mean", categoryMeans.empty() ? nlohmann::json(nullptr) : nlohmann::json(m)},
                            {"std", categoryMeans.empty() ? nlohmann::json(nullptr) : nlohmann::json(s)},
                            {"per_category", perCat},
                            {"points", 1024},
                            {"sampler", "uniform random on both meshes"}}},
          {"fps", fps()},
          {"frames", frames},
          {"dropped_objects", droppedObjects},
          {"dropped_as_distractors", droppedDistractors},
          {"ms_per_frame",
           {{"detector", msPerFrame(time.detectorMs)},
            {"peaks", msPerFrame(time.peaksMs)},
            {"object_points", msPerFrame(time.pointsMs)},
            {"point_classifier", msPerFrame(time.classifierMs)},
            {"category_check", msPerFrame(time.categoryMs)},
            {"heading_check", msPerFrame(time.headingMs)},
            {"pose", msPerFrame(time.poseMs)},
            {"refine", msPerFrame(time.refineMs)},
            {"code", msPerFrame(time.codeMs)},
            {"mesh", msPerFrame(time.meshMs)},
            {"total", msPerFrame(time.totalMs())}}}};
}

std::string PipelineEvaluation::table() const {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1);
  if (!scored) {
    size_t objects = 0;
    for (const EvalFrame& f : predictions) objects += f.objects.size();
    s << "no ground truth: " << objects << " object(s) predicted, nothing scored\n";
  }
  for (const auto* m : {&exact, &nocs}) {
    if (!scored) break;
    s << (m == &exact ? "IoU: exact oriented boxes\n" : "IoU: as the NOCS code computes it\n");
    s << std::left << std::setw(10) << "category" << std::right;
    for (const char* h : {"IoU25", "IoU50", "IoU75", "5/2", "5/5", "10/2", "10/5", "10/10", "CDx1e3"}) s << std::setw(8) << h;
    s << "\n";
    std::vector<double> cds;
    for (const auto& [cat, cm] : m->perCategory) {
      s << std::left << std::setw(10) << categoryName(cat) << std::right;
      for (double ap : cm.ap) s << std::setw(8) << ap;
      auto it = chamferX1e3.find(cat);
      const double cd = it == chamferX1e3.end() ? NAN : meanStd(it->second).first;
      if (!std::isnan(cd)) cds.push_back(cd);
      s << std::setw(8) << std::setprecision(2) << cd << std::setprecision(1) << "\n";
    }
    s << std::left << std::setw(10) << "mean" << std::right;
    for (double ap : m->mAP) s << std::setw(8) << ap;
    s << std::setw(8) << std::setprecision(2) << meanStd(cds).first << std::setprecision(1) << "\n\n";
  }
  s << std::setprecision(2) << "FPS (detector + pose" << (time.refineMs > 0 ? " + refinement" : "") << "): " << fps()
    << " over " << frames << " frames\n";
  return s.str();
}

void writePipelineObjects(const std::filesystem::path& dir, const PipelineEvaluation& ev) {
  if (std::filesystem::exists(dir) && !std::filesystem::is_directory(dir))
    throw InputError(dir.string(), "is a file: --objects needs a folder for gt.json and pred.json");
  std::filesystem::create_directories(dir);
  nlohmann::json pred = nlohmann::json::parse(evalJsonString(ev.predictions, EvalFileKind::Prediction));
  for (size_t f = 0; f < ev.details.size(); ++f)
    for (size_t i = 0; i < ev.details[f].size(); ++i) {
      const PredictionDetail& d = ev.details[f][i];
      nlohmann::json& o = pred["frames"][f]["objects"][i];
      o["detected_category"] = categoryName(d.detectedCategory);
      o["points"] = d.points;
      if (!d.heatmapScores.empty()) o["heatmap_scores"] = d.heatmapScores;
      if (d.pointProbabilities) o["point_probabilities"] = *d.pointProbabilities;
    }
  if (ev.scored) writeEvalFile(dir / "gt.json", ev.truths, EvalFileKind::GroundTruth);
  writeBytesAtomically(dir / "pred.json", pred.dump(1) + "\n");
}

PipelineEvaluation evaluatePipeline(DetectorModel* detector, PoseNetwork& pose, FieldModel& field,
                                    const std::filesystem::path& dataDir, const std::string& split,
                                    const PipelineEvalOptions& o, const std::function<void(int, int)>& progress) {
  std::vector<std::string> prefixes = listNocsFrames(dataDir / "scenes" / split);
  if (o.maxFrames > 0 && static_cast<int>(prefixes.size()) > o.maxFrames) prefixes.resize(o.maxFrames);
  PipelineOptions po = o.pipeline;
  po.meshes = o.chamfer;
  PipelineEvaluation ev;
  ev.scored = o.groundTruth;
  const FrameReadOptions read{o.groundTruth ? FrameAnnotations::Required : FrameAnnotations::Auto};
  std::vector<EvalFrame>& truths = ev.truths;
  std::vector<EvalFrame>& predictions = ev.predictions;
  std::map<std::string, std::vector<Eigen::Vector3f>> truthPoints;  // cached per instance
  for (size_t f = 0; f < prefixes.size(); ++f) {
    RgbdFrame frame = readNocsFrame(prefixes[f], read);
    const std::string id = std::filesystem::path(prefixes[f]).filename().string();
    EvalFrame truth{id, {}}, pred{id, {}};
    if (frame.gt)
      for (const GtObject& g : *frame.gt)
        if (g.category != Category::Distractor) truth.objects.push_back({g.category, g.pose, g.handleVisible, 1.0});
    std::vector<Detection> dets;
    DetectionTiming dt;  // zero for ground-truth masks
    if (detector) dets = detector->detect(frame, &dt);
    else dets = detectionsFromGroundTruth(frame, field);
    PipelineResult r = estimateObjects(pose, field, frame, dets, po);
    r.timing.detectorMs = dt.networkMs;
    r.timing.peaksMs = dt.decodeMs;
    ev.time += r.timing;
    ev.droppedObjects += static_cast<int>(r.dropped.size());
    for (const PipelineDrop& d : r.dropped) ev.droppedDistractors += d.distractor;
    std::vector<PredictionDetail> details;
    for (const PipelineObject& obj : r.objects) {
      pred.objects.push_back({obj.category, obj.pose, true, obj.score});
      details.push_back({obj.detectedCategory, obj.pointProbabilities, obj.points,
                         dets[static_cast<size_t>(obj.detection)].categoryScores});
    }
    ev.details.push_back(std::move(details));
    if (o.chamfer && frame.gt) {
      for (const GtObject& g : *frame.gt) {
        if (g.category == Category::Distractor || g.model.empty() || g.instanceId < 0) continue;
        cv::Mat truthMask = frame.mask == g.instanceId;
        const PipelineObject* best = nullptr;
        double bestIou = o.minMaskIou;
        for (const PipelineObject& obj : r.objects) {
          if (obj.category != g.category || obj.mesh.empty()) continue;
          const double iou = maskIou(dets[obj.detection].mask > 0, truthMask);
          if (iou > bestIou) bestIou = iou, best = &obj;
        }
        if (!best) continue;
        auto& tp = truthPoints[g.model];
        if (tp.empty()) {
          const auto file = dataDir / "instances" / split / (g.model + ".ply");
          if (!std::filesystem::exists(file)) continue;
          tp = sampleSurfaceUniform(readTriangleMesh(file), o.chamferPoints, 17);
        }
        std::vector<Eigen::Vector3f> rp = sampleSurfaceUniform(best->mesh, o.chamferPoints, 23);
        ev.chamferX1e3[g.category].push_back(chamferDistance(rp, tp).total() * 1e3);
      }
    }
    truths.push_back(std::move(truth));
    predictions.push_back(std::move(pred));
    ++ev.frames;
    if (progress) progress(static_cast<int>(f + 1), static_cast<int>(prefixes.size()));
  }
  if (ev.scored) {
    ev.exact = evaluateNocs(truths, predictions, IouMode::Exact);
    ev.nocs = evaluateNocs(truths, predictions, IouMode::Nocs);
  }
  return ev;
}

}  // namespace dtf::nets
