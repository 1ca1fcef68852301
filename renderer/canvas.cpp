#include "renderer/canvas.h"

#include <algorithm>
#include "base/user_error.h"

namespace modescope {

std::string DefaultFontPath() { return MODESCOPE_FONT_PATH; }
std::string DefaultFontFamily() { return "DejaVu Sans"; }

void Canvas::StrokeRect(Vec2 a, Vec2 b, float w, const Color& c) {
  DrawPolyline({a, {b.x(), a.y()}, b, {a.x(), b.y()}, a}, w, c);
}

void Canvas::DrawArrow(Vec2 from, Vec2 to, float w, float head, const Color& c) {
  const Vec2 d = to - from;
  const float len = d.norm();
  if (len < 1e-6f) return;
  const Vec2 u = d / len, n(-u.y(), u.x());
  const Vec2 base = to - u * std::min(head, len);
  DrawPolyline({from, base}, w, c);
  FillPolygon({to, base + n * head * 0.5f, base - n * head * 0.5f}, c);
}

void CheckCanvasSize(int width, int height) {
  if (width < 1 || height < 1 || width > 3840 || height > 2160) {
    throw UserError("--size: " + std::to_string(width) + "x" + std::to_string(height) + " is outside 1x1 .. 3840x2160");
  }
}

unsigned NextCodePoint(const std::string& text, size_t& i) {
  const unsigned char c = text[i++];
  if (c < 0x80) return c;
  int extra = c >= 0xf0 ? 3 : c >= 0xe0 ? 2 : c >= 0xc0 ? 1 : 0;
  unsigned cp = c & (0x3f >> extra);
  while (extra-- > 0 && i < text.size()) cp = (cp << 6) | (static_cast<unsigned char>(text[i++]) & 0x3f);
  return cp;
}

}  // namespace modescope
