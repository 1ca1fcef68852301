#pragma once
// Outputs are written under a temporary name beside the target and renamed
// into place, so a failure never leaves a half-written file. Every output of
// every layer goes through here, so the test hooks below reach all of them.
#include <fstream>
#include <string>

namespace modescope {

// The temporary name used for `path`: same folder, same extension (so tools
// that pick a format by extension still work), a ".tmp-<pid>" infix.
std::string TemporaryPathFor(const std::string& path);

// Renames `tmp` onto `path`; throws UserError naming `path` on failure and removes tmp.
void CommitTemporary(const std::string& tmp, const std::string& path);

// Writes `content` to `path` atomically with checked writes; throws UserError naming
// the path (a full disk says so) and leaves neither `path` nor a temporary behind.
void WriteFileAtomically(const std::string& path, const std::string& content);

// An output too large to build in memory, streamed into its temporary and committed
// whole: write to stream(), then Commit(). Destroyed uncommitted, it removes the temporary.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  std::ostream& stream() { return out_; }
  void Commit();

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Test hooks, read from the environment (the reliability tests set them; nothing else does):
//   MODESCOPE_TEST_KILL_BEFORE_COMMIT=NAME:N  SIGKILL just before the Nth rename onto a file NAME;
//   MODESCOPE_TEST_FILL_DISK_BEFORE=NAME:N    fill the disk just before the Nth write of a file NAME,
//                                             so that write meets a real full disk.
// Called by the writers above; a writer of its own (a video encoder) calls them too.
void TestHookBeforeWrite(const std::string& path);
void TestHookBeforeCommit(const std::string& path);

}  // namespace modescope
