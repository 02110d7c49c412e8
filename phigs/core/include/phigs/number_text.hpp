#pragma once
/// \file The one way phigs writes numbers as text (traces, archives, diagnostics, SVG, DOT):
/// std::to_chars, which is exact, locale-free and fast; each function says what it keeps.
#include <string>

namespace phigs {

/// `digits` significant digits, as printf's %.{digits}g: 0.333333, 1e+06, -0, inf, nan.
std::string significantText(double v, int digits = 6);
/// The shortest text that reads back as exactly `v` (0.1, 0.3333333333333333, 1e-300, -0).
std::string exactText(double v);
/// At most `decimals` decimals, trailing zeros and a trailing point dropped; -0 is "0"
/// (1.5, 2, 0.125 with 3 decimals).
std::string decimalText(double v, int decimals);

}  // namespace phigs
