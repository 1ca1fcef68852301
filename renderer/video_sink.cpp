#include "renderer/video_sink.h"

#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include "base/atomic_file.h"
#include "base/user_error.h"

namespace modescope {

namespace fs = std::filesystem;

struct VideoSink::Impl {
  cv::VideoWriter writer;
  std::string path, tmp;
  int width = 0, height = 0;
  bool closed = false;
};

VideoSink::VideoSink(const std::string& path, double fps, int width, int height) : impl_(std::make_unique<Impl>()) {
  const std::string ext = fs::path(path).extension().string();
  int fourcc = 0;
  if (ext == ".mp4") fourcc = cv::VideoWriter::fourcc('a', 'v', 'c', '1');
  else if (ext == ".avi") fourcc = cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  else throw UserError(path + ": expected a .mp4 or .avi video file name");
  if (fps <= 0) throw UserError("--fps: expected a positive frame rate");
  impl_->path = path;
  impl_->tmp = TemporaryPathFor(path);
  TestHookBeforeWrite(path);
  impl_->width = width;
  impl_->height = height;
  if (!impl_->writer.open(impl_->tmp, cv::CAP_FFMPEG, fourcc, fps, cv::Size(width, height))) {
    throw UserError(path + ": cannot open video for writing");
  }
}

VideoSink::~VideoSink() {
  if (!impl_->closed) {
    impl_->writer.release();
    std::error_code ec;
    fs::remove(impl_->tmp, ec);
  }
}

void VideoSink::Write(const Image& frame) {
  if (frame.width != impl_->width || frame.height != impl_->height) {
    throw UserError(impl_->path + ": frame size differs from the video's");
  }
  cv::Mat rgba(frame.height, frame.width, CV_8UC4, const_cast<std::uint8_t*>(frame.rgba.data()));
  cv::Mat bgr;
  cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
  impl_->writer.write(bgr);
  ++frames_;
}

void VideoSink::Close() {
  impl_->writer.release();
  impl_->closed = true;
  std::error_code ec;
  // VideoWriter reports no write error: read the file back, so that a full disk's
  // truncated video never lands under the final name.
  {
    cv::VideoCapture check(impl_->tmp, cv::CAP_FFMPEG);
    const double count = check.isOpened() ? check.get(cv::CAP_PROP_FRAME_COUNT) : -1;
    if (!check.isOpened() || static_cast<long>(count + 0.5) != frames_) {
      fs::remove(impl_->tmp, ec);
      throw UserError(impl_->path + ": cannot write video (it came out incomplete: disk full?)");
    }
  }
  CommitTemporary(impl_->tmp, impl_->path);
}

}  // namespace modescope
