#include "renderer/canvas.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include <GL/gl.h>
#include <GL/glext.h>

#include <cmath>
#include <map>
#include <stdexcept>

#include "renderer/gl_context.h"

namespace modescope {
namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 pos_px;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 color;
uniform vec2 size_px;
out vec2 v_uv;
out vec4 v_color;
void main() {
  gl_Position = vec4(pos_px.x / size_px.x * 2.0 - 1.0, 1.0 - pos_px.y / size_px.y * 2.0, 0.0, 1.0);
  v_uv = uv;
  v_color = color;
})";

// uv.x < 0 marks plain geometry; otherwise the glyph atlas gives the coverage.
const char* kFragmentShader = R"(#version 330 core
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D atlas;
out vec4 frag;
void main() {
  float coverage = v_uv.x < 0.0 ? 1.0 : texture(atlas, v_uv).r;
  frag = vec4(v_color.rgb, v_color.a * coverage);
})";

constexpr int kAtlasSize = 1024;

struct Vertex {
  float x, y, u, v, r, g, b, a;
};

struct Glyph {
  int x = 0, y = 0, w = 0, h = 0;  // in the atlas
  int left = 0, top = 0;           // bearing
  float advance = 0;
};

GLuint Compile(GLenum type, const char* src) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("renderer: shader does not compile: ") + log);
  }
  return s;
}

// Decodes one UTF-8 code point at text[i], advancing i.
unsigned NextCodePoint(const std::string& text, size_t& i) {
  const unsigned char c = text[i++];
  if (c < 0x80) return c;
  int extra = c >= 0xf0 ? 3 : c >= 0xe0 ? 2 : c >= 0xc0 ? 1 : 0;
  unsigned cp = c & (0x3f >> extra);
  while (extra-- > 0 && i < text.size()) cp = (cp << 6) | (static_cast<unsigned char>(text[i++]) & 0x3f);
  return cp;
}

}  // namespace

std::string DefaultFontPath() { return MODESCOPE_FONT_PATH; }

struct Canvas::Impl {
  GlContext gl;
  GLuint program = 0, vao = 0, vbo = 0, atlas = 0;
  GLint size_loc = -1;
  std::vector<Vertex> verts;
  Color background;
  FT_Library ft = nullptr;
  FT_Face face = nullptr;
  std::map<std::pair<int, unsigned>, Glyph> glyphs;  // (pixel size, code point)
  std::vector<std::uint8_t> atlas_pixels = std::vector<std::uint8_t>(kAtlasSize * kAtlasSize, 0);
  bool atlas_dirty = true;
  int shelf_x = 1, shelf_y = 1, shelf_h = 0;

