#include "core/nocs/published_gt.h"

#include <Eigen/LU>
#include <cmath>

#include "core/common/error.h"
#include "core/common/json_file.h"

namespace dtf {

namespace {
constexpr const char* kFormat = "dtf-nocs-gts";
constexpr int kVersion = 1;

std::vector<double> numbers(const nlohmann::json& j, const char* field, size_t count, const std::string& where) {
  if (!j.contains(field)) throw InputError(where, std::string("missing field \"") + field + "\"");
  const nlohmann::json& a = j.at(field);
  if (!a.is_array() || a.size() != count)
    throw InputError(where + " field " + field, "must be an array of " + std::to_string(count) + " numbers");
  std::vector<double> out;
  for (const auto& v : a) {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      throw InputError(where + " field " + field, "must hold finite numbers only");
    out.push_back(v.get<double>());
  }
  return out;
}

PublishedGtObject objectFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where, "must be a JSON object");
  PublishedGtObject o;
  if (!j.contains("class_id") || !j.at("class_id").is_number_integer())
    throw InputError(where, "missing or non-integer \"class_id\"");
  const std::optional<Category> c = categoryFromId(j.at("class_id").get<int>());
  if (!c || *c == Category::Distractor)
    throw InputError(where + " field class_id", "is " + j.at("class_id").dump() + ", not a NOCS class 1..6");
  o.category = *c;
  const std::vector<double> box = numbers(j, "bbox", 4, where);
  for (int i = 0; i < 4; ++i) o.bbox[i] = static_cast<int>(std::lround(box[i]));
  const std::vector<double> m = numbers(j, "sRT", 16, where);
  for (int r = 0; r < 4; ++r)
    for (int col = 0; col < 4; ++col) o.sRT(r, col) = m[r * 4 + col];
  const std::vector<double> s = numbers(j, "scales", 3, where);
  o.scales = Eigen::Vector3d(s[0], s[1], s[2]);
  if (!(o.scales.minCoeff() > 0)) throw InputError(where + " field scales", "must be positive");
  // A similarity: the 3x3 part is s * R with s > 0 and R a rotation (the evaluation divides by
  // cbrt(det) the same way), and the last row is 0 0 0 1.
  const Eigen::Matrix3d sR = o.sRT.topLeftCorner<3, 3>();
  const double det = sR.determinant();
  if (!(det > 0)) throw InputError(where + " field sRT", "3x3 part has determinant " + std::to_string(det) + " (not a scaled rotation)");
  const Eigen::Matrix3d R = sR / std::cbrt(det);
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-3)
    throw InputError(where + " field sRT", "3x3 part is not a uniform scale times a rotation");
  if ((o.sRT.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9)
    throw InputError(where + " field sRT", "last row must be 0 0 0 1");
  if (j.contains("handle_visible")) {
    const nlohmann::json& h = j.at("handle_visible");
    if (h.is_boolean()) o.handleVisible = h.get<bool>();
    else if (h.is_number_integer()) o.handleVisible = h.get<int>() != 0;
    else throw InputError(where + " field handle_visible", "must be true/false or 0/1");
  } else if (o.category == Category::Mug) {
    throw InputError(where, "mug without \"handle_visible\"");
  }
  return o;
}
}  // namespace

const std::vector<PublishedGtObject>* PublishedGtTable::find(const std::string& frameId) const {
  auto it = frames_.find(frameId);
  return it == frames_.end() ? nullptr : &it->second;
}

PublishedGtTable readPublishedGtTable(const std::filesystem::path& file) {
  const std::string where = file.string();
  const nlohmann::json doc = readJsonFile(file);
  if (!doc.is_object() || doc.value("format", std::string()) != kFormat)
    throw InputError(where, std::string("not a published ground-truth table (\"format\": \"") + kFormat +
                                "\" expected; write it with scripts/nocs_gts_to_json.py)");
  if (!doc.contains("version") || !doc.at("version").is_number_integer() || doc.at("version").get<int>() != kVersion)
    throw InputError(where, "version " + (doc.contains("version") ? doc.at("version").dump() : std::string("missing")) +
                                ", this program reads version " + std::to_string(kVersion));
  if (!doc.contains("frames") || !doc.at("frames").is_object()) throw InputError(where, "missing object \"frames\"");
  std::map<std::string, std::vector<PublishedGtObject>> frames;
  for (const auto& [id, objects] : doc.at("frames").items()) {
    const std::string frameWhere = where + " frame " + id;
    if (!objects.is_array()) throw InputError(frameWhere, "must be an array of objects");
    std::vector<PublishedGtObject> list;
    for (size_t i = 0; i < objects.size(); ++i)
      list.push_back(objectFromJson(objects[i], frameWhere + " object " + std::to_string(i)));
    frames.emplace(id, std::move(list));
  }
  return PublishedGtTable(file, std::move(frames));
}

}  // namespace dtf
