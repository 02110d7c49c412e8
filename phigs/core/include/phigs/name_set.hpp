#pragma once
/// \file Name sets (ADD NAMES TO SET) and the workstation filters that test them.
#include <bitset>
#include <vector>

namespace phigs {

/// A set of names 0..capacity-1; names outside that range are ignored, as PHIGS permits.
class NameSet {
 public:
  static constexpr int capacity = 1024;
  static bool inRange(int name) noexcept { return name >= 0 && name < capacity; }
  bool contains(int name) const noexcept { return inRange(name) && bits_.test(static_cast<std::size_t>(name)); }
  /// Adds a name; returns true if it was absent.
  bool insert(int name) noexcept {
    if (!inRange(name) || contains(name)) return false;
    bits_.set(static_cast<std::size_t>(name));
    return true;
  }
  /// Removes a name; returns true if it was present.
  bool erase(int name) noexcept {
    if (!contains(name)) return false;
    bits_.reset(static_cast<std::size_t>(name));
    return true;
  }
  bool intersects(const NameSet& other) const noexcept { return (bits_ & other.bits_).any(); }
  bool empty() const noexcept { return bits_.none(); }
  std::vector<int> names() const {
    std::vector<int> out;
    for (int i = 0; i < capacity; ++i)
      if (bits_.test(static_cast<std::size_t>(i))) out.push_back(i);
    return out;
  }
  static NameSet of(const std::vector<int>& names) {
    NameSet s;
    for (int n : names) s.insert(n);
    return s;
  }
  bool operator==(const NameSet&) const = default;

 private:
  std::bitset<capacity> bits_;
};

/// An invisibility, highlighting or pick filter. A primitive is *eligible* when its name set
/// meets the inclusion set and misses the exclusion set (so an empty inclusion set selects
/// nothing, which is why, per ISO, nothing is pickable until a pick filter is set).
struct Filter {
  NameSet inclusion;
  NameSet exclusion;
  bool eligible(const NameSet& names) const noexcept {
    return names.intersects(inclusion) && !names.intersects(exclusion);
  }
  bool operator==(const Filter&) const = default;
};

}  // namespace phigs
