#include "base/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "base/user_error.h"

namespace modescope {

namespace fs = std::filesystem;

std::string TemporaryPathFor(const std::string& path) {
  const fs::path p(path);
  fs::path tmp = p.parent_path() / (p.stem().string() + ".tmp-" + std::to_string(::getpid()) + p.extension().string());
  return tmp.string();
}

namespace {

// True on the Nth call for a file named NAME, where the variable holds NAME:N (N = 1 if absent).
// The count lives in the caller's static: one process, one test.
bool HookFires(const char* variable, const std::string& path, int& seen) {
  const char* spec = std::getenv(variable);
  if (!spec) return false;
  const std::string s = spec;
  const size_t colon = s.rfind(':');
  const std::string name = s.substr(0, colon);
  const int nth = colon == std::string::npos ? 1 : std::atoi(s.c_str() + colon + 1);
  return fs::path(path).filename() == name && ++seen == nth;
}

// Writes zeros beside `path` until the file system refuses more: the disk is then really full.
void FillDisk(const std::string& path) {
  const fs::path filler = fs::path(path).parent_path() / "disk-filler.test";
  std::ofstream out(filler, std::ios::binary | std::ios::app);
  const std::vector<char> block(4096, 0);
  while (out.write(block.data(), static_cast<std::streamsize>(block.size())) && out.flush()) {
  }
}

void CheckFolderOf(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw UserError(path + ": cannot write, folder " + parent.string() + " does not exist");
}

[[noreturn]] void WriteFailed(const std::string& path, const std::string& tmp) {
  std::error_code ec;
  fs::remove(tmp, ec);
  throw UserError(path + ": cannot write (write failed: disk full?)");
}

}  // namespace

void TestHookBeforeWrite(const std::string& path) {
  static int seen = 0;
  if (HookFires("MODESCOPE_TEST_FILL_DISK_BEFORE", path, seen)) FillDisk(path);
}

void TestHookBeforeCommit(const std::string& path) {
  static int seen = 0;
  if (HookFires("MODESCOPE_TEST_KILL_BEFORE_COMMIT", path, seen)) ::raise(SIGKILL);
}

void CommitTemporary(const std::string& tmp, const std::string& path) {
  TestHookBeforeCommit(path);
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw UserError(path + ": cannot write (" + ec.message() + ")");
  }
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  AtomicFile file(path);
  file.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  file.Commit();
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_(TemporaryPathFor(path_)) {
  CheckFolderOf(path_);
  TestHookBeforeWrite(path_);
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw UserError(path_ + ": cannot write (cannot create " + tmp_ + ": " + std::strerror(errno) + ")");
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  fs::remove(tmp_, ec);
}

void AtomicFile::Commit() {
  out_.flush();
  if (!out_) WriteFailed(path_, tmp_);
  out_.close();
  if (!out_) WriteFailed(path_, tmp_);
  committed_ = true;
  CommitTemporary(tmp_, path_);
}

}  // namespace modescope
