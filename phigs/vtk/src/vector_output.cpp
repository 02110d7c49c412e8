// Vector output: the recorder that the scene builder fills, and the SVG (written here as XML)
// and PDF / EPS (through cairo) writers. See docs/vtk.md, "Vector output".
#include "font.hpp"

#include <phigs/number_text.hpp>
#include "scene_builder.hpp"
#include "vector_recorder.hpp"

#include <phigs/files/file_name.hpp>
#include <phigs/files/markup_text.hpp>
#include <phigs/files/output_file.hpp>

#include <cairo-ft.h>
#include <cairo-pdf.h>
#include <cairo-ps.h>
#include <cairo.h>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <sstream>

namespace phigs::vtk {

std::optional<VectorFormat> vectorFormatOf(const std::string& path) {
  const std::string extension = files::extensionOf(path);
  if (extension == ".svg") return VectorFormat::Svg;
  if (extension == ".pdf") return VectorFormat::Pdf;
  if (extension == ".eps") return VectorFormat::Eps;
  return std::nullopt;
}

std::string writeVector(VtkWorkstation& workstation, const std::string& path, VectorStats* stats) {
  return workstation.writeVector(path, stats);
}

namespace detail {

// ---- VectorRecorder

double VectorItem::depth() const {
  double sum = 0;
  std::size_t n = 0;
  for (const auto& path : paths)
    for (const DevicePoint& p : path) sum += p.z, ++n;
  for (const VectorGlyph& g : glyphs) sum += g.origin.z, ++n;
  return n ? sum / static_cast<double>(n) : 0.0;
}

VectorItem& VectorRecorder::item(VectorItem::Kind kind, std::int32_t record, int view, double width,
                                 const Colour& colour) {
  auto& items = networks_.back();
  if (!items.empty()) {
    VectorItem& last = items.back();
    if (last.kind == kind && kind != VectorItem::Kind::Area && last.record == record && last.view == view &&
        last.width == width && last.colour == colour)
      return last;
  }
  VectorItem& it = items.emplace_back();
  it.kind = kind;
  it.record = record;
  it.view = view;
  it.width = width;
  it.colour = colour;
  it.sequence = items.size() - 1;
  return it;
}

void VectorRecorder::beginArea(std::int32_t record, int view, const Colour& colour) {
  auto& items = networks_.back();
  VectorItem& it = items.emplace_back();
  it.kind = VectorItem::Kind::Area;
  it.record = record;
  it.view = view;
  it.colour = colour;
  it.sequence = items.size() - 1;
}

void VectorRecorder::areaContour(std::vector<DevicePoint> contour) {
  VectorItem& it = networks_.back().back();
  it.paths.push_back(std::move(contour));
  it.closed.push_back(true);
}

void VectorRecorder::glyph(std::int32_t record, int view, const Colour& colour, int font, const VectorGlyph& g) {
  VectorItem& it = item(VectorItem::Kind::Text, record, view, 1.0, colour);
  it.font = font;
  it.glyphs.push_back(g);
}

std::vector<const VectorItem*> VectorRecorder::ordered() const {
  std::vector<const VectorItem*> out;
  for (const auto& items : networks_) {
    std::vector<std::pair<double, const VectorItem*>> network;
    for (const VectorItem& it : items)
      if (!it.paths.empty() || !it.glyphs.empty()) network.emplace_back(it.depth(), &it);
    // Painter's algorithm: farther (smaller z) first; equal depths in the order drawn.
    std::stable_sort(network.begin(), network.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [depth, it] : network) out.push_back(it);
  }
  return out;
}

namespace {

// ---- What both writers share

/// Device (y up) to page (y down, 1 px = 1 unit).
struct Page {
  double width, height;
  double x(double dx) const { return dx; }
  double y(double dy) const { return height - dy; }
};

/// A view's clip rectangle on the page.
struct ClipRect {
  double x, y, w, h;
};

ClipRect clipRect(const Workstation& ws, int view, const Page& page) {
  const ClipBox box = clipBox(ws, view, static_cast<int>(page.width), static_cast<int>(page.height));
  return {box.min[0], page.height - box.max[1], box.max[0] - box.min[0], box.max[1] - box.min[1]};
}

std::string encodeUtf8(char32_t c) {
  // XML 1.0 forbids most C0 controls and U+FFFE/U+FFFF: drawn as U+FFFD (as the font draws them).
  if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0xFFFE || c == 0xFFFF || c > 0x10FFFF ||
      (c >= 0xD800 && c <= 0xDFFF))
    c = replacementCharacter;
  std::string s;
  if (c < 0x80) {
    s += static_cast<char>(c);
  } else if (c < 0x800) {
    s += static_cast<char>(0xC0 | (c >> 6));
    s += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    s += static_cast<char>(0xE0 | (c >> 12));
    s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    s += static_cast<char>(0xF0 | (c >> 18));
    s += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (c & 0x3F));
  }
  return s;
}

/// A run of glyphs drawn with one affine transformation: glyph frame (u right, v down, one unit
/// = one cap height) to page, as the SVG matrix(a b c d e f) / cairo_matrix_t.
struct TextRun {
  double matrix[6] = {1, 0, 0, 1, 0, 0};
  /// Cap heights per frame unit: the frame is scaled to about a page unit so that the font size
  /// is the size on the page (librsvg hints glyphs at the nominal font size: a 1.4 px font
  /// scaled up 80 times came out misshapen).
  double capsPerUnit = 1.0;
  std::vector<char32_t> codePoints;
  std::vector<std::string> characters;               // UTF-8 of each glyph (its cluster)
  std::vector<std::pair<double, double>> positions;  // glyph origins in the frame
};

/// Splits a text item into runs of glyphs that share their local affine transformation: one run
/// per string unless perspective gives each glyph its own.
std::vector<TextRun> textRuns(const VectorItem& item, const Page& page) {
  std::vector<TextRun> runs;
  const VectorGlyph* first = nullptr;
  const auto same = [](const VectorGlyph& a, const VectorGlyph& b) {
    const double scale = std::abs(a.base[0]) + std::abs(a.base[1]) + std::abs(a.up[0]) + std::abs(a.up[1]);
    const double tolerance = 1e-6 * scale;
    return std::abs(a.base[0] - b.base[0]) <= tolerance && std::abs(a.base[1] - b.base[1]) <= tolerance &&
           std::abs(a.up[0] - b.up[0]) <= tolerance && std::abs(a.up[1] - b.up[1]) <= tolerance;
  };
  for (const VectorGlyph& g : item.glyphs) {
    const double det = g.base[0] * g.up[1] - g.base[1] * g.up[0];
    if (!(std::abs(det) > 1e-12) || !std::isfinite(det)) continue;  // seen edge-on
    if (!first || !same(*first, g)) {
      first = &g;
      TextRun& r = runs.emplace_back();
      // page = P(o + base·u − up·v), P(x, y) = (x, H − y)
      const double k = std::sqrt(std::abs(det));  // about the cap height in pixels
      r.capsPerUnit = 1 / k;
      r.matrix[0] = g.base[0] / k;
      r.matrix[1] = -g.base[1] / k;
      r.matrix[2] = -g.up[0] / k;
      r.matrix[3] = g.up[1] / k;
      r.matrix[4] = page.x(g.origin.x);
      r.matrix[5] = page.y(g.origin.y);
    }
    const VectorGlyph& f = *first;
    const double fdet = f.base[0] * f.up[1] - f.base[1] * f.up[0];
    const double dx = g.origin.x - f.origin.x, dy = g.origin.y - f.origin.y;
    const double gx = (dx * f.up[1] - dy * f.up[0]) / fdet;
    const double gy = (f.base[0] * dy - f.base[1] * dx) / fdet;
    TextRun& r = runs.back();
    r.codePoints.push_back(g.codePoint);
    r.characters.push_back(encodeUtf8(g.codePoint));
    r.positions.emplace_back(gx / r.capsPerUnit, -gy / r.capsPerUnit);
  }
  return runs;
}

/// The process's FreeType library for the writers' faces (opened once, never closed: cairo may
/// keep font faces cached after the surfaces are gone).
FT_Library freetype() {
  static FT_Library library = [] {
    FT_Library l = nullptr;
    return FT_Init_FreeType(&l) == 0 ? l : nullptr;
  }();
  return library;
}

/// The TrueType face of a PHIGS font as the writers use it.
struct Face {
  FT_Face face = nullptr;
  double emPerCap = 1.0 / 0.7;  ///< the font size (em) of one cap height
  std::string family;
  cairo_font_face_t* cairo = nullptr;
};

const cairo_user_data_key_t faceKey{};

/// The faces of fonts 1 to 3, from the files the text module draws them from.
class Faces {
 public:
  ~Faces() {
    for (auto& [font, f] : faces_) {
      if (f.cairo)
        cairo_font_face_destroy(f.cairo);  // its destroy callback closes the FT face
      else if (f.face)
        FT_Done_Face(f.face);
    }
  }
  const Face* get(int font) {
    if (auto it = faces_.find(font); it != faces_.end()) return it->second.face ? &it->second : nullptr;
    Face& f = faces_[font];
    const std::string path = FontLibrary::defaultDirectory() + "/" + std::string(FontLibrary::fileName(font));
    if (!freetype() || FT_New_Face(freetype(), path.c_str(), 0, &f.face) != 0) {
      f.face = nullptr;
      return nullptr;
    }
    // The cap height as the text module measures it: the top of the capital H.
    double cap = 0.7 * f.face->units_per_EM;
    if (const FT_UInt h = FT_Get_Char_Index(f.face, 'H');
        h != 0 && FT_Load_Glyph(f.face, h, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) == 0) {
      FT_BBox box;
      FT_Outline_Get_CBox(&f.face->glyph->outline, &box);
      if (box.yMax > 0) cap = static_cast<double>(box.yMax);
    }
    f.emPerCap = f.face->units_per_EM / cap;
    f.family = f.face->family_name ? f.face->family_name : "DejaVu Sans";
    return &f;
  }
  /// The cairo face of a font (created on first use; owns the FreeType face from then on).
  cairo_font_face_t* cairo(int font) {
    Face& f = faces_.at(font);
    if (!f.cairo) {
      f.cairo = cairo_ft_font_face_create_for_ft_face(f.face, 0);
      cairo_font_face_set_user_data(f.cairo, &faceKey, f.face,
                                    [](void* face) { FT_Done_Face(static_cast<FT_Face>(face)); });
    }
    return f.cairo;
  }

