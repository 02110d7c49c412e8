#pragma once
/// \file The traversal state list (ISO 9592 §4): what a primitive binds when it is traversed.
#include <phigs/bundles.hpp>
#include <phigs/element.hpp>
#include <phigs/matrix.hpp>
#include <phigs/traversal_attributes.hpp>

#include <optional>

namespace phigs {

/// The whole traversal state list: the attributes plus L, G and C = G·L. The child of an
/// EXECUTE starts with G = C (the parent's composite) and L = I.
///
/// During a traversal the matrices are references into the traverser's matrix stack (so that
/// EXECUTE and return move three pointers instead of copying 768 bytes); a state handed to an
/// observer is valid for the duration of the call. Copying a state makes a self-contained
/// snapshot that owns its matrices.
class TraversalState : public TraversalAttributes {
 public:
  TraversalState() noexcept { pointAtOwn(); }
  TraversalState(const TraversalState& other) noexcept : TraversalAttributes(other) { snapshot(other); }
  TraversalState& operator=(const TraversalState& other) noexcept {
    if (this != &other) {
      TraversalAttributes::operator=(other);
      snapshot(other);
    }
    return *this;
  }

  const Matrix4& local() const noexcept { return *local_; }      ///< L
  const Matrix4& global() const noexcept { return *global_; }    ///< G
  const Matrix4& composite() const noexcept { return *composite_; }  ///< C = G·L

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
    return static_cast<const TraversalAttributes&>(*this) == other && local() == other.local() &&
           global() == other.global() && composite() == other.composite();
  }

 private:
  friend class Traverser;
  void pointAtOwn() noexcept {
    local_ = &own_[0];
    global_ = &own_[1];
    composite_ = &own_[2];
  }
  void snapshot(const TraversalState& other) noexcept {
    own_[0] = other.local();
    own_[1] = other.global();
    own_[2] = other.composite();
    pointAtOwn();
  }

  const Matrix4* local_;
  const Matrix4* global_;
  const Matrix4* composite_;
  Matrix4 own_[3] = {Matrix4(1.0), Matrix4(1.0), Matrix4(1.0)};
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

} // namespace phigs
