#pragma once
// Writes frames to MP4 (avc1, libx264) or AVI (MJPG) through OpenCV, chosen
// by extension; frames go to a temporary file renamed by Close().
#include <memory>
#include <string>

#include "renderer/image.h"

namespace modescope {

class VideoSink {
 public:
  // Throws UserError naming the path for an unknown extension or an unwritable file.
  VideoSink(const std::string& path, double fps, int width, int height);
  ~VideoSink();  // without Close(), the temporary file is removed
  void Write(const Image& frame);
  void Close();
  int frames() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int frames_ = 0;
};

}  // namespace modescope