 private:
  std::map<int, Face> faces_;
};

// ---- Depth clipping

/// The parts of an item inside the clip box's depth range [zmin, zmax] (x and y are clipped by
/// the clip rectangle when drawn): strokes cut where they leave it, polygons clipped by
/// Sutherland-Hodgman (a closed contour clipped by a plane keeps its winding numbers on the kept
/// side, so the even-odd region is the clipped one), a glyph kept when its centre is inside. In
/// device space after the divide, lines stay lines, so this is exact.
VectorItem clipDepth(const VectorItem& item, double zmin, double zmax) {
  VectorItem out = item;
  out.paths.clear();
  out.closed.clear();
  const auto distance = [&](const DevicePoint& p, int plane) { return plane == 0 ? p.z - zmin : zmax - p.z; };
  const auto between = [](const DevicePoint& a, const DevicePoint& b, double da, double db) {
    const double t = da / (da - db);
    return DevicePoint{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
  };
  if (item.kind == VectorItem::Kind::Text) {
    std::erase_if(out.glyphs,
                  [&](const VectorGlyph& g) { return distance(g.origin, 0) < 0 || distance(g.origin, 1) < 0; });
    return out;
  }
  for (std::size_t i = 0; i < item.paths.size(); ++i) {
    const auto& path = item.paths[i];
    const bool inside = std::all_of(path.begin(), path.end(),
                                    [&](const DevicePoint& p) { return distance(p, 0) >= 0 && distance(p, 1) >= 0; });
    if (inside) {
      out.paths.push_back(path);
      out.closed.push_back(item.closed[i]);
      continue;
    }
    if (item.kind == VectorItem::Kind::Stroke) {  // cut into the runs inside
      std::vector<DevicePoint> run;
      const std::size_t segments = item.closed[i] ? path.size() : path.size() - 1;
      const auto flush = [&] {
        if (run.size() >= 2) {
          out.paths.push_back(run);
          out.closed.push_back(false);
        }
        run.clear();
      };
      for (std::size_t k = 0; k < segments; ++k) {
        const DevicePoint& a = path[k];
        const DevicePoint& b = path[(k + 1) % path.size()];
        double t0 = 0, t1 = 1;
        for (int plane = 0; plane < 2; ++plane) {
          const double da = distance(a, plane), db = distance(b, plane);
          if (da < 0 && db < 0)
            t0 = 2;
          else if (da < 0)
            t0 = std::max(t0, da / (da - db));
          else if (db < 0)
            t1 = std::min(t1, da / (da - db));
        }
        if (t0 > t1) {
          flush();
          continue;
        }
        const auto point = [&](double t) {
          return DevicePoint{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
        };
        if (t0 > 0 || run.empty()) {
          flush();
          run.push_back(point(t0));
        }
        run.push_back(point(t1));
        if (t1 < 1) flush();
      }
      flush();
      continue;
    }
    std::vector<DevicePoint> polygon = path, next;
    for (int plane = 0; plane < 2 && !polygon.empty(); ++plane) {
      next.clear();
      for (std::size_t k = 0; k < polygon.size(); ++k) {
        const DevicePoint& a = polygon[k];
        const DevicePoint& b = polygon[(k + 1) % polygon.size()];
        const double da = distance(a, plane), db = distance(b, plane);
        if (da >= 0) next.push_back(a);
        if ((da >= 0) != (db >= 0)) next.push_back(between(a, b, da, db));
      }
      polygon.swap(next);
    }
    if (polygon.size() >= 3) {
      out.paths.push_back(std::move(polygon));
      out.closed.push_back(true);
    }
  }
  return out;
}

/// What is drawn, in order, clipped in depth.
std::vector<VectorItem> drawnItems(const VectorRecorder& recorder, const Workstation& ws, const Page& page) {
  std::map<int, ClipBox> boxes;
  std::vector<VectorItem> out;
  for (const VectorItem* it : recorder.ordered()) {
    auto box = boxes.find(it->view);
    if (box == boxes.end())
      box = boxes.emplace(it->view, clipBox(ws, it->view, static_cast<int>(page.width), static_cast<int>(page.height)))
                .first;
    VectorItem clipped = clipDepth(*it, box->second.min[2], box->second.max[2]);
    if (!clipped.paths.empty() || !clipped.glyphs.empty()) out.push_back(std::move(clipped));
  }
  return out;
}

std::vector<int> viewsOf(const std::vector<VectorItem>& items) {
  std::set<int> views;
  for (const VectorItem& it : items) views.insert(it.view);
  return {views.begin(), views.end()};
}

// ---- SVG

std::string number(double v) { return decimalText(std::isfinite(v) ? v : 0.0, 3); }

/// A matrix entry: nine significant digits.
std::string precise(double v) {
  if (!std::isfinite(v) || v == 0) return "0";
  return significantText(v, 9);
}

std::string hex(const Colour& c) {
  const auto byte = [](double v) { return static_cast<unsigned>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", byte(c.red), byte(c.green), byte(c.blue));
  return buffer;
}

std::string pathData(const VectorItem& item, const Page& page) {
  std::string d;
  for (std::size_t i = 0; i < item.paths.size(); ++i) {
    const auto& path = item.paths[i];
    for (std::size_t k = 0; k < path.size(); ++k) {
      d += k == 0 ? (d.empty() ? "M" : " M") : " L";
      d += number(page.x(path[k].x)) + " " + number(page.y(path[k].y));
    }
    if (item.closed[i]) d += " Z";
  }
  return d;
}

std::string svgDocument(const std::vector<VectorItem>& items, const Workstation& ws, const Page& page,
                        VectorStats& stats) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << number(page.width) << "\" height=\""
      << number(page.height) << "\" viewBox=\"0 0 " << number(page.width) << ' ' << number(page.height) << "\">\n";
  out << "<defs>\n";
  for (int view : viewsOf(items)) {
    const ClipRect r = clipRect(ws, view, page);
    out << "<clipPath id=\"view" << view << "\"><rect x=\"" << number(r.x) << "\" y=\"" << number(r.y) << "\" width=\""
        << number(r.w) << "\" height=\"" << number(r.h) << "\"/></clipPath>\n";
  }
  out << "</defs>\n";
  out << "<rect width=\"" << number(page.width) << "\" height=\"" << number(page.height) << "\" fill=\""
      << hex(ws.realizedColour(0)) << "\"/>\n";
  Faces faces;
  for (const VectorItem& item : items) {
    const VectorItem* it = &item;
    const std::string clip = " clip-path=\"url(#view" + std::to_string(it->view) + ")\"";
    switch (it->kind) {
      case VectorItem::Kind::Stroke:
        out << "<path d=\"" << pathData(*it, page) << "\" fill=\"none\" stroke=\"" << hex(it->colour)
            << "\" stroke-width=\"" << number(it->width)
            << "\" stroke-linecap=\"butt\" stroke-linejoin=\"miter\" stroke-miterlimit=\"4\"" << clip << "/>\n";
        ++stats.strokes;
        break;
      case VectorItem::Kind::Area:
      case VectorItem::Kind::Triangles:
        out << "<path d=\"" << pathData(*it, page) << "\" fill=\"" << hex(it->colour) << "\" fill-rule=\""
            << (it->kind == VectorItem::Kind::Area ? "evenodd" : "nonzero") << "\"" << clip << "/>\n";
        ++stats.areas;
        break;
      case VectorItem::Kind::Text: {
        const Face* face = faces.get(it->font);
        const double emPerCap = face ? face->emPerCap : 1.0 / 0.7;
        const std::string family = face ? face->family : "DejaVu Sans";
        for (const TextRun& run : textRuns(*it, page)) {
          const double em = emPerCap / run.capsPerUnit;
          // The clip path is in the user space of the element it is on: the group's, the page.
          out << "<g" << clip << "><text xml:space=\"preserve\" font-family=\"" << files::xmlText(family)
              << "\" font-size=\"" << number(em) << "\" fill=\"" << hex(it->colour) << "\" transform=\"matrix(";
          for (int k = 0; k < 6; ++k) out << (k ? " " : "") << precise(run.matrix[k]);
          out << ")\">";
          // Each character placed where the layout put it (kerning, spacing, expansion, paths
          // other than RIGHT), as a tspan: librsvg 2.54 ignores x/y lists after their first value.
          for (std::size_t k = 0; k < run.positions.size(); ++k)
            out << "<tspan x=\"" << number(run.positions[k].first) << "\" y=\"" << number(run.positions[k].second)
                << "\">" << files::xmlText(run.characters[k]) << "</tspan>";
          out << "</text></g>\n";
          ++stats.texts;
        }
        break;
      }
    }
  }
  out << "</svg>\n";
  return out.str();
}

// ---- PDF and EPS through cairo

cairo_status_t appendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void cairoPath(cairo_t* cr, const VectorItem& item, const Page& page) {
  for (std::size_t i = 0; i < item.paths.size(); ++i) {
    const auto& path = item.paths[i];
    for (std::size_t k = 0; k < path.size(); ++k)
      (k == 0 ? cairo_move_to : cairo_line_to)(cr, page.x(path[k].x), page.y(path[k].y));
    if (item.closed[i]) cairo_close_path(cr);
  }
}

std::string cairoDocument(const std::vector<VectorItem>& items, const Workstation& ws, const Page& page,
                          VectorFormat format, VectorStats& stats, std::string& error) {
  std::string bytes;
  Faces faces;  // outlives the surface: its fonts are embedded when the surface finishes
  cairo_surface_t* surface = format == VectorFormat::Pdf
                                 ? cairo_pdf_surface_create_for_stream(appendToString, &bytes, page.width, page.height)
                                 : cairo_ps_surface_create_for_stream(appendToString, &bytes, page.width, page.height);
  if (format == VectorFormat::Eps) cairo_ps_surface_set_eps(surface, 1);
  cairo_t* cr = cairo_create(surface);
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
  const auto source = [cr](const Colour& c) { cairo_set_source_rgb(cr, c.red, c.green, c.blue); };
  source(ws.realizedColour(0));
  cairo_rectangle(cr, 0, 0, page.width, page.height);
  cairo_fill(cr);
  std::map<int, ClipRect> clips;
  for (int view : viewsOf(items)) clips[view] = clipRect(ws, view, page);
  for (const VectorItem& item : items) {
    const VectorItem* it = &item;
    cairo_save(cr);
    const ClipRect& r = clips.at(it->view);
    cairo_rectangle(cr, r.x, r.y, r.w, r.h);
    cairo_clip(cr);
    source(it->colour);
    switch (it->kind) {
      case VectorItem::Kind::Stroke:
        cairoPath(cr, *it, page);
        cairo_set_line_width(cr, it->width);
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
        cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
        cairo_set_miter_limit(cr, 4);
        cairo_stroke(cr);
        ++stats.strokes;
        break;
      case VectorItem::Kind::Area:
      case VectorItem::Kind::Triangles:
        cairoPath(cr, *it, page);
        cairo_set_fill_rule(cr,
                            it->kind == VectorItem::Kind::Area ? CAIRO_FILL_RULE_EVEN_ODD : CAIRO_FILL_RULE_WINDING);
        cairo_fill(cr);
        ++stats.areas;
        break;
      case VectorItem::Kind::Text: {
        const Face* face = faces.get(it->font);
        if (!face) break;  // no font file: the builder drew the glyphs as triangles instead
        cairo_set_font_face(cr, faces.cairo(it->font));
        for (const TextRun& run : textRuns(*it, page)) {
          cairo_save(cr);
          const cairo_matrix_t m{run.matrix[0], run.matrix[1], run.matrix[2],
                                 run.matrix[3], run.matrix[4], run.matrix[5]};
          cairo_transform(cr, &m);
          cairo_set_font_size(cr, face->emPerCap / run.capsPerUnit);
          std::string utf8;
          std::vector<cairo_glyph_t> glyphs;
          std::vector<cairo_text_cluster_t> clusters;
          for (std::size_t k = 0; k < run.codePoints.size(); ++k) {
            utf8 += run.characters[k];
            glyphs.push_back(
                {FT_Get_Char_Index(face->face, run.codePoints[k]), run.positions[k].first, run.positions[k].second});
            clusters.push_back({static_cast<int>(run.characters[k].size()), 1});
          }
          cairo_show_text_glyphs(cr, utf8.data(), static_cast<int>(utf8.size()), glyphs.data(),
                                 static_cast<int>(glyphs.size()), clusters.data(), static_cast<int>(clusters.size()),
                                 cairo_text_cluster_flags_t{});
          cairo_restore(cr);
          ++stats.texts;
        }
        break;
      }
    }
    cairo_restore(cr);
  }
  const cairo_status_t drawn = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t finished = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (drawn != CAIRO_STATUS_SUCCESS || finished != CAIRO_STATUS_SUCCESS)
    error = std::string("cairo: ") + cairo_status_to_string(drawn != CAIRO_STATUS_SUCCESS ? drawn : finished);
  return bytes;
}

}  // namespace

std::string writeVectorFile(const VectorRecorder& recorder, const Workstation& ws, int width, int height,
                            VectorFormat format, const std::string& path, VectorStats* stats) {
  const Page page{static_cast<double>(width), static_cast<double>(height)};
  VectorStats counted;
  std::string error;
  const std::vector<VectorItem> items = drawnItems(recorder, ws, page);
  const std::string bytes = format == VectorFormat::Svg ? svgDocument(items, ws, page, counted)
                                                        : cairoDocument(items, ws, page, format, counted, error);
  if (!error.empty()) return "cannot write '" + path + "': " + error;
  counted.bytes = bytes.size();
  if (std::string e = files::writeFile(path, bytes); !e.empty()) return e;
  if (stats) *stats = counted;
  return {};
}

}  // namespace detail

}  // namespace phigs::vtk
