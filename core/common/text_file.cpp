#include "core/common/text_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/common/error.h"

namespace dtf {

namespace fs = std::filesystem;

std::string readWholeFile(const fs::path& file) {
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (!fs::exists(status)) throw InputError(file.string(), "file not found");
  if (fs::is_directory(status)) throw InputError(file.string(), "is a folder, not a file");
  if (!fs::is_regular_file(status)) throw InputError(file.string(), "is not a regular file (a pipe or a device?)");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), std::string("cannot be opened for reading: ") + std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(file.string(), "read error");
  return buffer.str();
}

}  // namespace dtf
