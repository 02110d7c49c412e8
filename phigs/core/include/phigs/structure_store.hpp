#pragma once
/// \file The central structure store (CSS): structures, their elements, and the EXECUTE
/// reference graph.
///
/// This layer keeps the invariants — every EXECUTE target exists, reference counts match the
/// elements, the network is acyclic when callers ask `wouldCreateCycle` first — but knows
/// nothing of the element pointer, edit mode or errors; `Phigs` adds those. Positions here are
/// 0-based vector indices; PHIGS element numbers (1-based) appear only in paths.
#include <phigs/element.hpp>

#include <compare>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace phigs {

/// One (structure, element number) pair of a structure path.
struct ElementReference {
  StructureId structure{};
  int element = 0;
  auto operator<=>(const ElementReference&) const = default;
};
/// A path through the network, always stored top (root) first.
using Path = std::vector<ElementReference>;

/// Which end of a path INQUIRE PATHS keeps when it truncates to a depth.
enum class PathOrder : int { TopFirst = 0, BottomFirst = 1 };

/// What traversal needs of one element, in 8 bytes. Traversal streams these instead of the
/// elements themselves (176 bytes each, mostly the inline matrix and name of transformation
/// elements), so a structure of 10^5 EXECUTEs costs 0.8 MB of memory traffic, not 17.6 MB.
struct TraversalStep {
  /// LocalTransformation and GlobalTransformation: `value` is the matrix slot; Execute: the
  /// structure identifier.
  using Kind = ElementKind;

  Kind kind = Kind::Passive;
  std::uint8_t composeType = 0;  ///< the ComposeType of a LocalTransformation (one byte)
  std::uint32_t value = 0;

  ComposeType compose() const noexcept { return static_cast<ComposeType>(composeType); }
  bool hasMatrix() const noexcept { return kind == Kind::LocalTransformation || kind == Kind::GlobalTransformation; }
  StructureId child() const noexcept { return static_cast<StructureId>(static_cast<std::int32_t>(value)); }
  bool operator==(const TraversalStep&) const = default;
};

/// A structure: its elements plus the bookkeeping of references in and out.
class Structure {
 public:
  const std::vector<Element>& elements() const noexcept { return elements_; }
  std::size_t size() const noexcept { return elements_.size(); }
  bool empty() const noexcept { return elements_.empty(); }

  /// One step per element (same positions as `elements()`), kept in step by every edit.
  const std::vector<TraversalStep>& steps() const noexcept { return steps_; }
  /// The matrices of the transformation elements in element order, 2D ones already expanded
  /// to 4×4: contiguous, so traversal reads them like an array.
  const std::vector<Matrix4>& stepMatrices() const noexcept { return matrices_; }
  /// True if the structure holds an EXECUTE STRUCTURE element. Traversal runs the others (the
  /// leaves of a network) without a frame of their own: nothing in them needs their cursor kept.
  bool executesStructures() const noexcept { return !children_.empty(); }

 private:
  friend class StructureStore;
  using Counts = std::unordered_map<StructureId, std::uint32_t>;
  /// Replaces steps [first, last) with the steps of elements_[first, first + added). Cost:
  /// proportional to the elements from `first` to the end, like the vector edit it mirrors.
  void spliceSteps(std::size_t first, std::size_t last, std::size_t added);
  void rebuildSteps();

  std::vector<Element> elements_;
  std::vector<TraversalStep> steps_;
  std::vector<Matrix4> matrices_;
  Counts children_;  ///< structures this one executes → number of EXECUTE elements
  Counts parents_;   ///< structures executing this one → number of EXECUTE elements
  /// The cycle check that last reached this structure (StructureStore::wouldCreateCycle marks
  /// instead of filling a set: a refused EXECUTE costs a walk, not a walk of allocations).
  mutable std::uint64_t cycleCheckMark_ = 0;
};

class StructureStore {
 public:
  StructureStore() = default;
  StructureStore(const StructureStore&) = delete;
  StructureStore& operator=(const StructureStore&) = delete;

