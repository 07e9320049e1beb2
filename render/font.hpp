#pragma once
/// The figures' typeface: DejaVu Sans (found by fontconfig), measured and rasterised anti-aliased
/// by FreeType. One font for the process, loaded at its first use; safe to use from any thread.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gnplab {

/// A line of text rasterised: 8-bit coverage, `width` × `height`, row 0 at the top; the
/// baseline's left end is at (originX, originY) in it.
struct TextBitmap {
  int width = 0, height = 0;
  double originX = 0.0, originY = 0.0;
  std::vector<std::uint8_t> alpha;
};

class Font {
 public:
  /// The process's font; throws RenderError naming the missing package if there is none.
  static Font& standard();

  /// The family name an SVG names ("DejaVu Sans").
  const std::string& family() const { return m_family; }
  /// Height of capital letters as a fraction of the font size (0.73 for DejaVu Sans).
  double capHeightRatio() const { return m_capRatio; }
  /// The advance width of a line of UTF-8 text at a font size in pixels.
  double width(std::string_view utf8, double sizePx);
  /// The line rasterised at a font size in pixels.
  TextBitmap rasterise(std::string_view utf8, double sizePx);

  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;
  ~Font();

 private:
  Font();
  struct Native;
  Native* m_native;
  std::string m_family;
  double m_capRatio = 0.73;
};

/// Whether the figures' font is there (Font::standard() would not throw).
bool figureFontFound();

/// The code points of UTF-8 text; a malformed byte is read as U+FFFD.
std::u32string decodeUtf8(std::string_view text);

}  // namespace gnplab
