#include "renderer/image_sink.h"

#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <cstring>
#include <stdexcept>

namespace modescope {

namespace fs = std::filesystem;

std::string TemporaryPathBeside(const std::string& path) {
  const fs::path p(path);
  return (p.parent_path() / (p.stem().string() + ".tmp-" + std::to_string(::getpid()) + p.extension().string())).string();
}

void WriteImage(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0) throw std::runtime_error(path + ": cannot write an empty image");
  cv::Mat rgba(image.height, image.width, CV_8UC4, const_cast<std::uint8_t*>(image.rgba.data()));
  cv::Mat bgra;
  cv::cvtColor(rgba, bgra, cv::COLOR_RGBA2BGRA);
  const std::string tmp = TemporaryPathBeside(path);
  bool ok = false;
  try {
    ok = cv::imwrite(tmp, bgra);
  } catch (const cv::Exception& e) {
    ok = false;
  }
  std::error_code ec;
  if (ok) fs::rename(tmp, path, ec);
  if (!ok || ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error(path + ": cannot write image (unknown extension or unwritable folder)");
  }
}

Image ReadImage(const std::string& path) {
  cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty()) throw std::runtime_error(path + ": cannot read image");
  cv::Mat rgba;
  cv::cvtColor(bgr, rgba, cv::COLOR_BGR2RGBA);
  Image img(rgba.cols, rgba.rows);
  std::memcpy(img.rgba.data(), rgba.data, img.rgba.size());
  return img;
}

}  // namespace modescope
