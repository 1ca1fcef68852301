#include "renderer/raster_canvas.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include <GL/gl.h>
#include <GL/glext.h>

#include <cmath>
#include <cstring>
#include <map>

#include "base/user_error.h"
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

// Shapes and text: uv.x < 0 marks plain geometry, otherwise the glyph atlas gives
// the coverage. Images (image_mode 1): the photo's colour at the vertex alpha.
const char* kFragmentShader = R"(#version 330 core
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D atlas;
uniform sampler2D photo;
uniform int image_mode;
out vec4 frag;
void main() {
  if (image_mode == 1) {
    vec4 p = texture(photo, v_uv);
    frag = vec4(p.rgb, p.a * v_color.a);
    return;
  }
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
    throw UserError(std::string("renderer: shader does not compile: ") + log);
  }
  return s;
}

}  // namespace

// A run of vertices drawn with one texture: the glyph atlas, or an image.
struct Batch {
  size_t first = 0;
  int image = -1;  // index into the frame's images; -1: shapes and text
};

// An uploaded image, kept while the next frames draw the same pixels (a video's background).
struct ImageTexture {
  GLuint texture = 0;
  Image pixels;
  bool used = false;
};

struct RasterCanvas::Impl {
  GlContext gl;
  int width = 0, height = 0;  // logical size; the context is width*scale x height*scale
  float scale = 1;
  std::vector<Batch> batches;
  std::vector<ImageTexture> textures;
  std::vector<int> frame_images;  // per image batch: the texture it samples
  GLuint program = 0, vao = 0, vbo = 0, atlas = 0;
  GLint size_loc = -1, mode_loc = -1;
  std::vector<Vertex> verts;
  Color background;
  FT_Library ft = nullptr;
  FT_Face face = nullptr;
  std::map<std::pair<int, unsigned>, Glyph> glyphs;  // (pixel size, code point)
  std::vector<std::uint8_t> atlas_pixels = std::vector<std::uint8_t>(kAtlasSize * kAtlasSize, 0);
  bool atlas_dirty = true;
  int shelf_x = 1, shelf_y = 1, shelf_h = 0;

