#pragma once
// Private to phigs::vtk: UTF-8 decoding and filled glyphs from TrueType fonts (FreeType), in
// units of the font's cap height, so that a PHIGS character height h scales them by h.
#include <phigs/enumerations.hpp>
#include <phigs/matrix.hpp>
#include <phigs/workstation_description.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace phigs::vtk::detail {

/// The replacement character drawn for every invalid UTF-8 sequence.
inline constexpr char32_t replacementCharacter = 0xFFFD;

/// Decodes UTF-8. Each maximal invalid subsequence (a stray continuation byte, a truncated
/// sequence, an overlong form, a surrogate, a value above U+10FFFF) becomes one U+FFFD, as
/// Unicode's "substitution of maximal subparts" recommends; decoding never fails.
std::u32string decodeUtf8(std::string_view text);

/// The lines of a font that text alignment refers to, in cap heights above the baseline.
struct FontLines {
  double top = 1.2;      ///< the font's ascender (ISO: top line)
  double cap = 1.0;      ///< the cap line: the character height of PHIGS
  double half = 0.5;     ///< half of the cap height
  double bottom = -0.3;  ///< the font's descender (ISO: bottom line), negative
};

/// A glyph filled by the non-zero rule, in cap heights, origin at the left of its body on the
/// baseline.
struct FontGlyph {
  std::vector<Point2> points;
  std::vector<std::int32_t> triangles;  ///< three indices into points per triangle
  double advance = 0.0;                 ///< width of the character body
};

/// The fonts of the VTK workstations: PHIGS text font 1 sans (DejaVu Sans, the default), 2
/// serif (DejaVu Serif), 3 monospace (DejaVu Sans Mono). Faces are opened when first used and
/// glyphs are cached per (font, code point). A font number without a font (any other number,
/// or a font whose file is missing) draws font 1; if font 1 itself cannot be opened, text is
/// drawn in VTK's built-in stroke font (ASCII only, others as '?'). Each missing file is
/// reported once per process on stderr.
class FontLibrary {
 public:
  /// Fonts are looked up in `directory`.
  explicit FontLibrary(std::string directory = defaultDirectory());
  ~FontLibrary();
  FontLibrary(const FontLibrary&) = delete;
  FontLibrary& operator=(const FontLibrary&) = delete;

  /// $PHIGS_FONT_DIR if it is set, otherwise Debian's fonts-dejavu-core directory.
  static std::string defaultDirectory();
  /// The file name of PHIGS font 1, 2 or 3 ("DejaVuSans.ttf"); empty for other numbers.
  static std::string_view fileName(int font) noexcept;

  /// The font that draws PHIGS font `font`: 1, 2 or 3 when its face opens, otherwise 1 if that
  /// opens, otherwise 0 (the built-in stroke font).
  int resolve(int font);
  /// The glyph of `codePoint` in font resolve(font); the font's .notdef glyph (a box) when the
  /// font has no glyph for it.
  const FontGlyph& glyph(int font, char32_t codePoint);
  /// The kerning between two adjacent characters, in cap heights (0 without a kerning table).
  double kerning(int font, char32_t left, char32_t right);
  /// The alignment lines of font resolve(font).
  FontLines lines(int font);

 private:
  struct Face;
  Face* face(int resolved);
  const FontGlyph& strokeGlyph(char32_t codePoint);

  std::string directory_;
  struct Library;
  std::unique_ptr<Library> library_;
  std::unique_ptr<Face> faces_[4];
  bool tried_[4] = {};
  std::unordered_map<std::uint64_t, FontGlyph> glyphs_;
};

/// A string laid out in glyph units (cap height 1) along the base (x) and up (y) vectors: each
/// character body is advance · expansion wide and top − bottom high; bodies are `spacing` apart
/// along the path (on UP and DOWN paths centred on the path's centre line).
struct TextLayout {
  struct Placed {
    const FontGlyph* glyph;
    double x, y;  ///< left of the body, baseline
    char32_t codePoint;
  };
  std::vector<Placed> placed;
  TextPath path = TextPath::Right;
  FontLines lines;
  double xmin = 0, xmax = 0;                   ///< the bodies' left and right
  double topBaseline = 0, bottomBaseline = 0;  ///< the first / last character's baseline
  double alignX = 0, alignY = 0;               ///< the point the alignment puts at the text position
  double advance = 0;                          ///< the path's length: a next string starts this far on
  /// The text extent rectangle and concatenation offset (INQUIRE TEXT EXTENT) in TLC for
  /// character height `height`.
  TextExtent extent(double height) const;
};

/// Lays `chars` out in font resolve(font) with ISO's NORMAL alignment per path resolved: on UP
/// and DOWN paths TOP and CAP refer to the topmost character, BASE and BOTTOM to the bottommost,
/// HALF to midway between their half lines.
TextLayout layoutText(FontLibrary& fonts, int font, const std::u32string& chars, double expansion, double spacing,
                      TextPath path, TextAlignment alignment);

}  // namespace phigs::vtk::detail