  Impl(int w, int h, const std::string& font) : gl(w, h) {
    if (FT_Init_FreeType(&ft)) throw std::runtime_error("renderer: cannot initialise FreeType");
    if (FT_New_Face(ft, font.c_str(), 0, &face)) {
      FT_Done_FreeType(ft);
      throw std::runtime_error(font + ": cannot load font");
    }
    program = glCreateProgram();
    glAttachShader(program, Compile(GL_VERTEX_SHADER, kVertexShader));
    glAttachShader(program, Compile(GL_FRAGMENT_SHADER, kFragmentShader));
    glLinkProgram(program);
    size_loc = glGetUniformLocation(program, "size_px");
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(0));
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(2 * sizeof(float)));
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(4 * sizeof(float)));
    for (int i = 0; i < 3; ++i) glEnableVertexAttribArray(i);
    glGenTextures(1, &atlas);
    glBindTexture(GL_TEXTURE_2D, atlas);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }

  ~Impl() {
    gl.Bind();
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
    glDeleteTextures(1, &atlas);
    glDeleteProgram(program);
    FT_Done_Face(face);
    FT_Done_FreeType(ft);
  }

  void Tri(Vec2 a, Vec2 b, Vec2 c, const Color& col) {
    for (const Vec2& p : {a, b, c}) verts.push_back({p.x(), p.y(), -1, -1, col.r, col.g, col.b, col.a});
  }

  void Quad(Vec2 a, Vec2 b, Vec2 c, Vec2 d, const Color& col) {
    Tri(a, b, c, col);
    Tri(a, c, d, col);
  }

  // Segments enough that the chord error stays under a quarter pixel.
  static int DiscSegments(float r) { return std::max(12, std::min(128, static_cast<int>(std::ceil(M_PI / std::acos(std::max(0.0f, 1.0f - 0.25f / std::max(r, 0.5f))))))); }

  const Glyph& GlyphFor(int size, unsigned cp) {
    auto key = std::make_pair(size, cp);
    auto it = glyphs.find(key);
    if (it != glyphs.end()) return it->second;
    Glyph g;
    FT_Set_Pixel_Sizes(face, 0, size);
    if (FT_Load_Char(face, cp, FT_LOAD_RENDER) == 0) {
      const FT_Bitmap& bm = face->glyph->bitmap;
      g.w = bm.width;
      g.h = bm.rows;
      g.left = face->glyph->bitmap_left;
      g.top = face->glyph->bitmap_top;
      g.advance = face->glyph->advance.x / 64.0f;
      if (shelf_x + g.w + 1 >= kAtlasSize) {
        shelf_x = 1;
        shelf_y += shelf_h + 1;
        shelf_h = 0;
      }
      if (shelf_y + g.h + 1 >= kAtlasSize) {  // atlas full: start over (rare: many sizes)
        std::fill(atlas_pixels.begin(), atlas_pixels.end(), 0);
        glyphs.clear();
        shelf_x = shelf_y = 1;
        shelf_h = 0;
      }
      g.x = shelf_x;
      g.y = shelf_y;
      for (int row = 0; row < g.h; ++row) {
        for (int col = 0; col < g.w; ++col) {
          atlas_pixels[(g.y + row) * kAtlasSize + g.x + col] = bm.buffer[row * bm.pitch + col];
        }
      }
      shelf_x += g.w + 1;
      shelf_h = std::max(shelf_h, g.h);
      atlas_dirty = true;
    }
    return glyphs.emplace(key, g).first->second;
  }
};

Canvas::Canvas(int width, int height, const std::string& font_path)
    : impl_(std::make_unique<Impl>(width, height, font_path)) {}
Canvas::~Canvas() = default;
int Canvas::width() const { return impl_->gl.width(); }
int Canvas::height() const { return impl_->gl.height(); }

void Canvas::Clear(const Color& background) {
  impl_->verts.clear();
  impl_->background = background;
}

void Canvas::FillRect(Vec2 a, Vec2 b, const Color& c) { impl_->Quad(a, {b.x(), a.y()}, b, {a.x(), b.y()}, c); }

void Canvas::StrokeRect(Vec2 a, Vec2 b, float w, const Color& c) {
  DrawPolyline({a, {b.x(), a.y()}, b, {a.x(), b.y()}, a}, w, c);
}

void Canvas::FillDisc(Vec2 center, float r, const Color& c) {
  const int n = Impl::DiscSegments(r);
  for (int i = 0; i < n; ++i) {
    const float a0 = 2 * M_PI * i / n, a1 = 2 * M_PI * (i + 1) / n;
    impl_->Tri(center, center + r * Vec2(std::cos(a0), std::sin(a0)), center + r * Vec2(std::cos(a1), std::sin(a1)), c);
  }
}

void Canvas::StrokeDisc(Vec2 center, float r, float w, const Color& c) {
  const int n = Impl::DiscSegments(r + w / 2);
  const float ro = r + w / 2, ri = std::max(0.0f, r - w / 2);
  for (int i = 0; i < n; ++i) {
    const float a0 = 2 * M_PI * i / n, a1 = 2 * M_PI * (i + 1) / n;
    const Vec2 d0(std::cos(a0), std::sin(a0)), d1(std::cos(a1), std::sin(a1));
    impl_->Quad(center + ri * d0, center + ro * d0, center + ro * d1, center + ri * d1, c);
  }
}

