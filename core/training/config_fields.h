// Reading a network config's JSON strictly, the one style of the four network configs (detector,
// field, pose, point classifier). Each JSON object, the config or one of its sections, is
// described once by a ConfigFields table of (key, member, allowed range) that drives reading,
// writing and the check for unknown keys, so the three cannot disagree. A missing key keeps its
// default; a value of the wrong type or out of range, or a key the table does not know, is an
// InputError naming `where` (the file and section) and the key, so a typo never trains silently
// with a default. "comment" and keys starting with '_' are notes for the reader, skipped.
#pragma once
#include <nlohmann/json.hpp>

#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/common/error.h"

namespace dtf {

namespace config_detail {

inline std::string formatBound(double x) {
  std::ostringstream s;
  s.precision(15);
  s << x;
  return s.str();
}

// A flag must be true or false, an integer member an integer (3.0 is refused: it is what a typo
// for 3.5 looks like), a floating-point member any number; all in [lo, hi].
template <typename T>
T readValue(const nlohmann::json& v, double lo, double hi, const std::string& key, const std::string& where) {
  const std::string name = "field '" + key + "'";
  if constexpr (std::is_same_v<T, bool>) {
    if (!v.is_boolean()) throw InputError(where, name + " must be true or false, got " + v.dump());
    return v.get<bool>();
  } else {
    static_assert(std::is_arithmetic_v<T>, "a config field is a number or a flag");
    if constexpr (std::is_integral_v<T>) {
      if (!v.is_number_integer()) throw InputError(where, name + " must be an integer, got " + v.dump());
    } else if (!v.is_number()) {
      throw InputError(where, name + " must be a number, got " + v.dump());
    }
    const double x = v.get<double>();
    if (!(x >= lo && x <= hi))
      throw InputError(where, name + " must be in [" + formatBound(lo) + ", " + formatBound(hi) + "], got " + v.dump());
    return v.get<T>();
  }
}

}  // namespace config_detail

template <typename C>
class ConfigFields {
 public:
  using Reader = std::function<void(const nlohmann::json& value, C& c, const std::string& where)>;
  using Writer = std::function<nlohmann::json(const C& c)>;
  using Check = std::function<void(const C& c, const std::string& where)>;

  // A number or a flag stored in `member`. Without bounds, any value the member's type holds.
  template <typename T>
  ConfigFields& field(const std::string& key, T C::*member) {
    return field(key, member, static_cast<double>(std::numeric_limits<T>::lowest()),
                 static_cast<double>(std::numeric_limits<T>::max()));
  }
  template <typename T>
  ConfigFields& field(const std::string& key, T C::*member, double lo, double hi) {
    return custom(
        key,
        [member, lo, hi, key](const nlohmann::json& v, C& c, const std::string& where) {
          c.*member = config_detail::readValue<T>(v, lo, hi, key, where);
        },
        [member](const C& c) { return nlohmann::json(c.*member); });
  }

  // A nested JSON object read by its own table; errors in it name `where` and the section's key.
  template <typename S>
  ConfigFields& section(const std::string& key, S C::*member, ConfigFields<S> fields) {
    return custom(
        key,
        [member, fields, key](const nlohmann::json& v, C& c, const std::string& where) {
          fields.read(v, c.*member, where + " " + key);
        },
        [member, fields](const C& c) { return fields.write(c.*member); });
  }

  // A value of its own shape (an object keyed by category, one of a few integers).
  ConfigFields& custom(const std::string& key, Reader read, Writer write) {
    entries_.push_back({key, std::move(read), std::move(write)});
    return *this;
  }

  // A key that files written by older versions carry and that no longer means anything: read and
  // ignored, so that those files (model folders above all) keep loading; never written.
  ConfigFields& retired(const std::string& key) {
    retired_.insert(key);
    return *this;
  }

  // Runs after the object is read (values that constrain each other).
  ConfigFields& check(Check c) {
    checks_.push_back(std::move(c));
    return *this;
  }

  void read(const nlohmann::json& j, C& c, const std::string& where) const {
    if (!j.is_object()) throw InputError(where, "expected a JSON object, got " + j.dump());
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string& key = it.key();
      if (key == "comment" || key.rfind('_', 0) == 0 || retired_.count(key)) continue;
      const Entry* e = find(key);
      if (!e) throw InputError(where, "unknown field '" + key + "'");
      e->read(it.value(), c, where);
    }
    for (const Check& run : checks_) run(c, where);
  }

  C read(const nlohmann::json& j, const std::string& where) const {
    C c;
    read(j, c, where);
    return c;
  }

  nlohmann::json write(const C& c) const {
    nlohmann::json j = nlohmann::json::object();
    for (const Entry& e : entries_) j[e.key] = e.write(c);
    return j;
  }

 private:
  struct Entry {
    std::string key;
    Reader read;
    Writer write;
  };

  const Entry* find(const std::string& key) const {
    for (const Entry& e : entries_)
      if (e.key == key) return &e;
    return nullptr;
  }

  std::vector<Entry> entries_;
  std::set<std::string> retired_;
  std::vector<Check> checks_;
};

}  // namespace dtf
