#pragma once
/// \file How much work a traversal is, computed from the store without traversing: a network
/// of n structures, each executing the next twice, has 2^n instances.
#include <phigs/structure_store.hpp>

namespace phigs {

/// The size of a traversal from one root. Doubles, because the counts are exponential in the
/// number of structures: exact below 2^53, then rounded, and +inf beyond the double range.
struct TraversalSize {
  double structureInstances = 0;  ///< structures entered, the root included
  double elementVisits = 0;       ///< elements traversed over all instances
  double primitiveVisits = 0;     ///< output primitives among them (primitive instances drawn)
};

/// The size of a traversal of `root` (zeros if it does not exist). Cost: linear in the elements
/// of the network reachable from `root` (each structure is counted once, however often it is
/// executed); iterative, so a 100,000-deep chain does not touch the call stack.
TraversalSize traversalSize(const StructureStore& store, StructureId root);

}  // namespace phigs
