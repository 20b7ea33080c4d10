#include "core/common/same_file.h"

#include "core/common/error.h"

namespace dtf {

namespace fs = std::filesystem;

bool sameFile(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool same = fs::equivalent(a, b, ec);
    if (!ec) return same;
  }
  const fs::path ca = fs::weakly_canonical(a, ec);
  if (ec) return a.lexically_normal() == b.lexically_normal();
  const fs::path cb = fs::weakly_canonical(b, ec);
  if (ec) return a.lexically_normal() == b.lexically_normal();
  return ca == cb;
}

void requireOutputIsNotInput(const fs::path& out, const std::string& outOption, const fs::path& input,
                             const std::string& inputOption) {
  if (out.empty() || input.empty() || !sameFile(out, input)) return;
  throw InputError(outOption + " " + out.string(), "is the same file as " + inputOption + " " + input.string() +
                                                       ": writing it would overwrite that input; choose another file");
}

}  // namespace dtf
