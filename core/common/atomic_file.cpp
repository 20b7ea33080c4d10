#include "core/common/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <random>

#include "core/common/error.h"

namespace dtf {

namespace fs = std::filesystem;

namespace {
fs::path temporaryNameFor(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  std::random_device rd;
  return target.parent_path() /
         ("." + target.filename().string() + "." + std::to_string(::getpid()) + "." +
          std::to_string(counter++) + "." + std::to_string(rd() % 100000) + ".tmp");
}

void syncFile(const fs::path& p) {
  int fd = ::open(p.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}
}  // namespace

void writeFileAtomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
  fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (!fs::is_directory(folder)) throw InputError(target.string(), "output folder does not exist");
  if (::access(folder.c_str(), W_OK) != 0) throw InputError(target.string(), "output folder is not writable");
  // Renaming over a device, FIFO or symlink would silently replace it with a regular file.
  std::error_code statError;
  const fs::file_status status = fs::symlink_status(target, statError);
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw InputError(target.string(), fs::is_directory(status) ? "is a folder, not a file"
                                                               : "exists and is not a regular file (a device, FIFO or link): not replacing it");
  fs::path tmp = temporaryNameFor(target.parent_path().empty() ? fs::path(".") / target : target);
  try {
    write(tmp);
    if (!fs::exists(tmp)) throw InputError(target.string(), "writer produced no file");
    syncFile(tmp);
    std::error_code ec;
    fs::rename(tmp, target, ec);  // e.g. the target is a folder: say so as bad input, naming it
    if (ec) throw InputError(target.string(), "cannot be replaced: " + ec.message());
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

void writeBytesAtomically(const fs::path& target, const std::string& bytes) {
  writeFileAtomically(target, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw InputError(target.string(), "cannot open for writing");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) throw InputError(target.string(), "write failed (disk full?)");
  });
}

}  // namespace dtf
