#pragma once
/// \file The traversal state list (ISO 9592 §4): what a primitive binds when it is traversed.
#include <phigs/bundles.hpp>
#include <phigs/element.hpp>
#include <phigs/matrix.hpp>
#include <phigs/traversal_attributes.hpp>

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>
#include <optional>

namespace phigs {

/// A transformation element that L or G is made of (TraversalState::modellingFactors).
struct ModellingFactor {
  StructureId structure{};
  int element = 0;                  ///< 1-based; 0: none
  const Element* source = nullptr;  ///< the SET LOCAL / GLOBAL TRANSFORMATION (3) element
};

/// What one level of the current path has made of L and G so far. G is `global` if the level
/// has traversed a SET GLOBAL TRANSFORMATION (the last one), else the composite its parent had
/// at the EXECUTE (the identity at the root); L is the identity composed, in order and with
/// their compose types, with the level's local factors (from its last REPLACE on).
struct ModellingLevel {
  std::uint64_t instance = 0;  ///< a number no other executed structure of the traversal has
  ModellingFactor global;      ///< `source` nullptr: G inherited
  std::size_t firstLocal = 0;  ///< where the level's local factors start in ModellingFactors::local
};

/// The factors of every level of the path, root first (kept by the traverser on request).
struct ModellingFactors {
  std::vector<ModellingLevel> levels;
  std::vector<ModellingFactor> local;  ///< every level's local factors, root's first
};

/// The whole traversal state list: the attributes plus L, G and C = G·L. The child of an
/// EXECUTE starts with G = C (the parent's composite) and L = I.
///
/// During a traversal the matrices are references into the traverser's matrix stack (so that
/// EXECUTE and return move three pointers instead of copying 768 bytes); a state handed to an
/// observer is valid for the duration of the call. Copying a state makes a self-contained
/// snapshot that owns its matrices and its modelling clipping volume.
class TraversalState : public TraversalAttributes {
 public:
  TraversalState() noexcept { pointAtOwn(); }
  TraversalState(const TraversalState& other) : TraversalAttributes(other) { snapshot(other); }
  TraversalState& operator=(const TraversalState& other) {
    if (this != &other) {
      TraversalAttributes::operator=(other);
      snapshot(other);
    }
    return *this;
  }

  const Matrix4& local() const noexcept { return *local_; }          ///< L
  const Matrix4& global() const noexcept { return *global_; }        ///< G
  const Matrix4& composite() const noexcept { return *composite_; }  ///< C = G·L
  /// The modelling clipping volume in world coordinates: the half-spaces it is the intersection
  /// of, each taken to WC by the C current when its element was traversed (empty: all of WC).
  /// Whether primitives are clipped by it is the modelling clipping indicator's business.
  std::span<const HalfSpace3> modellingClippingVolume() const noexcept {
    return {volumeArena_->data() + volume_.first, volume_.count};
  }
  /// The transformation elements L and G are made of, level by level; only for an observer
  /// that asked for them (TraversalEvents::ModellingFactors), else nullptr, and never in a copy.
  const ModellingFactors* modellingFactors() const noexcept { return factors_; }
  /// Sets the volume (kept in this state), as setTransformations does the matrices.
  void setModellingClippingVolume(std::span<const HalfSpace3> volume) {
    ownVolume_.assign(volume.begin(), volume.end());
    volumeArena_ = &ownVolume_;
    volume_ = {0, static_cast<std::uint32_t>(ownVolume_.size())};
  }

  /// Sets the three matrices (kept in this state): for states built outside a traversal, such
  /// as a reference model in a test.
  void setTransformations(const Matrix4& local, const Matrix4& global, const Matrix4& composite) noexcept {
    own_[0] = local;
    own_[1] = global;
    own_[2] = composite;
    pointAtOwn();
  }

  /// Compares values (attributes and matrices), never where the matrices are kept.
  bool operator==(const TraversalState& other) const noexcept {
    const auto volume = modellingClippingVolume(), otherVolume = other.modellingClippingVolume();
    return static_cast<const TraversalAttributes&>(*this) == other && local() == other.local() &&
           global() == other.global() && composite() == other.composite() &&
           std::equal(volume.begin(), volume.end(), otherVolume.begin(), otherVolume.end());
  }

 private:
  friend class Traverser;
  void pointAtOwn() noexcept {
    local_ = &own_[0];
    global_ = &own_[1];
    composite_ = &own_[2];
  }
  void snapshot(const TraversalState& other) {
    own_[0] = other.local();
    own_[1] = other.global();
    own_[2] = other.composite();
    pointAtOwn();
    setModellingClippingVolume(other.modellingClippingVolume());
    factors_ = nullptr;  // they are the traverser's, valid during a call only
  }
  /// Where the volume's half-spaces are in the arena (the traverser's, or ownVolume_).
  struct VolumeRange {
    std::uint32_t first = 0;
    std::uint32_t count = 0;
  };

  const Matrix4* local_;
  const Matrix4* global_;
  const Matrix4* composite_;
  Matrix4 own_[3] = {Matrix4(1.0), Matrix4(1.0), Matrix4(1.0)};
  const std::vector<HalfSpace3>* volumeArena_ = &ownVolume_;
  VolumeRange volume_;
  std::vector<HalfSpace3> ownVolume_;
  const ModellingFactors* factors_ = nullptr;
};

/// The state a primitive is drawn with: `s` itself when every aspect is INDIVIDUAL (no copy),
/// otherwise a copy in `storage` with the BUNDLED aspects taken from `tables`
/// (effectiveAttributes). How every drawing resolves bundles.
inline const TraversalState& drawnState(const TraversalState& s, const BundleTables& tables,
                                        std::optional<TraversalState>& storage) {
  if (!anyBundled(s)) return s;
  storage.emplace(s);
  static_cast<TraversalAttributes&>(*storage) = effectiveAttributes(s, tables);
  return *storage;
}

}  // namespace phigs
