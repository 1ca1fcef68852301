#pragma once
// A command that writes several files (stats, report, gallery) writes them into a
// staging folder and publishes them together, so a failure part way (a full disk)
// leaves the output folder as it was: no new files, none half-written.
#include <string>

namespace modescope {

class OutputFolder {
 public:
  // Stages the files meant for `dir`: a new folder "DIR.tmp-PID" beside it when DIR does not
  // exist yet, else ".tmp-PID" inside it (so other files a user keeps in DIR are never touched).
  explicit OutputFolder(std::string dir);
  // Uncommitted, it removes the staging folder and everything in it.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Where to write now: the staging folder. File(name) is a path inside it.
  const std::string& path() const { return staging_; }
  std::string File(const std::string& name) const { return staging_ + "/" + name; }
  // The folder the files end up in.
  const std::string& final_path() const { return dir_; }

  // Publishes the staged files: one rename of the whole folder when DIR was new, else one
  // rename per entry onto DIR (an existing entry of the same name is replaced).
  void Commit();

 private:
  std::string dir_, staging_;
  bool fresh_ = false, committed_ = false;
};

}  // namespace modescope
