#include "renderer/image_sink.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <vector>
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
  // Encoded in memory and written by us, so that a full disk is reported as such
  // (libpng would print its own line and OpenCV say only "false").
  std::vector<uchar> bytes;
  bool encoded = false;
  try {
    encoded = cv::imencode(fs::path(path).extension().string(), bgra, bytes);
  } catch (const cv::Exception&) {
    encoded = false;
  }
  if (!encoded) throw std::runtime_error(path + ": cannot write image (unknown image extension)");
  WriteOutputFile(path, std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

void WriteOutputFile(const std::string& path, const std::string& bytes) {
  const std::string tmp = TemporaryPathBeside(path);
  std::error_code ec;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot write (cannot create a file in its folder)");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      fs::remove(tmp, ec);
      throw std::runtime_error(path + ": cannot write (write failed: disk full?)");
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error(path + ": cannot write (" + ec.message() + ")");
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
