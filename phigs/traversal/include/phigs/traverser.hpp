#pragma once
/// \file The traverser: the only code that walks structure networks and changes the traversal
/// state list. Observers are passive and are handed the already computed state.
#include <phigs/structure_store.hpp>
#include <phigs/traversal_state.hpp>
#include <phigs/workstation.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace phigs {

/// One level of the current path: the structure, the element being traversed in it, and the
/// pick identifier current at that element (what a pick path reports per level).
struct PathLevel {
  StructureId structure{};
  int element = 0;
  int pickIdentifier = 0;
  bool operator==(const PathLevel&) const = default;
};

/// Where the traverser is: the element just traversed, and the path from the posted root.
struct TraversalContext {
  StructureId structure{};
  int element = 0;  ///< 1-based element number in `structure`
  int depth = 0;    ///< 0 for the posted root
  std::span<const PathLevel> path;  ///< root first; the last level is `structure`
};

/// Receives each traversal step. For every element exactly one of `element`, `primitive` or
/// `execute` is called, after the element has taken effect on the state.
class TraversalObserver {
 public:
  virtual ~TraversalObserver() = default;
  /// Traversal of a posted structure begins; the state has its initial values.
  virtual void beginPosted(StructureId /*root*/, const TraversalState&) {}
  virtual void endPosted(StructureId /*root*/) {}
  /// A non-primitive element (transformation, attribute, label, ...) took effect.
  virtual void element(const TraversalContext&, const Element&, const TraversalState&) {}
  /// An output primitive, with the composite matrix and attributes it binds.
  virtual void primitive(const TraversalContext&, const Element&, const TraversalState&) {}
  /// EXECUTE STRUCTURE at `at`: `state` is the child's initial state (G = C, L = I).
  virtual void execute(const TraversalContext& /*at*/, StructureId /*child*/, const TraversalState&) {}
  /// Return from `child` to the EXECUTE element `at`; `state` is restored.
  virtual void returned(const TraversalContext& /*at*/, StructureId /*child*/, const TraversalState&) {}
};

/// Walks networks iteratively (an explicit stack: depth is limited by memory, not the call
/// stack). Saving the state list on EXECUTE costs what changes: the three matrices, plus one
/// undo record per attribute an element in the child actually sets.
class Traverser {
 public:
  explicit Traverser(const StructureStore& store) : store_(store) {}

  /// Traverses one posted structure from the initial state.
  void traverse(StructureId root, TraversalObserver& observer);
  /// Traverses every structure posted to `ws`, lowest priority first.
  void traversePosted(const Workstation& ws, TraversalObserver& observer);

 private:
  enum class Field : std::uint8_t;
  struct Undo {
    Field field;
    int integer;
    double first, second;
  };
  /// One executing structure. Frames are reused across EXECUTEs (never reallocated per call)
  /// and save only what the child can change: L and G always, C only once the child sets G
  /// (until then the parent's C is the child's G).
  struct Frame {
    const Element* begin;
    const Element* next;
    const Element* end;
    StructureId id;
    bool compositeSaved;
    std::size_t undoMark;
    Matrix4 savedLocal, savedGlobal, savedComposite;
  };
  /// Applies a non-EXECUTE element to the state; true if it is an output primitive.
  bool apply(const Element& e, Frame& frame);
  const Structure* findStructure(StructureId id);
  void log(Field f, int i, double a = 0, double b = 0);
  void undoTo(std::size_t mark);

  const StructureStore& store_;
  TraversalState state_;
  /// Direct-mapped cache of EXECUTE targets, valid for one traversal (the store cannot change
  /// during it): keeps the hash-map lookup out of the per-EXECUTE cost.
  struct CachedStructure {
    StructureId id;
    const Structure* structure;
  };
  static constexpr std::size_t cacheSize = 256;
  std::vector<CachedStructure> cache_;
  std::vector<Frame> frames_;  ///< grows to the deepest level reached; [0, depth] in use
  std::vector<PathLevel> levels_;
  std::vector<Undo> undo_;
  std::size_t depth_ = 0;  ///< index of the executing frame (0 = the posted root)
};

} // namespace phigs