  bool exists(StructureId id) const { return nodes_.contains(id); }
  /// The structure, or nullptr. The pointer stays valid until that structure is removed.
  const Structure* find(StructureId id) const;
  std::size_t structureCount() const noexcept { return nodes_.size(); }
  /// All structure identifiers in ascending order.
  std::vector<StructureId> identifiers() const;

  /// Creates an empty structure unless it exists.
  void create(StructureId id);
  /// Inserts before 0-based `position` (creating EXECUTE targets as PHIGS requires).
  void insert(StructureId id, std::size_t position, Element element);
  void insert(StructureId id, std::size_t position, std::vector<Element> elements);
  void replace(StructureId id, std::size_t position, Element element);
  /// Erases positions [first, last).
  void erase(StructureId id, std::size_t first, std::size_t last);
  /// Replaces the whole content.
  void assign(StructureId id, std::vector<Element> elements);
  /// Removes and returns the whole content (the structure keeps existing).
  std::vector<Element> take(StructureId id);
  /// Removes the structure itself. References *to* it must have been removed first.
  void remove(StructureId id);
  /// Removes every structure.
  void clear() { nodes_.clear(); }

  /// Deletes every EXECUTE element that refers to `child`. Returns, per parent, the 1-based
  /// element numbers that were removed, in ascending order.
  std::vector<std::pair<StructureId, std::vector<int>>> removeReferencesTo(StructureId child);
  /// Makes every EXECUTE element referring to `from` refer to `to` (created if needed).
  void redirectReferences(StructureId from, StructureId to);

  bool isReferenced(StructureId id) const;
  /// Distinct structures that execute `id`, ascending.
  std::vector<StructureId> parents(StructureId id) const;
  /// Distinct structures that `id` executes, ascending.
  std::vector<StructureId> children(StructureId id) const;
  /// `id` and every structure reachable from it, in depth-first discovery order.
  std::vector<StructureId> network(StructureId id) const;
  /// True if `parent` executing any of `children` would close a cycle (including a structure
  /// executing itself). Cost: bounded by the part of the network reachable from `children`.
  bool wouldCreateCycle(StructureId parent, const std::vector<StructureId>& children) const;

  /// INQUIRE PATHS TO ANCESTORS: root-to-`id` paths, ending in (id, 0). `depth` 0 = whole
  /// paths, else truncated to `depth` pairs at the end `order` names; duplicates removed.
  std::vector<Path> pathsToAncestors(StructureId id, PathOrder order, int depth) const;
  /// INQUIRE PATHS TO DESCENDANTS: `id`-to-leaf paths, ending in (leaf, 0).
  std::vector<Path> pathsToDescendants(StructureId id, PathOrder order, int depth) const;

  /// A path inquiry's answer, stopped after a number of paths.
  struct PathList {
    std::vector<Path> paths;
    bool complete = true;  ///< false: there are more than the `maxPaths` asked for
  };
  /// The path inquiries with a bound on the answer. A network of n structures that each execute
  /// the next twice has 2^n paths, while its paths truncated to a depth d are at most 2^d: the
  /// walk costs what the depth allows (it never goes deeper than d pairs from the end kept,
  /// and from the other end walks each structure's part of the network in full only once),
  /// and stops after `maxPaths` distinct paths. The paths and their order are those of the
  /// unbounded functions.
  PathList pathsToAncestors(StructureId id, PathOrder order, int depth, std::size_t maxPaths) const;
  PathList pathsToDescendants(StructureId id, PathOrder order, int depth, std::size_t maxPaths) const;

 private:
  Structure& node(StructureId id);
  void addReference(StructureId parent, StructureId child);
  void dropReference(StructureId parent, StructureId child);
  void referenceAll(StructureId parent, const Element& e);
  void unreferenceAll(StructureId parent, const Element& e);

  std::unordered_map<StructureId, Structure> nodes_;
  mutable std::uint64_t cycleChecks_ = 0;  ///< numbers the cycle checks (see Structure's mark)
};

}  // namespace phigs
