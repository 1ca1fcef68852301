#include "renderer/svg_canvas.h"


#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "base/base64.h"
#include "base/user_error.h"
#include "renderer/font_metrics.h"

namespace modescope {
namespace {

// Coordinates to 0.01 px: below any screen's or printer's resolution, and short files.
std::string Num(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string Rgb(const Color& c) {
  char buf[32];
  auto byte = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buf;
}

std::string Fill(const Color& c) {
  std::string s = "fill=\"" + Rgb(c) + "\"";
  if (c.a < 1) s += " fill-opacity=\"" + Num(c.a) + "\"";
  return s;
}

std::string Stroke(const Color& c, float w) {
  std::string s = "fill=\"none\" stroke=\"" + Rgb(c) + "\" stroke-width=\"" + Num(w) + "\"";
  if (c.a < 1) s += " stroke-opacity=\"" + Num(c.a) + "\"";
  return s;
}

std::string Points(const std::vector<Vec2>& pts) {
  std::string s;
  for (const Vec2& p : pts) s += (s.empty() ? "" : " ") + Num(p.x()) + "," + Num(p.y());
  return s;
}

std::string Escaped(const std::string& text) {
  std::string s;
  for (char ch : text) {
    switch (ch) {
      case '&': s += "&amp;"; break;
      case '<': s += "&lt;"; break;
      case '>': s += "&gt;"; break;
      case '"': s += "&quot;"; break;
      default: s += ch;
    }
  }
  return s;
}


}  // namespace

struct SvgCanvas::Impl {
  int width, height;
  FontMetrics font;
  std::ostringstream body;
  bool in_layer = false;
  Impl(int w, int h, const std::string& font_path) : width(w), height(h), font(font_path) {}
};

SvgCanvas::SvgCanvas(int width, int height, const std::string& font_path) {
  CheckCanvasSize(width, height);
  impl_ = std::make_unique<Impl>(width, height, font_path);
}
SvgCanvas::~SvgCanvas() = default;
int SvgCanvas::width() const { return impl_->width; }
int SvgCanvas::height() const { return impl_->height; }

void SvgCanvas::Clear(const Color& background) {
  impl_->body.str("");
  impl_->in_layer = false;
  impl_->body << "<rect class=\"background\" width=\"" << impl_->width << "\" height=\"" << impl_->height << "\" "
              << Fill(background) << "/>\n";
}

void SvgCanvas::BeginLayer(const std::string& name) {
  if (impl_->in_layer) impl_->body << "</g>\n";
  impl_->in_layer = !name.empty();
  if (impl_->in_layer) impl_->body << "<g class=\"" << Escaped(name) << "\">\n";
}

void SvgCanvas::FillRect(Vec2 a, Vec2 b, const Color& c) {
  const Vec2 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  impl_->body << "<rect x=\"" << Num(lo.x()) << "\" y=\"" << Num(lo.y()) << "\" width=\"" << Num(hi.x() - lo.x())
              << "\" height=\"" << Num(hi.y() - lo.y()) << "\" " << Fill(c) << "/>\n";
}

void SvgCanvas::StrokeRect(Vec2 a, Vec2 b, float w, const Color& c) {
  const Vec2 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  impl_->body << "<rect x=\"" << Num(lo.x()) << "\" y=\"" << Num(lo.y()) << "\" width=\"" << Num(hi.x() - lo.x())
              << "\" height=\"" << Num(hi.y() - lo.y()) << "\" " << Stroke(c, w) << "/>\n";
}

void SvgCanvas::FillDisc(Vec2 center, float r, const Color& c) {
  impl_->body << "<circle cx=\"" << Num(center.x()) << "\" cy=\"" << Num(center.y()) << "\" r=\"" << Num(r) << "\" "
              << Fill(c) << "/>\n";
}

void SvgCanvas::StrokeDisc(Vec2 center, float r, float w, const Color& c) {
  impl_->body << "<circle cx=\"" << Num(center.x()) << "\" cy=\"" << Num(center.y()) << "\" r=\"" << Num(r) << "\" "
              << Stroke(c, w) << "/>\n";
}

void SvgCanvas::DrawPolyline(const std::vector<Vec2>& pts, float w, const Color& c) {
  if (pts.empty()) return;
  impl_->body << "<polyline points=\"" << Points(pts) << "\" " << Stroke(c, w)
              << " stroke-linecap=\"round\" stroke-linejoin=\"round\"/>\n";
}

void SvgCanvas::DrawDashedPolyline(const std::vector<Vec2>& pts, float w, float dash, float gap, const Color& c) {
  if (pts.empty()) return;
  impl_->body << "<polyline points=\"" << Points(pts) << "\" " << Stroke(c, w) << " stroke-dasharray=\"" << Num(dash)
              << " " << Num(gap) << "\" stroke-linejoin=\"round\"/>\n";
}

void SvgCanvas::FillPolygon(const std::vector<Vec2>& pts, const Color& c) {
  if (pts.size() < 3) return;
  impl_->body << "<polygon points=\"" << Points(pts) << "\" " << Fill(c) << "/>\n";
}

void SvgCanvas::DrawImage(const Image& image, Vec2 tl, Vec2 size, float opacity) {
  if (image.width <= 0 || image.height <= 0) return;
  cv::Mat rgba(image.height, image.width, CV_8UC4, const_cast<std::uint8_t*>(image.rgba.data())), bgra;
  cv::cvtColor(rgba, bgra, cv::COLOR_RGBA2BGRA);
  std::vector<uchar> png;
  if (!cv::imencode(".png", bgra, png)) throw UserError("svg: cannot encode an embedded image");
  impl_->body << "<image x=\"" << Num(tl.x()) << "\" y=\"" << Num(tl.y()) << "\" width=\"" << Num(size.x())
              << "\" height=\"" << Num(size.y()) << "\" preserveAspectRatio=\"none\"";
  if (opacity < 1) impl_->body << " opacity=\"" << Num(opacity) << "\"";
  impl_->body << " xlink:href=\"data:image/png;base64," << Base64(png.data(), png.size()) << "\"/>\n";
}

void SvgCanvas::DrawText(const std::string& text, Vec2 origin, float size_px, const Color& c) {
  impl_->body << "<text x=\"" << Num(origin.x()) << "\" y=\"" << Num(origin.y()) << "\" font-size=\"" << Num(size_px)
              << "\" " << Fill(c) << ">" << Escaped(text) << "</text>\n";
}

float SvgCanvas::TextWidth(const std::string& text, float size_px) { return impl_->font.TextWidth(text, size_px); }

std::string SvgCanvas::Finish() {
  BeginLayer("");
  std::ostringstream doc;
  doc << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" version=\"1.1\" width=\"" << impl_->width << "\" height=\""
      << impl_->height << "\" viewBox=\"0 0 " << impl_->width << " " << impl_->height << "\" font-family=\""
      << DefaultFontFamily() << ", sans-serif\">\n"
      << impl_->body.str() << "</svg>\n";
  return doc.str();
}

}  // namespace modescope
