#include "font.hpp"

#include <phigs/geometry/tessellation.hpp>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>
#include <vtkVectorText.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <set>

namespace phigs::vtk::detail {

std::u32string decodeUtf8(std::string_view text) {
  std::u32string out;
  out.reserve(text.size());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const auto b = static_cast<unsigned char>(text[i]);
    if (b < 0x80) {
      out.push_back(b);
      ++i;
      continue;
    }
    // The length of the sequence and the range its second byte must fall in (Unicode table
    // 3-7: this excludes overlong forms, surrogates and values above U+10FFFF).
    std::size_t length = 0;
    unsigned char low = 0x80, high = 0xBF;
    char32_t cp = 0;
    if (b >= 0xC2 && b <= 0xDF) {
      length = 2, cp = b & 0x1F;
    } else if (b >= 0xE0 && b <= 0xEF) {
      length = 3, cp = b & 0x0F;
      if (b == 0xE0) low = 0xA0;
      if (b == 0xED) high = 0x9F;
    } else if (b >= 0xF0 && b <= 0xF4) {
      length = 4, cp = b & 0x07;
      if (b == 0xF0) low = 0x90;
      if (b == 0xF4) high = 0x8F;
    } else {
      out.push_back(replacementCharacter);  // a continuation byte, C0, C1 or F5..FF
      ++i;
      continue;
    }
    std::size_t k = 1;
    for (; k < length && i + k < n; ++k) {
      const auto c = static_cast<unsigned char>(text[i + k]);
      if (c < low || c > high) break;
      cp = (cp << 6) | (c & 0x3F);
      low = 0x80, high = 0xBF;
    }
    out.push_back(k == length ? cp : replacementCharacter);
    i += k;  // a maximal invalid prefix is replaced once; its next byte starts afresh
  }
  return out;
}

// ---- FreeType

struct FontLibrary::Library {
  FT_Library library = nullptr;
  Library() {
    if (FT_Init_FreeType(&library) != 0) library = nullptr;
  }
  ~Library() {
    if (library) FT_Done_FreeType(library);
  }
};

struct FontLibrary::Face {
  FT_Face face = nullptr;
  double unitsPerCap = 1.0;  // font units in one cap height
  FontLines lines;
  ~Face() {
    if (face) FT_Done_Face(face);
  }
};

namespace {

/// Reports a missing font file once per process (a workstation is opened many times).
void reportMissing(const std::string& path, std::string_view fallback) {
  static std::mutex mutex;
  static std::set<std::string> reported;
  const std::lock_guard lock(mutex);
  if (!reported.insert(path).second) return;
  std::cerr << "phigs: warning: font file " << path << " cannot be opened; text drawn in " << fallback << " instead\n";
}

/// Flattens an outline into polygons (font units). Curves are cut into chords that stray at
/// most `tolerance` from the curve: a quadratic's deviation with n chords is |p0-2p1+p2|/(8n²).
struct Flattener {
  std::vector<std::vector<Point2>> contours;
  Point2 last{0.0};
  double tolerance = 1.0;

  static Point2 p(const FT_Vector* v) { return {static_cast<double>(v->x), static_cast<double>(v->y)}; }
  int pieces(double deviation) const {
    return std::clamp(static_cast<int>(std::ceil(std::sqrt(deviation / tolerance))), 1, 64);
  }
  static int moveTo(const FT_Vector* to, void* user) {
    auto& f = *static_cast<Flattener*>(user);
    f.contours.emplace_back();
    f.last = p(to);
    f.contours.back().push_back(f.last);
    return 0;
  }
  static int lineTo(const FT_Vector* to, void* user) {
    auto& f = *static_cast<Flattener*>(user);
    f.last = p(to);
    f.contours.back().push_back(f.last);
    return 0;
  }
  static int conicTo(const FT_Vector* control, const FT_Vector* to, void* user) {
    auto& f = *static_cast<Flattener*>(user);
    const Point2 a = f.last, c = p(control), b = p(to);
    const int n = f.pieces(glm::length(a - 2.0 * c + b) / 8.0);
    for (int k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / n, u = 1 - t;
      f.contours.back().push_back(u * u * a + 2 * u * t * c + t * t * b);
    }
    f.last = b;
    return 0;
  }
  static int cubicTo(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
    auto& f = *static_cast<Flattener*>(user);
    const Point2 a = f.last, p1 = p(c1), p2 = p(c2), b = p(to);
    // A cubic's deviation from n chords is at most 3/4 · max second difference / n².
    const double d = std::max(glm::length(a - 2.0 * p1 + p2), glm::length(p1 - 2.0 * p2 + b)) * 0.75;
    const int n = f.pieces(d);
    for (int k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / n, u = 1 - t;
      f.contours.back().push_back(u * u * u * a + 3 * u * u * t * p1 + 3 * u * t * t * p2 + t * t * t * b);
    }
    f.last = b;
    return 0;
  }
};

/// Triangulates outline contours (in font units) by the non-zero rule and scales them.
FontGlyph fill(std::vector<std::vector<Point2>> contours, double scale, double advance) {
  for (auto& c : contours)  // FreeType repeats the start point at the end of a closed contour
    if (c.size() > 1 && c.front() == c.back()) c.pop_back();
  const geometry::Tessellation t = geometry::tessellate(contours, geometry::WindingRule::NonZero);
  FontGlyph g;
  g.points.reserve(t.points.size());
  for (const Point2& q : t.points) g.points.push_back(q * scale);
  g.triangles = t.triangles;
  g.advance = advance * scale;
  return g;
}

}  // namespace

