#include "core/eval/eval_file.h"

#include <Eigen/Dense>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <map>
#include <set>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/text_file.h"

namespace dtf {

namespace {

using nlohmann::json;

std::vector<double> numbers(const json& object, const char* key, size_t count, const std::string& where) {
  if (!object.contains(key)) throw InputError(where, std::string("missing field \"") + key + "\"");
  const json& v = object.at(key);
  if (!v.is_array() || v.size() != count)
    throw InputError(where, std::string("field \"") + key + "\" must be an array of " + std::to_string(count) + " numbers");
  std::vector<double> out;
  for (const json& x : v) {
    if (!x.is_number()) throw InputError(where, std::string("field \"") + key + "\" holds a non-number");
    out.push_back(x.get<double>());
    if (!std::isfinite(out.back())) throw InputError(where, std::string("field \"") + key + "\" holds a non-finite number");
  }
  return out;
}

EvalObject parseObject(const json& o, const std::string& where, EvalFileKind kind) {
  if (!o.is_object()) throw InputError(where, "an object must be a JSON object");
  if (!o.contains("category") || !o.at("category").is_string()) throw InputError(where, "missing string field \"category\"");
  const std::string name = o.at("category").get<std::string>();
  const auto category = categoryFromName(name);
  if (!category || *category == Category::Distractor)
    throw InputError(where, "unknown category \"" + name + "\" (bottle, bowl, camera, can, laptop, mug)");
  EvalObject obj;
  obj.category = *category;

  const auto r = numbers(o, "R", 9, where);
  Eigen::Matrix3d R;
  R << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  const double orthoError = (R * R.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  const double det = R.determinant();
  if (orthoError > 1e-3 || std::abs(det - 1) > 1e-3) {
    std::ostringstream msg;
    msg << "field \"R\" is not a rotation (max |R R^T - I| = " << orthoError << ", det = " << det
        << "; R must be a pure rotation, the size carries the scale)";
    throw InputError(where, msg.str());
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  obj.pose.R = svd.matrixU() * svd.matrixV().transpose();

  const auto t = numbers(o, "t", 3, where);
  obj.pose.t = {t[0], t[1], t[2]};
  // The camera looks along +z: a true object at or behind its centre was never in the picture.
  if (kind == EvalFileKind::GroundTruth && !(t[2] > 0))
    throw InputError(where, "field \"t\" has z = " + std::to_string(t[2]) +
                                " m: the object is at or behind the camera (z must be > 0)");
  const auto size = numbers(o, "size", 3, where);
  for (double s : size)
    if (!(s > 0)) throw InputError(where, "field \"size\" must hold 3 positive extents, got " + std::to_string(s));
  obj.pose.size = {size[0], size[1], size[2]};

  if (o.contains("handle_visible")) {
    if (!o.at("handle_visible").is_boolean()) throw InputError(where, "field \"handle_visible\" must be true or false");
    obj.handleVisible = o.at("handle_visible").get<bool>();
  } else if (kind == EvalFileKind::GroundTruth && obj.category == Category::Mug) {
    throw InputError(where, "missing field \"handle_visible\" (required for ground-truth mugs: it decides symmetry)");
  }
  if (kind == EvalFileKind::Prediction) {
    if (!o.contains("score")) throw InputError(where, "missing number field \"score\"");
    if (!o.at("score").is_number())
      throw InputError(where, std::string("field \"score\" must be a number in 0..1, got a ") + o.at("score").type_name());
    obj.score = o.at("score").get<double>();
    if (!(obj.score >= 0 && obj.score <= 1)) throw InputError(where, "field \"score\" must be in 0..1");
  }
  return obj;
}

}  // namespace

std::vector<EvalFrame> parseEvalJson(const std::string& text, const std::string& fileName, EvalFileKind kind) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(fileName, std::string("bad JSON: ") + e.what());
  }
  if (!doc.is_object() || !doc.contains("frames") || !doc.at("frames").is_array())
    throw InputError(fileName, "expected {\"frames\": [...]} at the top level");
  std::vector<EvalFrame> frames;
  std::set<std::string> seen;
  size_t frameIndex = 0;
  for (const json& f : doc.at("frames")) {
    const std::string frameWhere = fileName + " frame #" + std::to_string(frameIndex++);
    if (!f.is_object() || !f.contains("frame") || !f.at("frame").is_string())
      throw InputError(frameWhere, "each frame needs a string field \"frame\"");
    EvalFrame frame;
    frame.id = f.at("frame").get<std::string>();
    const std::string where = fileName + " frame " + frame.id;
    if (!seen.insert(frame.id).second) throw InputError(where, "frame listed twice");
    if (!f.contains("objects") || !f.at("objects").is_array()) throw InputError(where, "missing array field \"objects\"");
    size_t index = 0;
    std::map<long long, size_t> instanceOwner;  // optional "instance_id" (as in NNNN_gt.json) -> object
    for (const json& o : f.at("objects")) {
      const std::string objectWhere = where + " object " + std::to_string(index);
      frame.objects.push_back(parseObject(o, objectWhere, kind));
      if (o.contains("instance_id")) {
        const json& id = o.at("instance_id");
        if (!id.is_number_integer() || id.get<long long>() < 0)
          throw InputError(objectWhere, "field \"instance_id\" must be a non-negative integer, got " + id.dump());
        const auto [it, fresh] = instanceOwner.emplace(id.get<long long>(), index);
        if (!fresh)
          throw InputError(objectWhere, "field \"instance_id\" " + id.dump() + " is also object " +
                                            std::to_string(it->second) + "'s: each instance is listed once");
      }
      ++index;
    }
    frames.push_back(std::move(frame));
  }
  return frames;
}

std::vector<EvalFrame> readEvalFile(const std::filesystem::path& file, EvalFileKind kind) {
  return parseEvalJson(readWholeFile(file), file.string(), kind);
}

std::string evalJsonString(const std::vector<EvalFrame>& frames, EvalFileKind kind) {
  json out;
  out["frames"] = json::array();
  for (const auto& frame : frames) {
    json f;
    f["frame"] = frame.id;
    f["objects"] = json::array();
    for (const auto& o : frame.objects) {
      json j;
      j["category"] = categoryName(o.category);
      std::vector<double> r;
      for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) r.push_back(o.pose.R(row, col));
      j["R"] = r;
      j["t"] = {o.pose.t.x(), o.pose.t.y(), o.pose.t.z()};
      j["size"] = {o.pose.size.x(), o.pose.size.y(), o.pose.size.z()};
      if (o.category == Category::Mug) j["handle_visible"] = o.handleVisible;
      if (kind == EvalFileKind::Prediction) j["score"] = o.score;
      f["objects"].push_back(j);
    }
    out["frames"].push_back(f);
  }
  return out.dump(1) + "\n";
}

void writeEvalFile(const std::filesystem::path& file, const std::vector<EvalFrame>& frames, EvalFileKind kind) {
  writeBytesAtomically(file, evalJsonString(frames, kind));
}

}  // namespace dtf
