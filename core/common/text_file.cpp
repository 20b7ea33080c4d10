#include "core/common/text_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/common/error.h"

namespace dtf {

namespace fs = std::filesystem;

void requireRegularFile(const fs::path& file, const std::string& noun) {
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (!fs::exists(status)) {
    std::error_code linkError;
    if (fs::is_symlink(fs::symlink_status(file, linkError)))
      throw InputError(file.string(), "is a symbolic link that cannot be followed (dangling, or a loop)" +
                                          (ec ? ": " + ec.message() : std::string()));
    throw InputError(file.string(), "file not found");
  }
  const std::string article = !noun.empty() && std::string("aeiou").find(noun[0]) != std::string::npos ? "an " : "a ";
  if (fs::is_directory(status)) throw InputError(file.string(), "is a folder, not " + article + noun);
  if (!fs::is_regular_file(status))
    throw InputError(file.string(), std::string(fs::is_fifo(status) ? "is a FIFO (named pipe)"
                                                : fs::is_character_file(status) || fs::is_block_file(status) ? "is a device"
                                                : fs::is_socket(status) ? "is a socket"
                                                                        : "is of an unknown kind") +
                                        ", not a regular file: reading it could block or never end");
}

std::string readWholeFile(const fs::path& file) {
  requireRegularFile(file);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), std::string("cannot be opened for reading: ") + std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(file.string(), "read error");
  return buffer.str();
}

}  // namespace dtf
