#include "core/io/meta_file.h"

#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/text_file.h"

namespace dtf {

namespace {
// Whole-token integer parse: "12" yes; "12a", "", "1e3" no.
bool parseInt(const std::string& s, int& value) {
  if (s.empty() || s.size() > 9) return false;
  size_t i = (s[0] == '-') ? 1 : 0;
  if (i == s.size()) return false;
  for (size_t k = i; k < s.size(); ++k)
    if (s[k] < '0' || s[k] > '9') return false;
  value = std::stoi(s);
  return true;
}
}  // namespace

std::vector<MetaEntry> parseMetaText(const std::string& text, const std::string& where) {
  std::vector<MetaEntry> entries;
  std::set<int> seen;
  std::istringstream lines(text);
  std::string line;
  for (int lineNo = 1; std::getline(lines, line); ++lineNo) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // files written on Windows
    std::istringstream fields(line);
    std::vector<std::string> f((std::istream_iterator<std::string>(fields)), std::istream_iterator<std::string>());
    if (f.empty()) continue;
    const std::string at = where + ":" + std::to_string(lineNo);
    if (f.size() != 3 && f.size() != 4)
      throw InputError(at, "expected 'inst_id class_id model_name' or 'inst_id class_id synset model_id', got " +
                               std::to_string(f.size()) + " field(s)");
    MetaEntry e;
    int classId = 0;
    if (!parseInt(f[0], e.instanceId)) throw InputError(at, "instance id '" + f[0] + "' is not an integer");
    if (e.instanceId < 0 || e.instanceId > 254)
      throw InputError(at, "instance id " + f[0] + " outside 0..254 (255 is the mask background)");
    if (!parseInt(f[1], classId)) throw InputError(at, "class id '" + f[1] + "' is not an integer");
    auto category = categoryFromId(classId);
    if (!category) throw InputError(at, "unknown class id " + f[1] + " (NOCS ids are 0 distractor, 1 bottle .. 6 mug)");
    e.category = *category;
    if (f.size() == 4) {
      e.synset = f[2];
      e.model = f[3];
    } else {
      e.model = f[2];
    }
    if (!seen.insert(e.instanceId).second) throw InputError(at, "instance id " + f[0] + " appears twice");
    entries.push_back(e);
  }
  return entries;
}

std::vector<MetaEntry> readMetaFile(const std::filesystem::path& file) {
  return parseMetaText(readWholeFile(file), file.string());
}

void writeMetaFile(const std::filesystem::path& file, const std::vector<MetaEntry>& entries) {
  std::ostringstream out;
  for (const MetaEntry& e : entries) {
    if (e.model.empty() || e.model.find_first_of(" \t\r\n") != std::string::npos)
      throw InputError(file.string(), "instance " + std::to_string(e.instanceId) + ": model name '" + e.model +
                                          "' must be one word");
    out << e.instanceId << ' ' << categoryId(e.category) << ' ';
    if (!e.synset.empty()) out << e.synset << ' ';
    out << e.model << '\n';
  }
  writeBytesAtomically(file, out.str());
}

}  // namespace dtf
