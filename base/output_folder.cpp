#include "base/output_folder.h"

#include <unistd.h>

#include <filesystem>

#include "base/atomic_file.h"
#include "base/user_error.h"

namespace modescope {

namespace fs = std::filesystem;

OutputFolder::OutputFolder(std::string dir) : dir_(std::move(dir)) {
  while (dir_.size() > 1 && dir_.back() == '/') dir_.pop_back();
  CheckUser(!dir_.empty(), "--out: expected a folder name");
  std::error_code ec;
  const std::string pid = std::to_string(::getpid());
  if (fs::exists(dir_, ec)) {
    CheckUser(fs::is_directory(dir_, ec), dir_ + ": exists and is not a folder");
    staging_ = dir_ + "/.tmp-" + pid;
  } else {
    const fs::path parent = fs::path(dir_).parent_path();
    CheckUser(parent.empty() || fs::is_directory(parent, ec),
              dir_ + ": cannot write, folder " + parent.string() + " does not exist");
    staging_ = dir_ + ".tmp-" + pid;
    fresh_ = true;
  }
  fs::remove_all(staging_, ec);
  fs::create_directory(staging_, ec);
  if (ec) throw UserError(dir_ + ": cannot write (" + ec.message() + ")");
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void OutputFolder::Commit() {
  std::error_code ec;
  if (fresh_) {
    CommitTemporary(staging_, dir_);
  } else {
    for (const auto& entry : fs::directory_iterator(staging_)) {
      const fs::path target = fs::path(dir_) / entry.path().filename();
      if (fs::is_directory(target, ec) && !fs::is_symlink(target, ec)) fs::remove_all(target, ec);
      TestHookBeforeCommit(target.string());
      fs::rename(entry.path(), target, ec);
      if (ec) throw UserError(target.string() + ": cannot write (" + ec.message() + ")");
    }
    fs::remove(staging_, ec);
  }
  committed_ = true;
}

}  // namespace modescope