  Impl(int w, int h, float s, const std::string& font)
      : gl(static_cast<int>(std::lround(w * s)), static_cast<int>(std::lround(h * s))), width(w), height(h), scale(s) {
    if (FT_Init_FreeType(&ft)) throw UserError("renderer: cannot initialise FreeType");
    if (FT_New_Face(ft, font.c_str(), 0, &face)) {
      FT_Done_FreeType(ft);
      throw UserError(font + ": cannot load font");
    }
    program = glCreateProgram();
    glAttachShader(program, Compile(GL_VERTEX_SHADER, kVertexShader));
    glAttachShader(program, Compile(GL_FRAGMENT_SHADER, kFragmentShader));
    glLinkProgram(program);
    size_loc = glGetUniformLocation(program, "size_px");
    mode_loc = glGetUniformLocation(program, "image_mode");
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "atlas"), 0);
    glUniform1i(glGetUniformLocation(program, "photo"), 1);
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
    for (auto& t : textures) glDeleteTextures(1, &t.texture);
    glDeleteProgram(program);
    FT_Done_Face(face);
    FT_Done_FreeType(ft);
  }

  // Starts a shapes batch when the last one drew an image.
  void ShapesBatch() {
    if (batches.empty() || batches.back().image >= 0) batches.push_back({verts.size(), -1});
  }

  // The texture holding `image`: reused when the same pixels were uploaded before.
  int TextureFor(const Image& image) {
    for (size_t i = 0; i < textures.size(); ++i) {
      const Image& p = textures[i].pixels;
      if (p.width == image.width && p.height == image.height && std::memcmp(p.rgba.data(), image.rgba.data(), p.rgba.size()) == 0) {
        return static_cast<int>(i);
      }
    }
    ImageTexture t;
    t.pixels = image;
    gl.Bind();
    glGenTextures(1, &t.texture);
    glBindTexture(GL_TEXTURE_2D, t.texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    textures.push_back(std::move(t));
    return static_cast<int>(textures.size()) - 1;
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

namespace {
// Checked before the GL context is made (the member initialiser needs the width).
int CheckedSize(int width, int height, float scale) {
  CheckCanvasSize(width, height);
  if (!(scale >= 0.25f && scale <= 8.0f)) throw UserError("--scale: expected 0.25 .. 8, got " + std::to_string(scale));
  return width;
}
}  // namespace

RasterCanvas::RasterCanvas(int width, int height, float scale, const std::string& font_path)
    : impl_(std::make_unique<Impl>(CheckedSize(width, height, scale), height, scale, font_path)) {}
RasterCanvas::~RasterCanvas() = default;
int RasterCanvas::width() const { return impl_->width; }
int RasterCanvas::height() const { return impl_->height; }
float RasterCanvas::scale() const { return impl_->scale; }

void RasterCanvas::Clear(const Color& background) {
  impl_->verts.clear();
  impl_->batches.clear();
  impl_->frame_images.clear();
  // Keep the last few images uploaded (a video's background), not every one ever drawn.
  auto& t = impl_->textures;
  while (t.size() > 4) {
    impl_->gl.Bind();
    glDeleteTextures(1, &t.front().texture);
    t.erase(t.begin());
  }
  impl_->background = background;
}

void RasterCanvas::FillRect(Vec2 a, Vec2 b, const Color& c) {
  impl_->ShapesBatch();
  impl_->Quad(a, {b.x(), a.y()}, b, {a.x(), b.y()}, c);
}

void RasterCanvas::FillDisc(Vec2 center, float r, const Color& c) {
  impl_->ShapesBatch();
  const int n = Impl::DiscSegments(r * impl_->scale);
  for (int i = 0; i < n; ++i) {
    const float a0 = 2 * M_PI * i / n, a1 = 2 * M_PI * (i + 1) / n;
    impl_->Tri(center, center + r * Vec2(std::cos(a0), std::sin(a0)), center + r * Vec2(std::cos(a1), std::sin(a1)), c);
  }
}

void RasterCanvas::StrokeDisc(Vec2 center, float r, float w, const Color& c) {
  impl_->ShapesBatch();
  const int n = Impl::DiscSegments((r + w / 2) * impl_->scale);
  const float ro = r + w / 2, ri = std::max(0.0f, r - w / 2);
  for (int i = 0; i < n; ++i) {
    const float a0 = 2 * M_PI * i / n, a1 = 2 * M_PI * (i + 1) / n;
    const Vec2 d0(std::cos(a0), std::sin(a0)), d1(std::cos(a1), std::sin(a1));
    impl_->Quad(center + ri * d0, center + ro * d0, center + ro * d1, center + ri * d1, c);
  }
}

void RasterCanvas::DrawPolyline(const std::vector<Vec2>& pts, float w, const Color& c) {
  if (pts.empty()) return;
  impl_->ShapesBatch();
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

void RasterCanvas::DrawDashedPolyline(const std::vector<Vec2>& pts, float w, float dash, float gap, const Color& c) {
  // In double, and with a tolerance at a dash's end: in float a position just short of a dash's
  // end could advance by nothing, and the loop never ended.
  constexpr double kTolerance = 1e-6;
  const double period = static_cast<double>(dash) + gap;
  if (!(period > kTolerance) || !(dash > 0)) return DrawPolyline(pts, w, c);
  double phase = 0;  // distance into the current dash+gap period, carried across vertices
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const Vec2 d = pts[i + 1] - pts[i];
    const double len = d.norm();
    double s = 0;
    while (s < len) {
      double in_period = std::fmod(phase + s, period);
      if (period - in_period < kTolerance) in_period = 0;  // a period's end, rounded
      if (in_period < dash - kTolerance) {
        const double e = std::min(len, s + (dash - in_period));
        DrawPolyline({pts[i] + d * static_cast<float>(s / len), pts[i] + d * static_cast<float>(e / len)}, w, c);
        s = e;
      } else {
        s += period - in_period;
      }
    }
    phase = std::fmod(phase + len, period);
  }
}

void RasterCanvas::FillPolygon(const std::vector<Vec2>& p, const Color& c) {
  impl_->ShapesBatch();
  for (size_t i = 1; i + 1 < p.size(); ++i) impl_->Tri(p[0], p[i], p[i + 1], c);
}

void RasterCanvas::DrawImage(const Image& image, Vec2 tl, Vec2 size, float opacity) {
  if (image.width <= 0 || image.height <= 0) return;
  Impl& m = *impl_;
  m.batches.push_back({m.verts.size(), static_cast<int>(m.frame_images.size())});
  m.frame_images.push_back(m.TextureFor(image));
  const Vec2 br = tl + size;
  auto v = [&](float x, float y, float u, float vv) { m.verts.push_back({x, y, u, vv, 1, 1, 1, opacity}); };
  v(tl.x(), tl.y(), 0, 0), v(br.x(), tl.y(), 1, 0), v(br.x(), br.y(), 1, 1);
  v(tl.x(), tl.y(), 0, 0), v(br.x(), br.y(), 1, 1), v(tl.x(), br.y(), 0, 1);
}

void RasterCanvas::DrawText(const std::string& text, Vec2 origin, float size_px, const Color& c) {
  impl_->ShapesBatch();
  // Glyphs are rasterised at the output's resolution and placed on its pixel grid.
  const float s = impl_->scale;
  const int size = std::max(1, static_cast<int>(std::lround(size_px * s)));
  float x = origin.x() * s;
  for (size_t i = 0; i < text.size();) {
    const Glyph& g = impl_->GlyphFor(size, NextCodePoint(text, i));
    if (g.w > 0 && g.h > 0) {
      const float x0 = (std::round(x) + g.left) / s, y0 = (std::round(origin.y() * s) - g.top) / s;
      const float gw = g.w / s, gh = g.h / s;
      const float u0 = static_cast<float>(g.x) / kAtlasSize, v0 = static_cast<float>(g.y) / kAtlasSize;
      const float u1 = static_cast<float>(g.x + g.w) / kAtlasSize, v1 = static_cast<float>(g.y + g.h) / kAtlasSize;
      auto v = [&](float px, float py, float u, float vv) {
        impl_->verts.push_back({px, py, u, vv, c.r, c.g, c.b, c.a});
      };
      v(x0, y0, u0, v0), v(x0 + gw, y0, u1, v0), v(x0 + gw, y0 + gh, u1, v1);
      v(x0, y0, u0, v0), v(x0 + gw, y0 + gh, u1, v1), v(x0, y0 + gh, u0, v1);
    }
    x += g.advance;
  }
}

float RasterCanvas::TextWidth(const std::string& text, float size_px) {
  const float s = impl_->scale;
  const int size = std::max(1, static_cast<int>(std::lround(size_px * s)));
  float x = 0;
  for (size_t i = 0; i < text.size();) x += impl_->GlyphFor(size, NextCodePoint(text, i)).advance;
  return x / s;
}

Image RasterCanvas::Finish() {
  Impl& m = *impl_;
  m.gl.Bind();
  const Color& bg = m.background;
  glClearColor(bg.r, bg.g, bg.b, bg.a);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(m.program);
  glUniform2f(m.size_loc, static_cast<float>(m.width), static_cast<float>(m.height));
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
  for (size_t b = 0; b < m.batches.size(); ++b) {
    const size_t end = b + 1 < m.batches.size() ? m.batches[b + 1].first : m.verts.size();
    if (end == m.batches[b].first) continue;
    const int image = m.batches[b].image;
    glUniform1i(m.mode_loc, image >= 0 ? 1 : 0);
    if (image >= 0) {
      glActiveTexture(GL_TEXTURE1);
      glBindTexture(GL_TEXTURE_2D, m.textures[m.frame_images[image]].texture);
      glActiveTexture(GL_TEXTURE0);
    }
    glDrawArrays(GL_TRIANGLES, static_cast<GLint>(m.batches[b].first), static_cast<GLsizei>(end - m.batches[b].first));
  }
  glFinish();
  return m.gl.ReadPixels();
}

}  // namespace modescope
