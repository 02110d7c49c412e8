#pragma once
/// \file The single definition of how SET LOCAL TRANSFORMATION composes (ISO 9592, column
/// vectors, C = G·L). A template so that numeric and symbolic matrices share it.
#include <phigs/element.hpp>

namespace phigs {

/// The new local transformation after SET LOCAL TRANSFORMATION (T, type):
///  - REPLACE:         L ← T
///  - PRECONCATENATE:  L ← L·T   (T acts first, in the current modelling coordinates)
///  - POSTCONCATENATE: L ← T·L   (T acts after the current L)
/// Note that SPHIGS names these the other way round; we follow ISO PHIGS and the textbook.
template <class M>
M composeLocalTransformation(const M& local, const M& t, ComposeType type) {
  switch (type) {
    case ComposeType::Preconcatenate: return local * t;
    case ComposeType::Postconcatenate: return t * local;
    case ComposeType::Replace: break;
  }
  return t;
}

} // namespace phigs
