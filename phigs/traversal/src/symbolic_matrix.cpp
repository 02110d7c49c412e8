#include <phigs/symbolic_matrix.hpp>

namespace phigs {

namespace {

/// `name` cut to about maxNameBytes: its start and end around "...", cut at UTF-8 boundaries.
std::string shortened(std::string name) {
  constexpr std::size_t keep = (SymbolicMatrix::maxNameBytes - 3) / 2;
  if (name.size() <= SymbolicMatrix::maxNameBytes) return name;
  auto isContinuation = [&name](std::size_t i) { return (static_cast<unsigned char>(name[i]) & 0xC0) == 0x80; };
  std::size_t head = keep, tail = name.size() - keep;
  while (head > 0 && isContinuation(head)) --head;
  while (tail < name.size() && isContinuation(tail)) ++tail;
  return name.substr(0, head) + "..." + name.substr(tail);
}

}  // namespace

SymbolicMatrix::SymbolicMatrix(std::string name) {
  if (!name.empty() && name != "I") {
    factors_.push_back(shortened(std::move(name)));
    count_ = 1;
  }
}

std::string SymbolicMatrix::toString() const {
  if (factors_.empty()) return "I";
  std::string out = factors_.front();
  for (std::size_t i = 1; i < factors_.size(); ++i) {
    if (isElided() && i == keptFactors) out += "*...(" + std::to_string(count_) + " factors)...";
    out += "*" + factors_[i];
  }
  return out;
}

SymbolicMatrix operator*(const SymbolicMatrix& a, const SymbolicMatrix& b) {
  SymbolicMatrix product;
  product.count_ = a.count_ + b.count_;
  if (product.count_ <= SymbolicMatrix::maxExactFactors) {
    // Both are exact (each has fewer factors than the product): concatenate.
    product.factors_.reserve(product.count_);
    product.factors_.insert(product.factors_.end(), a.factors_.begin(), a.factors_.end());
    product.factors_.insert(product.factors_.end(), b.factors_.begin(), b.factors_.end());
    return product;
  }
  // Elided: the first keptFactors of a·b come from a's front (then b's), the last from b's back
  // (then a's). A factor list is "front part" + "back part"; each operand's kept factors are
  // exact at its ends, whatever was dropped in its middle.
  constexpr std::size_t k = SymbolicMatrix::keptFactors;
  auto front = [](const SymbolicMatrix& m, std::size_t i) -> const std::string& { return m.factors_[i]; };
  auto back = [](const SymbolicMatrix& m, std::size_t i) -> const std::string& {
    return m.factors_[m.factors_.size() - 1 - i];  // i-th from the end
  };
  product.factors_.reserve(2 * k);
  for (std::size_t i = 0; i < k; ++i) product.factors_.push_back(i < a.count_ ? front(a, i) : front(b, i - a.count_));
  std::vector<std::string> tail;
  tail.reserve(k);
  for (std::size_t i = 0; i < k; ++i) tail.push_back(i < b.count_ ? back(b, i) : back(a, i - b.count_));
  product.factors_.insert(product.factors_.end(), tail.rbegin(), tail.rend());
  return product;
}

}  // namespace phigs
