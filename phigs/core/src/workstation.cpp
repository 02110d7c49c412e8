#include <phigs/workstation.hpp>

#include <iterator>

namespace phigs {

Workstation::Workstation(WorkstationId id, std::string type) : id_(id), type_(std::move(type)) {
  // ISO predefined entries: 0 background (black), 1 foreground (white); both always exist.
  colours_[0] = Colour{0, 0, 0};
  colours_[1] = Colour{1, 1, 1};
  views_[0] = ViewRepresentation3{};
}

Workstation::~Workstation() = default;

const PostedStructure* PostingList::find(StructureId id) const noexcept {
  const auto it = index_.find(id);
  return it != index_.end() ? &*it->second : nullptr;
}

void PostingList::post(StructureId id, double priority) {
  unpost(id);
  // The newest sequence is the largest, so the new entry goes last among equal priorities.
  index_.emplace(id, ordered_.insert(PostedStructure{id, priority, nextSequence_++}).first);
}

bool PostingList::unpost(StructureId id) {
  const auto it = index_.find(id);
  if (it == index_.end()) return false;
  ordered_.erase(it->second);
  index_.erase(it);
  return true;
}

bool PostingList::clear() {
  if (ordered_.empty()) return false;
  ordered_.clear();
  index_.clear();
  return true;
}

bool PostingList::rename(StructureId from, StructureId to) {
  const auto it = index_.find(from);
  if (it == index_.end()) return false;
  // The order key (priority, sequence) stays, so the node goes back where it was.
  const auto next = std::next(it->second);
  auto node = ordered_.extract(it->second);
  node.value().structure = to;
  const auto at = ordered_.insert(next, std::move(node));
  index_.erase(it);
  index_.emplace(to, at);
  return true;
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