void Canvas::DrawPolyline(const std::vector<Vec2>& pts, float w, const Color& c) {
  if (pts.empty()) return;
  const float h = w / 2;
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const Vec2 d = pts[i + 1] - pts[i];
    const float len = d.norm();
    if (len < 1e-6f) continue;
    const Vec2 n = Vec2(-d.y(), d.x()) / len * h;
    impl_->Quad(pts[i] + n, pts[i + 1] + n, pts[i + 1] - n, pts[i] - n, c);
  }
  // Round joins and caps: a disc at every vertex.
  for (const Vec2& p : pts) FillDisc(p, h, c);
}

void Canvas::DrawDashedPolyline(const std::vector<Vec2>& pts, float w, float dash, float gap, const Color& c) {
  float phase = 0;  // distance into the current dash+gap period, carried across vertices
  const float period = dash + gap;
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const Vec2 d = pts[i + 1] - pts[i];
    const float len = d.norm();
    float s = 0;
    while (s < len) {
      const float in_period = std::fmod(phase + s, period);
      if (in_period < dash) {
        const float e = std::min(len, s + (dash - in_period));
        DrawPolyline({pts[i] + d * (s / len), pts[i] + d * (e / len)}, w, c);
        s = e;
      } else {
        s += period - in_period;
      }
    }
    phase = std::fmod(phase + len, period);
  }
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

void Canvas::FillPolygon(const std::vector<Vec2>& p, const Color& c) {
  for (size_t i = 1; i + 1 < p.size(); ++i) impl_->Tri(p[0], p[i], p[i + 1], c);
}

void Canvas::DrawText(const std::string& text, Vec2 origin, float size_px, const Color& c) {
  const int size = std::max(1, static_cast<int>(std::lround(size_px)));
  float x = origin.x();
  for (size_t i = 0; i < text.size();) {
    const Glyph& g = impl_->GlyphFor(size, NextCodePoint(text, i));
    if (g.w > 0 && g.h > 0) {
      const float x0 = std::round(x) + g.left, y0 = std::round(origin.y()) - g.top;
      const float u0 = static_cast<float>(g.x) / kAtlasSize, v0 = static_cast<float>(g.y) / kAtlasSize;
      const float u1 = static_cast<float>(g.x + g.w) / kAtlasSize, v1 = static_cast<float>(g.y + g.h) / kAtlasSize;
      auto v = [&](float px, float py, float u, float vv) {
        impl_->verts.push_back({px, py, u, vv, c.r, c.g, c.b, c.a});
      };
      v(x0, y0, u0, v0), v(x0 + g.w, y0, u1, v0), v(x0 + g.w, y0 + g.h, u1, v1);
      v(x0, y0, u0, v0), v(x0 + g.w, y0 + g.h, u1, v1), v(x0, y0 + g.h, u0, v1);
    }
    x += g.advance;
  }
}

float Canvas::TextWidth(const std::string& text, float size_px) {
  const int size = std::max(1, static_cast<int>(std::lround(size_px)));
  float x = 0;
  for (size_t i = 0; i < text.size();) x += impl_->GlyphFor(size, NextCodePoint(text, i)).advance;
  return x;
}

Image Canvas::Finish() {
  Impl& m = *impl_;
  m.gl.Bind();
  const Color& bg = m.background;
  glClearColor(bg.r, bg.g, bg.b, bg.a);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(m.program);
  glUniform2f(m.size_loc, static_cast<float>(m.gl.width()), static_cast<float>(m.gl.height()));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, m.atlas);
  if (m.atlas_dirty) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, kAtlasSize, kAtlasSize, 0, GL_RED, GL_UNSIGNED_BYTE, m.atlas_pixels.data());
    m.atlas_dirty = false;
  }
  glBindVertexArray(m.vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glBufferData(GL_ARRAY_BUFFER, m.verts.size() * sizeof(Vertex), m.verts.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(m.verts.size()));
  glFinish();
  return m.gl.ReadPixels();
}

}  // namespace modescope
