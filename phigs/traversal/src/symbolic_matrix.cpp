#include <phigs/symbolic_matrix.hpp>

namespace phigs {

SymbolicMatrix::SymbolicMatrix(std::string name) {
  if (!name.empty() && name != "I") factors_.push_back(std::move(name));
}

std::string SymbolicMatrix::toString() const {
  if (factors_.empty()) return "I";
  std::string out = factors_.front();
  for (std::size_t i = 1; i < factors_.size(); ++i) out += "*" + factors_[i];
  return out;
}

SymbolicMatrix operator*(const SymbolicMatrix& a, const SymbolicMatrix& b) {
  SymbolicMatrix product = a;
  product.factors_.insert(product.factors_.end(), b.factors_.begin(), b.factors_.end());
  return product;
}

} // namespace phigs
