#pragma once
/// \file RGB images as the VTK workstation reads them back, and PNG files (for golden-image
/// tests and `phigs render`). No VTK types appear here.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace phigs::vtk {

/// An RGB image, rows bottom-up (pixel (0, 0) is the lower-left corner, as in DC).
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< width*height*3 bytes
  /// The colour at pixel (x, y), origin lower left.
  std::array<std::uint8_t, 3> at(int x, int y) const {
    const auto i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

/// Averages each `factor` x `factor` block of `image` into one pixel, in linear light (sRGB
/// decoded, averaged, encoded again), so a thin bright line keeps its brightness on screen.
/// The size is divided by `factor` (rounded down); factor 1 returns the image unchanged.
Image downsample(const Image& image, int factor);

/// Writes `image` as a PNG file (as phigs::files::writeFile writes: a regular file atomically);
/// returns an error message naming the OS's reason, empty on success.
std::string writePng(const Image& image, const std::string& path);
/// Reads an RGB(A) PNG (alpha dropped); throws std::runtime_error("cannot read PNG \"path\"").
Image readPng(const std::string& path);

/// How far two images are apart: pixels whose largest channel difference exceeds a
/// threshold, and the mean absolute channel difference.
struct ImageDifference {
  bool sameSize = false;
  std::size_t differingPixels = 0;
  double meanAbsoluteDifference = 0;
};
/// Compares two images; a pixel differs when a channel differs by more than `threshold`.
ImageDifference compare(const Image& a, const Image& b, int threshold = 16);

}  // namespace phigs::vtk
