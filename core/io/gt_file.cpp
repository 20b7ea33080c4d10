#include "core/io/gt_file.h"

#include <Eigen/Dense>
#include <cmath>
#include <fstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/text_file.h"

namespace dtf {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
std::vector<double> numbers(const json& o, const char* key, size_t n, const std::string& where) {
  if (!o.contains(key)) throw InputError(where, std::string("missing field \"") + key + "\"");
  const json& a = o[key];
  if (!a.is_array() || a.size() != n)
    throw InputError(where + " field " + key, "must be an array of " + std::to_string(n) + " numbers");
  std::vector<double> v;
  for (const json& x : a) {
    if (!x.is_number()) throw InputError(where + " field " + key, "must be an array of " + std::to_string(n) + " numbers");
    v.push_back(x.get<double>());
    if (!std::isfinite(v.back())) throw InputError(where + " field " + key, "has a non-finite value");
  }
  return v;
}

GtObject objectFromJson(const json& o, const std::string& where) {
  if (!o.is_object()) throw InputError(where, "must be a JSON object");
  GtObject g;
  if (!o.contains("category") || !o["category"].is_string())
    throw InputError(where, "missing string field \"category\"");
  auto category = categoryFromName(o["category"].get<std::string>());
  if (!category || *category == Category::Distractor)
    throw InputError(where + " field category", "unknown category \"" + o["category"].get<std::string>() +
                                                    "\" (bottle, bowl, camera, can, laptop, mug)");
  g.category = *category;
  std::vector<double> r = numbers(o, "R", 9, where), t = numbers(o, "t", 3, where), s = numbers(o, "size", 3, where);
  for (int i = 0; i < 9; ++i) g.pose.R(i / 3, i % 3) = r[i];
  // The same test (and clean-up) as the `dtf metrics` reader, so a gt.json that loads here also
  // evaluates there: R must be a pure rotation to 1e-3, then it is snapped to the nearest one.
  double orthoError = (g.pose.R.transpose() * g.pose.R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  double det = g.pose.R.determinant();
  if (orthoError > 1e-3 || std::abs(det - 1) > 1e-3)
    throw InputError(where + " field R", "is not a rotation (max |R^T R - I| = " + std::to_string(orthoError) +
                                             ", det = " + std::to_string(det) + "; the size carries the scale)");
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(g.pose.R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  g.pose.R = svd.matrixU() * svd.matrixV().transpose();
  g.pose.t = Eigen::Vector3d(t[0], t[1], t[2]);
  // The camera looks along +z: nothing at or behind its centre can be in the picture.
  if (!(t[2] > 0))
    throw InputError(where + " field t", "z = " + std::to_string(t[2]) + " m puts the object at or behind the camera (z must be > 0)");
  g.pose.size = Eigen::Vector3d(s[0], s[1], s[2]);
  if (g.pose.size.minCoeff() <= 0) throw InputError(where + " field size", "extents must be positive");
  if (o.contains("handle_visible")) {
    if (!o["handle_visible"].is_boolean()) throw InputError(where + " field handle_visible", "must be true or false");
    g.handleVisible = o["handle_visible"].get<bool>();
  } else if (g.category == Category::Mug) {
    throw InputError(where, "missing field \"handle_visible\" (required for mugs: it decides symmetry)");
  }
  if (o.contains("instance_id")) {
    if (!o["instance_id"].is_number_integer()) throw InputError(where + " field instance_id", "must be an integer");
    g.instanceId = o["instance_id"].get<int>();
    if (g.instanceId < 0 || g.instanceId > 254)
      throw InputError(where + " field instance_id", std::to_string(g.instanceId) +
                                                         " is not a mask id (0..254; 255 is the background)");
  }
  if (o.contains("model")) {
    if (!o["model"].is_string()) throw InputError(where + " field model", "must be a string");
    g.model = o["model"].get<std::string>();
  }
  if (o.contains("params")) g.params = o["params"];
  return g;
}
}  // namespace

std::vector<GtObject> gtObjectsFromJson(const json& j, const std::string& where) {
  if (!j.is_object() || !j.contains("objects") || !j["objects"].is_array())
    throw InputError(where, "expected {\"objects\": [...]}");
  std::vector<GtObject> objects;
  for (size_t i = 0; i < j["objects"].size(); ++i) {
    const std::string at = where + " object " + std::to_string(i);
    objects.push_back(objectFromJson(j["objects"][i], at));
    const int id = objects.back().instanceId;
    for (size_t k = 0; id >= 0 && k + 1 < objects.size(); ++k)
      if (objects[k].instanceId == id)
        throw InputError(at + " field instance_id", std::to_string(id) + " is also object " + std::to_string(k) +
                                                        "'s: each instance is annotated once");
  }
  return objects;
}

std::vector<GtObject> readGtFile(const fs::path& file) {
  const std::string text = readWholeFile(file);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(file.string(), std::string("not valid JSON: ") + e.what());
  }
  return gtObjectsFromJson(j, file.string());
}

json gtObjectsToJson(const std::vector<GtObject>& objects) {
  json list = json::array();
  for (const GtObject& g : objects) {
    json o;
    o["category"] = categoryName(g.category);
    std::vector<double> r;
    for (int i = 0; i < 9; ++i) r.push_back(g.pose.R(i / 3, i % 3));
    o["R"] = r;
    o["t"] = {g.pose.t.x(), g.pose.t.y(), g.pose.t.z()};
    o["size"] = {g.pose.size.x(), g.pose.size.y(), g.pose.size.z()};
    o["handle_visible"] = g.handleVisible;
    if (g.instanceId >= 0) o["instance_id"] = g.instanceId;
    if (!g.model.empty()) o["model"] = g.model;
    if (!g.params.is_null()) o["params"] = g.params;
    list.push_back(o);
  }
  return json{{"objects", list}};
}

EvalFrame evalFrameFromGt(const std::string& frameId, const std::vector<GtObject>& objects) {
  EvalFrame frame;
  frame.id = frameId;
  for (const GtObject& g : objects) frame.objects.push_back(EvalObject{g.category, g.pose, g.handleVisible, 1.0});
  return frame;
}

void writeGtFile(const fs::path& file, const std::vector<GtObject>& objects) {
  writeBytesAtomically(file, gtObjectsToJson(objects).dump(1) + "\n");
}

}  // namespace dtf
