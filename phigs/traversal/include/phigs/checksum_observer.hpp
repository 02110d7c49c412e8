#pragma once
/// \file The benchmark observer of workloads T1 and T2 (docs/performance.md): what `phigs
/// bench` reports and what the benchmarks compare against their baseline.
#include <phigs/traverser.hpp>

namespace phigs {

/// What one traversal delivered to a ChecksumObserver.
struct TraversalChecksums {
  long long instances = 0;  ///< primitive instances reached
  double composite = 0;     ///< T1: Σ (C[0][3] + C[1][3] + C[2][3]) over primitive instances
  double points = 0;        ///< T2: Σ (x + y + z) of every primitive point in world coordinates
};

/// Passive, handed the composite by the traverser like any other observer. With
/// `transformPoints` it also maps every point of every primitive to world coordinates (TEXT has
/// a position, not points: it counts as an instance only).
class ChecksumObserver : public TraversalObserver {
 public:
  explicit ChecksumObserver(bool transformPoints) : transformPoints_(transformPoints) {}
  const TraversalChecksums& checksums() const noexcept { return sums_; }

  TraversalEvents wantedEvents() const override { return TraversalEvents::Primitives; }
  void primitive(const TraversalContext&, const Element& e, const TraversalState& state) override;

 private:
  /// T2's part, out of line: T1's call stays a leaf function that saves no registers.
  [[gnu::noinline]] void addWorldPoints(const Matrix4& c, const Element& e);
  bool transformPoints_;
  TraversalChecksums sums_;
};

}  // namespace phigs
