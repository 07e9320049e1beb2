#include "render/font.hpp"

#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <mutex>

#include "render/render_error.hpp"

namespace gnplab {

namespace {

/// The file of the font fontconfig matches to "DejaVu Sans" (empty if none).
std::string dejaVuSansFile() {
  std::string path;
  if (!FcInit()) return path;
  FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>("DejaVu Sans:style=Book"));
  FcConfigSubstitute(nullptr, pattern, FcMatchPattern);
  FcDefaultSubstitute(pattern);
  FcResult result = FcResultNoMatch;
  FcPattern* match = FcFontMatch(nullptr, pattern, &result);
  FcChar8* file = nullptr;
  FcChar8* family = nullptr;
  // Only DejaVu itself: a fallback font would measure text differently from the SVGs' font name.
  if (match && FcPatternGetString(match, FC_FAMILY, 0, &family) == FcResultMatch &&
      std::string_view(reinterpret_cast<const char*>(family)) == "DejaVu Sans" &&
      FcPatternGetString(match, FC_FILE, 0, &file) == FcResultMatch) {
    path = reinterpret_cast<const char*>(file);
  }
  if (match) FcPatternDestroy(match);
  FcPatternDestroy(pattern);
  return path;
}

}  // namespace

std::u32string decodeUtf8(std::string_view s) {
  std::u32string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
    char32_t code = extra == 0 ? c : extra == 1 ? c & 0x1F : extra == 2 ? c & 0x0F : c & 0x07;
    bool ok = extra >= 0 && i + static_cast<std::size_t>(extra) < s.size();
    for (int k = 1; ok && k <= extra; ++k) {
      const auto d = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      ok = (d >> 6) == 0x2;
      code = (code << 6) | (d & 0x3F);
    }
    out.push_back(ok ? code : U'\uFFFD');
    i += ok ? static_cast<std::size_t>(extra) + 1 : 1;
  }
  return out;
}

// FreeType's face is not thread-safe: every use holds the mutex.
struct Font::Native {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  std::mutex mutex;
  void size(double px) {
    // 26.6 fixed point: sizes to 1/64 px, so that the PNG's text is as wide as the SVG's.
    FT_Set_Char_Size(face, 0, static_cast<FT_F26Dot6>(std::lround(px * 64.0)), 72, 72);
  }
};

bool figureFontFound() {
  try {
    (void)Font::standard();
    return true;
  } catch (const RenderError&) {
    return false;
  }
}

Font& Font::standard() {
  static Font font;
  return font;
}

Font::Font() : m_native(new Native) {
  const std::string file = dejaVuSansFile();
  if (file.empty()) {
    delete m_native;
    throw RenderError("no DejaVu Sans font for the figures' text (install fonts-dejavu-core)");
  }
  if (FT_Init_FreeType(&m_native->library) != 0 || FT_New_Face(m_native->library, file.c_str(), 0, &m_native->face) != 0) {
    if (m_native->library) FT_Done_FreeType(m_native->library);
    delete m_native;
    throw RenderError(file + ": FreeType cannot read this font");
  }
  m_family = m_native->face->family_name ? m_native->face->family_name : "DejaVu Sans";
  // The cap height from the letter H's outline at a large size.
  m_native->size(1000.0);
  if (FT_Load_Char(m_native->face, 'H', FT_LOAD_NO_HINTING) == 0) m_capRatio = static_cast<double>(m_native->face->glyph->metrics.height) / 64.0 / 1000.0;
}

Font::~Font() {
  FT_Done_Face(m_native->face);
  FT_Done_FreeType(m_native->library);
  delete m_native;
}

double Font::width(std::string_view utf8, double sizePx) {
  const std::lock_guard<std::mutex> lock(m_native->mutex);
  m_native->size(sizePx);
  double w = 0.0;
  for (char32_t c : decodeUtf8(utf8)) {
    // Unhinted advances: the width does not depend on how the glyphs are rasterised.
    if (FT_Load_Char(m_native->face, c, FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) == 0) w += static_cast<double>(m_native->face->glyph->linearHoriAdvance) / 65536.0;
  }
  return w;
}

TextBitmap Font::rasterise(std::string_view utf8, double sizePx) {
  const std::lock_guard<std::mutex> lock(m_native->mutex);
  m_native->size(sizePx);
  FT_Face face = m_native->face;
  struct Placed {
    int left, top, width, rows, pitch;
    std::vector<std::uint8_t> pixels;
  };
  std::vector<Placed> glyphs;
  double pen = 0.0;
  int minX = 0, maxX = 1, minY = 0, maxY = 1;  // relative to the baseline's left end, y down
  for (char32_t c : decodeUtf8(utf8)) {
    if (FT_Load_Char(face, c, FT_LOAD_NO_HINTING | FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot g = face->glyph;
    Placed p{static_cast<int>(std::floor(pen)) + g->bitmap_left, -g->bitmap_top, static_cast<int>(g->bitmap.width),
             static_cast<int>(g->bitmap.rows), g->bitmap.pitch, {}};
    for (int r = 0; r < p.rows; ++r) {
      const unsigned char* row = g->bitmap.buffer + static_cast<std::ptrdiff_t>(r) * p.pitch;
      p.pixels.insert(p.pixels.end(), row, row + p.width);
    }
    minX = std::min(minX, p.left);
    maxX = std::max(maxX, p.left + p.width);
    minY = std::min(minY, p.top);
    maxY = std::max(maxY, p.top + p.rows);
    pen += static_cast<double>(g->linearHoriAdvance) / 65536.0;
    glyphs.push_back(std::move(p));
  }
  TextBitmap out;
  out.width = maxX - minX;
  out.height = maxY - minY;
  out.originX = -minX;
  out.originY = -minY;
  out.alpha.assign(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height), 0);
  for (const Placed& p : glyphs) {
    for (int r = 0; r < p.rows; ++r) {
      for (int x = 0; x < p.width; ++x) {
        std::uint8_t& dst = out.alpha[static_cast<std::size_t>(p.top - minY + r) * static_cast<std::size_t>(out.width) +
                                      static_cast<std::size_t>(p.left - minX + x)];
        dst = std::max(dst, p.pixels[static_cast<std::size_t>(r * p.width + x)]);
      }
    }
  }
  return out;
}

}  // namespace gnplab
