#pragma once
/// \file The single definition of how the modelling matrices of the traversal state list change
/// (ISO 9592, column vectors, C = G·L): SET LOCAL TRANSFORMATION's compose types and EXECUTE
/// STRUCTURE's G ← C, L ← I. Templates, so that the traverser (numeric matrices, held by
/// pointer) and the symbolic trace (products of names) follow the same rules.
#include <phigs/element.hpp>

namespace phigs {

/// The new local transformation after SET LOCAL TRANSFORMATION (T, type):
///  - REPLACE:         L ← T
///  - PRECONCATENATE:  L ← L·T   (T acts first, in the current modelling coordinates)
///  - POSTCONCATENATE: L ← T·L   (T acts after the current L)
/// `product(a, b)` gives a·b in the representation M (a value, or a pointer to where the
/// product was stored); REPLACE gives `t` itself. SPHIGS names the two concatenations the other
/// way round; we follow ISO PHIGS and the textbook.
template <class M, class Product>
M composeLocal(const M& local, const M& t, ComposeType type, Product&& product) {
  switch (type) {
    case ComposeType::Preconcatenate:
      return product(local, t);
    case ComposeType::Postconcatenate:
      return product(t, local);
    case ComposeType::Replace:
      break;
  }
  return t;
}

/// composeLocal for matrix values multiplied with `*`.
template <class M>
M composeLocalTransformation(const M& local, const M& t, ComposeType type) {
  return composeLocal(local, t, type, [](const M& a, const M& b) { return a * b; });
}

/// EXECUTE STRUCTURE: the child starts with G ← C and L ← I, so its composite is the parent's;
/// on return every entry is restored (the caller keeps the parent's values).
template <class M>
void enterStructure(M& local, M& global, const M& composite, const M& identity) {
  global = composite;
  local = identity;
}

}  // namespace phigs
