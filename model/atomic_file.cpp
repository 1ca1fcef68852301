#include "model/atomic_file.h"

#include <unistd.h>

#include <csignal>
#include <cstdlib>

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

namespace {

// Fault injection for the kill-and-resume tests: MODESCOPE_TEST_KILL_BEFORE_COMMIT=NAME:N
// kills the process (SIGKILL) just before the Nth rename onto a file named NAME, its
// temporary written whole. The count lives in this function: one process, one test.
void MaybeKillForTest(const std::string& path) {
  const char* spec = std::getenv("MODESCOPE_TEST_KILL_BEFORE_COMMIT");
  if (!spec) return;
  const std::string s = spec;
  const size_t colon = s.rfind(':');
  const std::string name = s.substr(0, colon);
  const int nth = colon == std::string::npos ? 1 : std::atoi(s.c_str() + colon + 1);
  static int seen = 0;
  if (fs::path(path).filename() == name && ++seen == nth) ::raise(SIGKILL);
}

}  // namespace

void CommitTemporary(const std::string& tmp, const std::string& path) {
  MaybeKillForTest(path);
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
