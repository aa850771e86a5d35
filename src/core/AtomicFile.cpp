#include "core/AtomicFile.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fstream>

#include "core/Error.hpp"

namespace mlpgr {

std::filesystem::path temporarySibling(const std::filesystem::path& target) {
  std::string name(".");
  name += target.filename().string();
  name += ".tmp.";
  name += std::to_string(static_cast<long>(::getpid()));
  return target.parent_path() / name;
}

namespace {
void syncFile(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}
}  // namespace

void replaceFileAtomic(const std::filesystem::path& target,
                       const std::function<void(const std::filesystem::path&)>& writer) {
  const auto tmp = temporarySibling(target);
  try {
    writer(tmp);
    syncFile(tmp);
    std::filesystem::rename(tmp, target);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
}

void writeFileAtomic(const std::filesystem::path& target, const std::string& content) {
  replaceFileAtomic(target, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError("cannot open '" + tmp.string() + "' for writing");
    out << content;
    out.flush();
    if (!out) throw IoError("writing '" + tmp.string() + "' failed");
  });
}

}  // namespace mlpgr
