// The one exception type core code throws for bad input: its message names the file (and the
// line, frame, object or field) and what is wrong. The command line prints it and exits 1; the
// viewer shows it in a popup and keeps the previous state.
#pragma once
#include <stdexcept>
#include <string>

namespace dtf {

class InputError : public std::runtime_error {
 public:
  // where: a path, optionally with a location ("scene/0001_meta.txt:3", "gt.json frame 0001 object 2").
  InputError(const std::string& where, const std::string& what)
      : std::runtime_error(where.empty() ? what : where + ": " + what), where_(where) {}
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

}  // namespace dtf
