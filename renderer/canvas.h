#pragma once
// 2D drawing in pixel coordinates (origin top-left, y down) on an off-screen
// GL context: antialiased (4x MSAA) triangles for lines, discs, arrows and
// fills, and FreeType text. Commands are batched in order and drawn by Finish().
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "renderer/image.h"

namespace modescope {

struct Color {
  float r = 0, g = 0, b = 0, a = 1;  // 0..1, straight (not premultiplied) alpha
  Color WithAlpha(float alpha) const { return {r, g, b, alpha}; }
  static Color Rgb(int r, int g, int b, float a = 1.0f) { return {r / 255.0f, g / 255.0f, b / 255.0f, a}; }
};

using Vec2 = Eigen::Vector2f;

// The font the renderer uses when none is given (found at build time).
std::string DefaultFontPath();

class Canvas {
 public:
  // Throws std::runtime_error for a bad size, no GL context or an unreadable font.
  Canvas(int width, int height, const std::string& font_path = DefaultFontPath());
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  int width() const;
  int height() const;

  // Starts a new frame filled with `background`; earlier commands are dropped.
  void Clear(const Color& background);

  void FillRect(Vec2 top_left, Vec2 bottom_right, const Color& c);
  void StrokeRect(Vec2 top_left, Vec2 bottom_right, float width_px, const Color& c);
  void FillDisc(Vec2 center, float radius_px, const Color& c);
  void StrokeDisc(Vec2 center, float radius_px, float width_px, const Color& c);
  // A polyline of any width with round joins and caps.
  void DrawPolyline(const std::vector<Vec2>& pts, float width_px, const Color& c);
  void DrawDashedPolyline(const std::vector<Vec2>& pts, float width_px, float dash_px, float gap_px, const Color& c);
  // A shaft and a filled triangular head at `to`.
  void DrawArrow(Vec2 from, Vec2 to, float width_px, float head_px, const Color& c);
  void FillPolygon(const std::vector<Vec2>& convex, const Color& c);

  // Text (UTF-8) with its baseline starting at `origin`; size is the pixel height of the em.
  void DrawText(const std::string& text, Vec2 origin, float size_px, const Color& c);
  // Width in pixels of `text` at `size_px`.
  float TextWidth(const std::string& text, float size_px);

  // Draws every command and reads the frame back.
  Image Finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace modescope
