#include <phigs/colour_model.hpp>
#include <phigs/workstation.hpp>

#include <algorithm>
#include <cmath>

namespace phigs {

std::string_view toString(ColourModel model) noexcept {
  switch (model) {
    case ColourModel::Rgb:
      return "RGB";
    case ColourModel::Cie:
      return "CIELUV";
    case ColourModel::Hsv:
      return "HSV";
    case ColourModel::Hls:
      return "HLS";
  }
  return "RGB";
}

bool inRange(ColourModel, const Colour& c) noexcept {
  auto unit = [](double v) { return v >= 0.0 && v <= 1.0; };  // false for NaN
  return unit(c.red) && unit(c.green) && unit(c.blue);
}

namespace {

/// The RGB of hue h (a fraction of a turn) at full saturation, then mixed: the hexcone of
/// Smith's HSV, shared by HLS.
Colour fromHue(double h, double chroma, double lowest) noexcept {
  const double sector = std::fmod(h, 1.0) * 6.0;  // 0 ≤ sector < 6 (h = 1 is red again)
  const double x = chroma * (1.0 - std::fabs(std::fmod(sector, 2.0) - 1.0));
  Colour c;
  switch (static_cast<int>(sector)) {
    case 0:
      c = {chroma, x, 0};
      break;
    case 1:
      c = {x, chroma, 0};
      break;
    case 2:
      c = {0, chroma, x};
      break;
    case 3:
      c = {0, x, chroma};
      break;
    case 4:
      c = {x, 0, chroma};
      break;
    default:
      c = {chroma, 0, x};
      break;
  }
  return {c.red + lowest, c.green + lowest, c.blue + lowest};
}

double srgbFromLinear(double v) noexcept {
  v = std::clamp(v, 0.0, 1.0);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

Colour fromCieluv(double u, double v, double luminance) noexcept {
  // u'v' chromaticity to xy, then XYZ at luminance Y, then sRGB's linear primaries (D65).
  const double d = 6.0 * u - 16.0 * v + 12.0;
  if (!(v > 0.0) || !(d > 0.0) || !(luminance > 0.0)) return {};
  const double x = 9.0 * u / d, y = 4.0 * v / d;
  const double X = x * luminance / y, Z = (1.0 - x - y) * luminance / y;
  const double Y = luminance;
  return {srgbFromLinear(3.2404542 * X - 1.5371385 * Y - 0.4985314 * Z),
          srgbFromLinear(-0.9692660 * X + 1.8760108 * Y + 0.0415560 * Z),
          srgbFromLinear(0.0556434 * X - 0.2040259 * Y + 1.0572252 * Z)};
}

double linearFromSrgbClamped(double v) noexcept { return linearFromSrgb(std::clamp(v, 0.0, 1.0)); }

/// Hue as a fraction of a turn, of an RGB colour with the given largest component and chroma.
double hueOf(const Colour& c, double largest, double chroma) noexcept {
  if (!(chroma > 0.0)) return 0.0;
  double h;
  if (largest == c.red)
    h = std::fmod((c.green - c.blue) / chroma + 6.0, 6.0);
  else if (largest == c.green)
    h = (c.blue - c.red) / chroma + 2.0;
  else
    h = (c.red - c.green) / chroma + 4.0;
  return h / 6.0;
}

}  // namespace

Colour fromRgb(ColourModel model, const Colour& c) noexcept {
  const double largest = std::max({c.red, c.green, c.blue}), smallest = std::min({c.red, c.green, c.blue});
  const double chroma = largest - smallest;
  switch (model) {
    case ColourModel::Rgb:
      return c;
    case ColourModel::Hsv:
      return {hueOf(c, largest, chroma), largest > 0.0 ? chroma / largest : 0.0, largest};
    case ColourModel::Hls: {
      const double lightness = (largest + smallest) / 2.0;
      const double denominator = 1.0 - std::fabs(2.0 * lightness - 1.0);
      return {hueOf(c, largest, chroma), lightness, denominator > 0.0 ? chroma / denominator : 0.0};
    }
    case ColourModel::Cie: {
      const double r = linearFromSrgbClamped(c.red), g = linearFromSrgbClamped(c.green),
                   b = linearFromSrgbClamped(c.blue);
      const double X = 0.4124564 * r + 0.3575761 * g + 0.1804375 * b;
      const double Y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
      const double Z = 0.0193339 * r + 0.1191920 * g + 0.9503041 * b;
      const double d = X + 15.0 * Y + 3.0 * Z;
      if (!(d > 0.0)) return {0.1978330, 0.4683363, 0.0};   // black: D65 white's chromaticity
      return {4.0 * X / d, 9.0 * Y / d, std::min(Y, 1.0)};  // white's Y is 1 up to the matrix's rounding
    }
  }
  return c;
}

Colour toRgb(ColourModel model, const Colour& c) noexcept {
  switch (model) {
    case ColourModel::Rgb:
      return c;
    case ColourModel::Hsv: {
      const double chroma = c.blue * c.green;  // value · saturation
      return fromHue(c.red, chroma, c.blue - chroma);
    }
    case ColourModel::Hls: {
      const double lightness = c.green, saturation = c.blue;
      const double chroma = (1.0 - std::fabs(2.0 * lightness - 1.0)) * saturation;
      return fromHue(c.red, chroma, lightness - chroma / 2.0);
    }
    case ColourModel::Cie:
      return fromCieluv(c.red, c.green, c.blue);
  }
  return c;
}

}  // namespace phigs
