#include "model/atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "model/user_error.h"

namespace modescope {

namespace fs = std::filesystem;

std::string TemporaryPathFor(const std::string& path) {
  const fs::path p(path);
  fs::path tmp = p.parent_path() / (p.stem().string() + ".tmp-" + std::to_string(::getpid()) + p.extension().string());
  return tmp.string();
}

void CommitTemporary(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw UserError(path + ": cannot write (" + ec.message() + ")");
  }
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw UserError(path + ": cannot write, folder " + parent.string() + " does not exist");
  }
  const std::string tmp = TemporaryPathFor(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw UserError(path + ": cannot write (cannot create " + tmp + ")");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      fs::remove(tmp, ec);
      throw UserError(path + ": write failed (disk full?)");
    }
  }
  CommitTemporary(tmp, path);
}

}  // namespace modescope
