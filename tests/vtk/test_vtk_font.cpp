// The VTK workstations' fonts (phigs/vtk/src/font.cpp): UTF-8 decoding with U+FFFD for every
// invalid sequence, FreeType glyphs one cap height high, the font table and its fallbacks.
#include "font.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>

using namespace phigs;
using namespace phigs::vtk::detail;

namespace {

struct Ink {
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
};
Ink inkOf(const FontGlyph& g) {
  Ink ink;
  for (std::int32_t i : g.triangles) {
    const Point2& p = g.points[static_cast<std::size_t>(i)];
    ink.xmin = std::min(ink.xmin, p.x), ink.xmax = std::max(ink.xmax, p.x);
    ink.ymin = std::min(ink.ymin, p.y), ink.ymax = std::max(ink.ymax, p.y);
  }
  return ink;
}
double area(const FontGlyph& g) {
  double a = 0;
  for (std::size_t t = 0; t + 2 < g.triangles.size(); t += 3) {
    const Point2 p = g.points[static_cast<std::size_t>(g.triangles[t])];
    const Point2 q = g.points[static_cast<std::size_t>(g.triangles[t + 1])];
    const Point2 r = g.points[static_cast<std::size_t>(g.triangles[t + 2])];
    a += std::abs((q.x - p.x) * (r.y - p.y) - (r.x - p.x) * (q.y - p.y)) / 2;
  }
  return a;
}

/// Captures std::cerr while alive.
struct CaptureCerr {
  std::ostringstream text;
  std::streambuf* old = std::cerr.rdbuf(text.rdbuf());
  ~CaptureCerr() { std::cerr.rdbuf(old); }
};

}  // namespace

TEST(DecodeUtf8, DecodesOneToFourByteSequences) {
  EXPECT_EQ(decodeUtf8("A"), U"A");
  EXPECT_EQ(decodeUtf8("Pr\xc3\xadklad \xc5\xa1"), U"Príklad š");
  EXPECT_EQ(decodeUtf8("\xe2\x82\xac"), U"€");
  EXPECT_EQ(decodeUtf8("\xf0\x9f\x98\x80"), U"\U0001F600");
  EXPECT_EQ(decodeUtf8(""), U"");
}

TEST(DecodeUtf8, EveryMaximalInvalidSubsequenceBecomesOneReplacementCharacter) {
  EXPECT_EQ(decodeUtf8("\xff"), U"\uFFFD");
  EXPECT_EQ(decodeUtf8("A\x80"
                       "B"),
            U"A\uFFFDB");                      // stray continuation byte
  EXPECT_EQ(decodeUtf8("A\xc3"), U"A\uFFFD");  // truncated at the end
  EXPECT_EQ(decodeUtf8("\xe2\x82"
                       "A"),
            U"\uFFFDA");                                                   // truncated 3-byte prefix: one U+FFFD
  EXPECT_EQ(decodeUtf8("\xc0\xaf"), U"\uFFFD\uFFFD");                      // overlong '/': C0 never starts one
  EXPECT_EQ(decodeUtf8("\xe0\x80\xaf"), U"\uFFFD\uFFFD\uFFFD");            // overlong 3-byte form
  EXPECT_EQ(decodeUtf8("\xed\xa0\x80"), U"\uFFFD\uFFFD\uFFFD");            // a UTF-16 surrogate
  EXPECT_EQ(decodeUtf8("\xf4\x90\x80\x80"), U"\uFFFD\uFFFD\uFFFD\uFFFD");  // above U+10FFFF
  EXPECT_EQ(decodeUtf8("\xf0\x9f\x98"), U"\uFFFD");
  EXPECT_EQ(decodeUtf8("\xc3\xc3\xad"), U"\uFFFDí");  // the second byte starts afresh
}

TEST(FontLibrary, TheThreeFontsAreDejaVuSansSerifAndMono) {
  EXPECT_EQ(FontLibrary::fileName(1), "DejaVuSans.ttf");
  EXPECT_EQ(FontLibrary::fileName(2), "DejaVuSerif.ttf");
  EXPECT_EQ(FontLibrary::fileName(3), "DejaVuSansMono.ttf");
  EXPECT_EQ(FontLibrary::fileName(4), "");
  FontLibrary fonts;
  EXPECT_EQ(fonts.resolve(1), 1);
  EXPECT_EQ(fonts.resolve(2), 2);
  EXPECT_EQ(fonts.resolve(3), 3);
  EXPECT_EQ(fonts.resolve(0), 1);  // unavailable numbers draw font 1
  EXPECT_EQ(fonts.resolve(-2), 1);
  EXPECT_EQ(fonts.resolve(99), 1);
  EXPECT_NE(area(fonts.glyph(1, 'g')), area(fonts.glyph(2, 'g')));
  EXPECT_NE(area(fonts.glyph(1, 'g')), area(fonts.glyph(3, 'g')));
  EXPECT_EQ(&fonts.glyph(99, 'g'), &fonts.glyph(1, 'g'));  // cached per (font, code point)
  // Monospace: every advance is the same.
  EXPECT_DOUBLE_EQ(fonts.glyph(3, 'i').advance, fonts.glyph(3, 'W').advance);
  EXPECT_LT(fonts.glyph(1, 'i').advance, fonts.glyph(1, 'W').advance);
}

