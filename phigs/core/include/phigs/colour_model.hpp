#pragma once
// The colour models of SET COLOUR MODEL: the model in which SET COLOUR REPRESENTATION gives and
// INQUIRE COLOUR REPRESENTATION takes a colour's three components. The table holds each entry
// as the sRGB colour it was given as (PEX does the same: an entry keeps its colour), so a
// change of model changes no colour in the picture, and the predefined colours stay what
// they are.

#include <string_view>

namespace phigs {

struct Colour;

/// The C binding's PMODEL_RGB, PMODEL_CIELUV, PMODEL_HSV and PMODEL_HLS.
/// - Rgb: (red, green, blue), sRGB-encoded, each in [0, 1];
/// - Cie: CIE 1976 (u', v') chromaticity and the luminance Y (Pcieluv's x, y, y_lum), each in
///   [0, 1]; shown through the sRGB primaries and D65 white (Y = 1 is the display's white);
/// - Hsv: (hue, saturation, value), hue a fraction of a turn from red (1/3 green, 2/3 blue);
/// - Hls: (hue, lightness, saturation), hue as for Hsv.
/// A Colour holds the components in that order in its red, green and blue members (as the C
/// binding's Pcolr_rep union holds them in one place).
enum class ColourModel : int { Rgb = 1, Cie = 2, Hsv = 3, Hls = 4 };

std::string_view toString(ColourModel model) noexcept;
/// Whether every component lies in the model's range ([0, 1] for each model here; error 118).
bool inRange(ColourModel model, const Colour& components) noexcept;
/// The sRGB colour the components name in `model`; CIE colours outside the sRGB gamut are
/// clipped to it component by component.
Colour toRgb(ColourModel model, const Colour& components) noexcept;
/// The components of an sRGB colour in `model` (the inverse of toRgb within the sRGB gamut;
/// a grey's hue is 0, and black's CIE chromaticity is D65 white's).
Colour fromRgb(ColourModel model, const Colour& rgb) noexcept;

}  // namespace phigs
