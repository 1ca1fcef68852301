#include "renderer/image_sink.h"

#include <filesystem>
#include <vector>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <cstring>
#include "base/atomic_file.h"
#include "base/user_error.h"

namespace modescope {

namespace fs = std::filesystem;

namespace {

// `image` in the format of `extension` (".png"); false for one OpenCV cannot write.
bool Encode(const Image& image, const std::string& extension, std::vector<uchar>& bytes) {
  cv::Mat rgba(image.height, image.width, CV_8UC4, const_cast<std::uint8_t*>(image.rgba.data()));
  cv::Mat bgra;
  cv::cvtColor(rgba, bgra, cv::COLOR_RGBA2BGRA);
  try {
    return cv::imencode(extension, bgra, bytes);
  } catch (const cv::Exception&) {
    return false;
  }
}

}  // namespace

void WriteImage(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0) throw UserError(path + ": cannot write an empty image");
  // Encoded in memory and written by us, so that a full disk is reported as such
  // (libpng would print its own line and OpenCV say only "false").
  std::vector<uchar> bytes;
  if (!Encode(image, fs::path(path).extension().string(), bytes))
    throw UserError(path + ": cannot write image (unknown image extension)");
  WriteFileAtomically(path, std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

std::string EncodePng(const Image& image) {
  CheckUser(image.width > 0 && image.height > 0, "cannot encode an empty image");
  std::vector<uchar> bytes;
  CheckUser(Encode(image, ".png", bytes), "cannot encode the image as PNG");
  return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

Image ReadImage(const std::string& path) {
  cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty()) throw UserError(path + ": cannot read image");
  cv::Mat rgba;
  cv::cvtColor(bgr, rgba, cv::COLOR_BGR2RGBA);
  Image img(rgba.cols, rgba.rows);
  std::memcpy(img.rgba.data(), rgba.data, img.rgba.size());
  return img;
}

}  // namespace modescope
