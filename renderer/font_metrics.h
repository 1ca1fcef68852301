#pragma once
// Advance widths of the renderer's font from FreeType, unhinted, so a vector
// output lays text out as a viewer of the file will draw it.
#include <memory>
#include <string>

namespace modescope {

class FontMetrics {
 public:
  // Throws UserError naming the font when it cannot be loaded.
  explicit FontMetrics(const std::string& font_path);
  ~FontMetrics();
  FontMetrics(const FontMetrics&) = delete;
  FontMetrics& operator=(const FontMetrics&) = delete;
  // Width of UTF-8 `text` at an em of `size_px`.
  float TextWidth(const std::string& text, float size_px);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace modescope
