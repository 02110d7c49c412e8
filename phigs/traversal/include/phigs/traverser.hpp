#pragma once
/// \file The traverser: the only code that walks structure networks and changes the traversal
/// state list. Observers are passive and are handed the already computed state.
#include <phigs/structure_store.hpp>
#include <phigs/traversal_state.hpp>
#include <phigs/workstation.hpp>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <deque>
#include <span>
#include <vector>

namespace phigs {

/// One level of the current path: the structure, the element being traversed in it, and the
/// pick identifier current at that element, after it took effect (what a pick path reports).
struct PathLevel {
  StructureId structure{};
  int element = 0;
  int pickIdentifier = 0;
  bool operator==(const PathLevel&) const = default;
};

/// Where the traverser is: the element just traversed, and the path from the posted root.
struct TraversalContext {
  StructureId structure{};
  int element = 0;                  ///< 1-based element number in `structure`
  int depth = 0;                    ///< 0 for the posted root
  std::span<const PathLevel> path;  ///< root first; the last level is `structure`
};

/// The per-element observer calls. An observer names the ones it implements, so that the
/// others cost nothing: at 10^5 instances an empty virtual call per element is measurable.
enum class TraversalEvents : unsigned {
  None = 0,
  Elements = 1,    ///< TraversalObserver::element
  Primitives = 2,  ///< TraversalObserver::primitive
  Executes = 4,    ///< TraversalObserver::execute
  Returns = 8,     ///< TraversalObserver::returned
  All = 15,
  /// Not an event: the state carries its ModellingFactors (TraversalState::modellingFactors),
  /// kept only for an observer that asks (the symbolic trace), so that no other traversal pays.
  ModellingFactors = 16,
};
constexpr TraversalEvents operator|(TraversalEvents a, TraversalEvents b) noexcept {
  return static_cast<TraversalEvents>(static_cast<unsigned>(a) | static_cast<unsigned>(b));
}
constexpr bool has(TraversalEvents set, TraversalEvents e) noexcept {
  return (static_cast<unsigned>(set) & static_cast<unsigned>(e)) != 0;
}

/// Receives each traversal step. For every element exactly one of `element`, `primitive` or
/// `execute` is called (if the observer asked for it), after the element has taken effect on
/// the state. `beginPosted` and `endPosted` are always called.
class TraversalObserver {
 public:
  virtual ~TraversalObserver() = default;
  /// The calls this observer wants; asked once per traversal. Default: all of them.
  virtual TraversalEvents wantedEvents() const { return TraversalEvents::All; }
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

  /// True once the observer asked to stop: the traversal then ends after the current call
  /// (`endPosted` is still called) and traversePosted skips the remaining structures.
  bool stopped() const noexcept { return stopped_; }

 protected:
  /// Ends the traversal early: how an observer bounds its work on a network with more
  /// instances than it can hold (a chain of 50 structures each executing the next twice has
  /// 2^50 instances).
  void stopTraversal() noexcept { stopped_ = true; }
  void resumeTraversal() noexcept { stopped_ = false; }

 private:
  bool stopped_ = false;
};

/// Walks networks iteratively (an explicit stack: depth is limited by memory, not the call
/// stack). It reads each structure's 8-byte traversal steps and contiguous matrices, and keeps
/// L, G and C as pointers into a matrix stack: EXECUTE and return move pointers, a REPLACE
/// points at the element's matrix, and only a real product (G·L, L·T, T·L) writes a matrix.
/// Attributes are saved by an undo log, one record per attribute a child actually sets. A leaf
/// (a structure that executes nothing, where most instances of a network end) is run inside
/// its parent's EXECUTE without a frame of its own.
class Traverser {
 public:
  explicit Traverser(const StructureStore& store) : store_(store) {}

  /// Traverses one posted structure from the initial state.
  void traverse(StructureId root, TraversalObserver& observer);
  /// Traverses every structure posted to `ws`, lowest priority first.
  void traversePosted(const Workstation& ws, TraversalObserver& observer);

 private:
  /// The undo log: for each state entry a child's attribute changed, where it is and its old
  /// value (bytes, then a header), restored newest first when the child returns.
  class UndoLog {
   public:
    /// Records the value `entry` has now (a trivially copyable entry of the state list).
    template <class V>
    void save(V& entry) {
      static_assert(std::is_trivially_copyable_v<V>);
      push([](void* at, const std::byte* old) { std::memcpy(at, old, sizeof(V)); }, &entry, &entry, sizeof(V));
    }
    /// Records that `name` was added to or removed from `set`.
    void nameChanged(NameSet& set, NameSetChange change, int name) {
      push(change == NameSetChange::Add ? &eraseName : &insertName, &set, &name, sizeof name);
    }
    using Restore = void (*)(void* entry, const std::byte* old);
    /// Records `old` (trivially copyable), given back to `restore` with `entry` on undo.
    template <class V>
    void saveWith(Restore restore, void* entry, const V& old) {
      static_assert(std::is_trivially_copyable_v<V>);
      push(restore, entry, &old, sizeof(V));
    }
    std::size_t mark() const noexcept { return bytes_.size(); }
    /// Restores every entry recorded after `mark`, newest first.
    void undoTo(std::size_t mark) noexcept;
    void clear() noexcept { bytes_.clear(); }

