#pragma once
/// \file Symbolic matrices: a product of named factors, printed the textbook's way
/// (`G41*L42*L41`), with identities dropped and the identity itself printed `I`.
#include <string>
#include <vector>

namespace phigs {

class SymbolicMatrix {
 public:
  /// The identity.
  SymbolicMatrix() = default;
  /// A named matrix; the name "I" (or an empty name) means the identity.
  explicit SymbolicMatrix(std::string name);

  bool isIdentity() const noexcept { return factors_.empty(); }
  const std::vector<std::string>& factors() const noexcept { return factors_; }
  /// "I" or the factors joined with '*'.
  std::string toString() const;

  friend SymbolicMatrix operator*(const SymbolicMatrix& a, const SymbolicMatrix& b);
  bool operator==(const SymbolicMatrix&) const = default;

 private:
  std::vector<std::string> factors_;
};

} // namespace phigs