FontLibrary::FontLibrary(std::string directory)
    : directory_(std::move(directory)), library_(std::make_unique<Library>()) {}

FontLibrary::~FontLibrary() = default;

std::string FontLibrary::defaultDirectory() {
  if (const char* dir = std::getenv("PHIGS_FONT_DIR"); dir && *dir) return dir;
  return "/usr/share/fonts/truetype/dejavu";
}

std::string_view FontLibrary::fileName(int font) noexcept {
  switch (font) {
    case 1:
      return "DejaVuSans.ttf";
    case 2:
      return "DejaVuSerif.ttf";
    case 3:
      return "DejaVuSansMono.ttf";
    default:
      return {};
  }
}

FontLibrary::Face* FontLibrary::face(int resolved) {
  if (resolved < 1 || resolved > 3) return nullptr;
  const auto i = static_cast<std::size_t>(resolved);
  if (tried_[i]) return faces_[i].get();
  tried_[i] = true;
  const std::string path = directory_ + "/" + std::string(fileName(resolved));
  auto f = std::make_unique<Face>();
  if (!library_->library || FT_New_Face(library_->library, path.c_str(), 0, &f->face) != 0 ||
      !FT_IS_SCALABLE(f->face)) {
    reportMissing(path, resolved == 1 ? "VTK's stroke font (ASCII only)" : "font 1");
    return nullptr;
  }
  // PHIGS's character height is the cap height: measure the capital H (the OS/2 table's
  // sCapHeight is missing from older fonts); fall back to 0.7 em.
  FT_Face face = f->face;
  double cap = 0.7 * face->units_per_EM;
  if (const FT_UInt h = FT_Get_Char_Index(face, 'H');
      h != 0 && FT_Load_Glyph(face, h, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) == 0) {
    FT_BBox box;
    FT_Outline_Get_CBox(&face->glyph->outline, &box);
    if (box.yMax > 0) cap = static_cast<double>(box.yMax);
  }
  f->unitsPerCap = cap;
  f->lines.top = face->ascender / cap;
  f->lines.bottom = face->descender / cap;
  faces_[i] = std::move(f);
  return faces_[i].get();
}

int FontLibrary::resolve(int font) {
  if (font >= 1 && font <= 3 && face(font)) return font;
  return face(1) ? 1 : 0;
}

FontLines FontLibrary::lines(int font) {
  const int r = resolve(font);
  if (r == 0) return FontLines{1.1, 1.0, 0.5, -0.2};  // vtkVectorText: y from −0.09 to 1.05
  return faces_[static_cast<std::size_t>(r)]->lines;
}

double FontLibrary::kerning(int font, char32_t left, char32_t right) {
  const int r = resolve(font);
  if (r == 0) return 0.0;
  const Face& f = *faces_[static_cast<std::size_t>(r)];
  if (!FT_HAS_KERNING(f.face)) return 0.0;
  FT_Vector k{0, 0};
  if (FT_Get_Kerning(f.face, FT_Get_Char_Index(f.face, left), FT_Get_Char_Index(f.face, right), FT_KERNING_UNSCALED,
                     &k) != 0)
    return 0.0;
  return static_cast<double>(k.x) / f.unitsPerCap;
}

const FontGlyph& FontLibrary::glyph(int font, char32_t codePoint) {
  const int r = resolve(font);
  if (r == 0) return strokeGlyph(codePoint);
  const std::uint64_t key = (static_cast<std::uint64_t>(r) << 32) | codePoint;
  if (const auto it = glyphs_.find(key); it != glyphs_.end()) return it->second;
  Face& f = *faces_[static_cast<std::size_t>(r)];
  // Glyph index 0 is the font's .notdef: what a character the font lacks draws.
  const FT_UInt index = FT_Get_Char_Index(f.face, codePoint);
  FontGlyph g;
  if (FT_Load_Glyph(f.face, index, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) == 0 &&
      f.face->glyph->format == FT_GLYPH_FORMAT_OUTLINE) {
    Flattener flat;
    flat.tolerance = f.face->units_per_EM / 2000.0;  // 0.05 px on a 100 px em
    static const FT_Outline_Funcs funcs{
        &Flattener::moveTo, &Flattener::lineTo, &Flattener::conicTo, &Flattener::cubicTo, 0, 0};
    FT_Outline_Decompose(&f.face->glyph->outline, &funcs, &flat);
    g = fill(std::move(flat.contours), 1.0 / f.unitsPerCap, static_cast<double>(f.face->glyph->advance.x));
  }
  return glyphs_.emplace(key, std::move(g)).first->second;
}

