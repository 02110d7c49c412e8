#pragma once
/// \file Symbolic matrices: a product of named factors, printed the textbook's way
/// (`G41*L42*L41`), with identities dropped and the identity itself printed `I`.
///
/// A product stays bounded, because a trace row holds three of them and a structure of n
/// PRECONCATENATEs would otherwise make n rows of up to n factors (quadratic memory): up to
/// `maxExactFactors` factors are kept exactly; a longer product keeps its first and last
/// `keptFactors` and the count, and prints `A*B*...(10000 factors)...*Y*Z`. Factor names longer
/// than `maxNameBytes` keep their start and end around "...".
#include <cstddef>
#include <string>
#include <vector>

namespace phigs {

class SymbolicMatrix {
 public:
  /// Products of at most this many factors are exact.
  static constexpr std::size_t maxExactFactors = 16;
  /// A longer product keeps this many factors at each end.
  static constexpr std::size_t keptFactors = maxExactFactors / 2;
  /// Longer names are shortened (their first and last bytes are kept, UTF-8 intact).
  static constexpr std::size_t maxNameBytes = 64;

  /// The identity.
  SymbolicMatrix() = default;
  /// A named matrix; the name "I" (or an empty name) means the identity.
  explicit SymbolicMatrix(std::string name);

  bool isIdentity() const noexcept { return count_ == 0; }
  /// The number of factors of the product (also when it is elided).
  std::size_t factorCount() const noexcept { return count_; }
  /// True when the middle factors were dropped (more than maxExactFactors).
  bool isElided() const noexcept { return count_ > factors_.size(); }
  /// The factors kept: all of them, or the first and last keptFactors when elided.
  const std::vector<std::string>& factors() const noexcept { return factors_; }
  /// "I", the factors joined with '*', or the elided form.
  std::string toString() const;

  friend SymbolicMatrix operator*(const SymbolicMatrix& a, const SymbolicMatrix& b);
  bool operator==(const SymbolicMatrix&) const = default;

 private:
  std::vector<std::string> factors_;
  std::size_t count_ = 0;
};

}  // namespace phigs
