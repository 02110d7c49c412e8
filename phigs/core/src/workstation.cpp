#include <phigs/workstation.hpp>

#include <algorithm>

namespace phigs {

Workstation::Workstation(WorkstationId id, std::string type) : id_(id), type_(std::move(type)) {
  // ISO predefined entries: 0 background (black), 1 foreground (white); both always exist.
  colours_[0] = Colour{0, 0, 0};
  colours_[1] = Colour{1, 1, 1};
  views_[0] = ViewRepresentation3{};
}

Workstation::~Workstation() = default;

bool Workstation::isPosted(StructureId id) const noexcept {
  return std::any_of(posted_.begin(), posted_.end(),
                     [id](const PostedStructure& p) { return p.structure == id; });
}

Colour Workstation::realizedColour(int index) const {
  const auto it = colours_.find(index);
  return it != colours_.end() ? it->second : colours_.at(1);
}

const ViewRepresentation3& Workstation::view(int index) const {
  const auto it = views_.find(index);
  return it != views_.end() ? it->second : views_.at(0);
}

} // namespace phigs