const FontGlyph& FontLibrary::strokeGlyph(char32_t codePoint) {
  const char c = codePoint < 0x80 ? static_cast<char>(codePoint) : '?';
  const std::uint64_t key = static_cast<unsigned char>(c);
  if (const auto it = glyphs_.find(key); it != glyphs_.end()) return it->second;
  FontGlyph g;
  g.advance = 0.6;
  if (c != ' ') {
    vtkNew<vtkVectorText> text;
    text->SetText(std::string(1, c).c_str());
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(text->GetOutputPort());
    triangles->Update();
    vtkPolyData* out = triangles->GetOutput();
    double xmax = 0.0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i) {
      double p[3];
      out->GetPoint(i, p);
      g.points.emplace_back(p[0], p[1]);
      xmax = std::max(xmax, p[0]);
    }
    const vtkIdType* ids = nullptr;
    vtkIdType count = 0;
    vtkCellArray* polys = out->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
      if (count == 3)
        for (int k = 0; k < 3; ++k) g.triangles.push_back(static_cast<std::int32_t>(ids[k]));
    if (!g.points.empty()) g.advance = xmax + 0.15;
  }
  return glyphs_.emplace(key, std::move(g)).first->second;
}

TextLayout layoutText(FontLibrary& fonts, int font, const std::u32string& chars, double expansion, double spacing,
                      TextPath path, TextAlignment alignment) {
  TextLayout t;
  t.path = path;
  t.lines = fonts.lines(font);
  const FontLines& lines = t.lines;
  t.placed.reserve(chars.size());
  const double step = lines.top - lines.bottom + spacing;  // baseline to baseline on UP and DOWN paths
  const auto n = static_cast<double>(chars.size());
  double pen = 0;
  for (std::size_t i = 0; i < chars.size(); ++i) {
    const FontGlyph& g = fonts.glyph(font, chars[i]);
    const double width = g.advance * expansion;
    switch (path) {
      case TextPath::Right:
        if (i > 0) pen += spacing + fonts.kerning(font, chars[i - 1], chars[i]) * expansion;
        t.placed.push_back({&g, pen, 0.0, chars[i]});
        pen += width;
        t.xmax = pen;
        break;
      case TextPath::Left:  // each character to the left of the one before it
        if (i > 0) pen -= spacing + fonts.kerning(font, chars[i], chars[i - 1]) * expansion;
        pen -= width;
        t.placed.push_back({&g, pen, 0.0, chars[i]});
        t.xmin = pen;
        break;
      case TextPath::Up:
      case TextPath::Down: {
        const double y = (path == TextPath::Up ? 1.0 : -1.0) * step * static_cast<double>(i);
        t.placed.push_back({&g, -width / 2, y, chars[i]});
        t.xmin = std::min(t.xmin, -width / 2);
        t.xmax = std::max(t.xmax, width / 2);
        break;
      }
    }
  }
  if (path == TextPath::Up) t.topBaseline = step * (n - 1);
  if (path == TextPath::Down) t.bottomBaseline = -step * (n - 1);
  t.advance = path == TextPath::Right || path == TextPath::Left ? t.xmax - t.xmin + spacing : step * n;

  HorizontalAlignment horizontal = alignment.horizontal;
  if (horizontal == HorizontalAlignment::Normal)
    horizontal = path == TextPath::Right  ? HorizontalAlignment::Left
                 : path == TextPath::Left ? HorizontalAlignment::Right
                                          : HorizontalAlignment::Centre;
  VerticalAlignment vertical = alignment.vertical;
  if (vertical == VerticalAlignment::Normal)
    vertical = path == TextPath::Down ? VerticalAlignment::Top : VerticalAlignment::Base;
  t.alignX = t.xmin;
  if (horizontal == HorizontalAlignment::Centre) t.alignX = (t.xmin + t.xmax) / 2;
  if (horizontal == HorizontalAlignment::Right) t.alignX = t.xmax;
  t.alignY = t.bottomBaseline;
  switch (vertical) {
    case VerticalAlignment::Top:
      t.alignY = t.topBaseline + lines.top;
      break;
    case VerticalAlignment::Cap:
      t.alignY = t.topBaseline + lines.cap;
      break;
    case VerticalAlignment::Half:
      t.alignY = (t.topBaseline + t.bottomBaseline) / 2 + lines.half;
      break;
    case VerticalAlignment::Bottom:
      t.alignY = t.bottomBaseline + lines.bottom;
      break;
    default:
      break;  // BASE
  }
  return t;
}

TextExtent TextLayout::extent(double height) const {
  TextExtent e;
  e.lower = Point2(xmin - alignX, bottomBaseline + lines.bottom - alignY) * height;
  e.upper = Point2(xmax - alignX, topBaseline + lines.top - alignY) * height;
  // The next string continues the path: its bodies start `spacing` after this one's, so its
  // text position (with the same alignment) is the path's length further on.
  const double d = advance * height;
  e.concatenationOffset = path == TextPath::Right  ? Vector2(d, 0)
                          : path == TextPath::Left ? Vector2(-d, 0)
                          : path == TextPath::Up   ? Vector2(0, d)
                                                   : Vector2(0, -d);
  return e;
}

}  // namespace phigs::vtk::detail