   private:
    struct Header {
      Restore restore;
      void* entry;
      std::size_t size;  ///< bytes of the old value before the header, a multiple of 8
    };
    static void eraseName(void* set, const std::byte* old);
    static void insertName(void* set, const std::byte* old);
    void push(Restore restore, void* entry, const void* old, std::size_t size);
    std::vector<std::byte> bytes_;
  };
  /// What applyAttribute logs to: nothing at the root (nothing is restored after the posted
  /// structure), the undo log below it.
  struct UndoTarget {
    UndoLog& log;
    NameSet& names;
    bool recording;
    template <class V>
    void save(V& entry) {
      if (recording) log.save(entry);
    }
    void nameChanged(NameSetChange change, int name) {
      if (recording) log.nameChanged(names, change, name);
    }
  };
  /// One executing structure. Frames are reused across EXECUTEs and never move (they live in a
  /// deque), so a child's G can point at its parent's C.
  struct Frame {
    const TraversalStep* begin;
    const TraversalStep* next;
    const TraversalStep* end;
    const Element* elements;
    const Matrix4* matrices;
    StructureId id;
    std::size_t undoMark;
    const Matrix4 *savedLocal, *savedGlobal, *savedComposite;  ///< the parent's, for return
    TraversalState::VolumeRange inheritedVolume;               ///< for RESTORE MODELLING CLIPPING VOLUME
    // Cache-line aligned: a 32-byte column that straddles two lines defeats store-to-load
    // forwarding, and the next level reads C right after it is written.
    alignas(64) Matrix4 local;      ///< storage for L when it is a product
    alignas(64) Matrix4 composite;  ///< storage for C when it is a product
  };
  /// traverse() from beginPosted to the end or the stop (endPosted is the caller's, so that
  /// stopping anywhere is a return); `Factors`: keep ModellingFactors (a separate
  /// instantiation, so that the loop without them is the same as if they did not exist).
  template <bool Factors>
  void walk(StructureId root, const Structure& rootStructure, TraversalObserver& observer, TraversalEvents wanted);
  /// Applies an attribute element to the state (as its description says).
  void applyAttribute(const Element& e);
  void undoTo(std::size_t mark) noexcept { undo_.undoTo(mark); }
  /// Applies SET / RESTORE MODELLING CLIPPING VOLUME (3) with the composite C and the volume
  /// the executing structure inherited; `record`: log the old volume for the return.
  void applyModellingClipping(const Element& e, const Matrix4& composite, TraversalState::VolumeRange inherited,
                              bool record);
  /// The undo of a volume change: the old range and the arena's size before the change (what
  /// the child added to the arena is dropped with it).
  struct SavedVolume {
    TraversalState::VolumeRange range;
    std::size_t arenaSize;
  };
  static void restoreVolume(void* traverser, const std::byte* old) noexcept;

  const StructureStore& store_;
  TraversalState state_;
  /// Direct-mapped cache of EXECUTE targets with what entering them needs, valid for one
  /// traversal (the store cannot change during it): keeps the hash-map lookup and the
  /// structure's own fields out of the per-EXECUTE cost.
  struct Entry {
    StructureId id{};
    const Structure* structure = nullptr;  ///< nullptr: empty slot
    const TraversalStep* begin = nullptr;
    const TraversalStep* end = nullptr;
    const Element* elements = nullptr;
    const Matrix4* matrices = nullptr;
    bool executes = false;  ///< false: a leaf, traversed without a frame of its own
  };
  static constexpr std::size_t cacheSize = 256;
  static Entry entryOf(StructureId id, const Structure& s) noexcept;
  /// The entry of structure `id`, or nullptr if it does not exist.
  const Entry* findStructure(StructureId id);
  std::vector<Entry> cache_;
  std::deque<Frame> frames_;           ///< grows to the deepest level reached; [0, depth] in use
  std::vector<Frame*> framePointers_;  ///< frames_ by depth, without deque indexing
  std::vector<PathLevel> levels_;
  UndoLog undo_;
  /// The WC half-spaces of the volumes set in this traversal (TraversalState::volume_ ranges),
  /// used as a stack: a child's volumes are dropped when it returns.
  std::vector<HalfSpace3> volumes_;
  std::size_t depth_ = 0;  ///< the executing frame's depth, set before an attribute is applied
  /// The state's modelling factors, when the observer asked for them: a level is pushed at each
  /// EXECUTE and popped at its return, so they are the one copy of EXECUTE's save and restore
  /// an observer can read.
  ModellingFactors factors_;
};

}  // namespace phigs
