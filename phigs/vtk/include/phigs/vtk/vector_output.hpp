#pragma once
/// \file Vector output of a VTK workstation: SVG, PDF and EPS files of what it shows, made by
/// the same scene builder that makes the VTK scene (docs/vtk.md, "Vector output"). Polylines,
/// edges and markers are strokes, fill areas one even-odd path each, text is UTF-8 text in
/// DejaVu (embedded in PDF and EPS), clipped at each view's clip box, in painter's order.
#include <phigs/vtk/workstation.hpp>

#include <cstddef>
#include <optional>
#include <string>

namespace phigs::vtk {

/// The vector file formats.
enum class VectorFormat { Svg, Pdf, Eps };

/// The format a path's extension names (".svg", ".pdf", ".eps", any case); nullopt otherwise.
std::optional<VectorFormat> vectorFormatOf(const std::string& path);

/// What a vector file holds, counted as it is written.
struct VectorStats {
  std::size_t strokes = 0;  ///< stroked paths (polylines, edges, markers, boundaries)
  std::size_t areas = 0;    ///< filled paths (fill areas by the even-odd rule, dots, cells)
  std::size_t texts = 0;    ///< text runs (one per text primitive unless perspective splits it)
  std::size_t bytes = 0;    ///< file size
};

/// Writes what `workstation` shows (its posted networks, drawn as by UPDATE WORKSTATION, at the
/// display surface's size: 1 pixel = 1 pt) as a vector file in the format of `path`'s
/// extension. Returns an error message, empty on success; `stats`, if given, receives counts.
std::string writeVector(VtkWorkstation& workstation, const std::string& path, VectorStats* stats = nullptr);

}  // namespace phigs::vtk