TEST(FontLibrary, KerningComesFromTheFontsKernTable) {
  FontLibrary fonts;
  EXPECT_LT(fonts.kerning(1, 'A', 'V'), -0.02);  // "AV" moves together
  EXPECT_LT(fonts.kerning(2, 'A', 'V'), -0.02);
  EXPECT_EQ(fonts.kerning(1, 'H', 'H'), 0.0);
  EXPECT_EQ(fonts.kerning(3, 'A', 'V'), 0.0);  // monospace has no kerning
}

TEST(FontLibrary, GlyphsAreOneCapHeightHighAndSitOnTheBaseline) {
  FontLibrary fonts;
  for (int font = 1; font <= 3; ++font) {
    const Ink h = inkOf(fonts.glyph(font, 'H'));
    EXPECT_NEAR(h.ymax, 1.0, 1e-9) << font;
    EXPECT_NEAR(h.ymin, 0.0, 1e-9) << font;
    const FontLines lines = fonts.lines(font);
    EXPECT_GT(lines.top, 1.0) << font;
    EXPECT_LT(lines.bottom, -0.1) << font;
    EXPECT_EQ(lines.cap, 1.0);
    const Ink g = inkOf(fonts.glyph(font, 'g'));
    EXPECT_LT(g.ymin, -0.2) << font;  // the descender
    EXPECT_GE(g.ymin, lines.bottom - 1e-9) << font;
  }
}

TEST(FontLibrary, CurvedOutlinesAreFlattenedAndFilledByTheNonZeroRule) {
  FontLibrary fonts;
  // 'O' is a ring: its area is that of the outer minus the inner contour, much less than its box.
  const FontGlyph& o = fonts.glyph(1, 'O');
  const Ink ink = inkOf(o);
  const double box = (ink.xmax - ink.xmin) * (ink.ymax - ink.ymin);
  EXPECT_GT(area(o), 0.2 * box);
  EXPECT_LT(area(o), 0.5 * box);
  EXPECT_GT(o.points.size(), 40u);  // curves became many chords
  // Accented letters carry their accent: more ink above the cap line than the base letter.
  EXPECT_GT(inkOf(fonts.glyph(1, U'Š')).ymax, 1.15);
  EXPECT_GT(area(fonts.glyph(1, U'š')), area(fonts.glyph(1, 's')) * 1.05);
  EXPECT_GT(area(fonts.glyph(1, U'í')), 0.0);
}

TEST(FontLibrary, AMissingGlyphDrawsTheNotdefBoxAndU_FFFDHasAGlyph) {
  FontLibrary fonts;
  const FontGlyph& missing = fonts.glyph(1, 0x10FFFD);  // a private-use code point no font has
  EXPECT_FALSE(missing.triangles.empty());
  EXPECT_GT(missing.advance, 0.0);
  EXPECT_EQ(missing.points, fonts.glyph(1, 0x10FFFC).points);  // both are .notdef
  const FontGlyph& replacement = fonts.glyph(1, replacementCharacter);
  EXPECT_FALSE(replacement.triangles.empty());
  EXPECT_NE(replacement.points, missing.points);
  EXPECT_TRUE(fonts.glyph(1, ' ').triangles.empty());
  EXPECT_GT(fonts.glyph(1, ' ').advance, 0.2);
}

TEST(FontLibrary, AMissingFontFileIsReportedOnceAndFallsBack) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "phigs-font-test";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", dir / "DejaVuSans.ttf",
                             std::filesystem::copy_options::overwrite_existing);
  CaptureCerr cerr;
  {
    FontLibrary fonts(dir.string());
    EXPECT_EQ(fonts.resolve(2), 1);
    EXPECT_EQ(fonts.resolve(2), 1);
    EXPECT_EQ(fonts.resolve(3), 1);
    EXPECT_EQ(fonts.glyph(2, 'A').points, fonts.glyph(1, 'A').points);
  }
  FontLibrary again(dir.string());
  EXPECT_EQ(again.resolve(2), 1);
  const std::string text = cerr.text.str();
  const std::string serif = (dir / "DejaVuSerif.ttf").string();
  EXPECT_NE(text.find("phigs: warning: font file " + serif + " cannot be opened; text drawn in font 1 instead\n"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find(serif), text.rfind(serif)) << "reported more than once:\n" << text;
  EXPECT_NE(text.find("DejaVuSansMono.ttf"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(FontLibrary, WithoutAnyFontTextIsDrawnInTheStrokeFont) {
  CaptureCerr cerr;
  FontLibrary fonts("/nonexistent/phigs-fonts");
  EXPECT_EQ(fonts.resolve(1), 0);
  EXPECT_EQ(fonts.resolve(2), 0);
  EXPECT_FALSE(fonts.glyph(1, 'A').triangles.empty());
  EXPECT_EQ(fonts.glyph(1, U'š').points, fonts.glyph(1, '?').points);  // ASCII only
  EXPECT_EQ(fonts.kerning(1, 'A', 'V'), 0.0);
  EXPECT_NE(
      cerr.text.str().find("/nonexistent/phigs-fonts/DejaVuSans.ttf cannot be opened; text drawn in VTK's stroke font"),
      std::string::npos)
      << cerr.text.str();
}
