#include <phigs/input.hpp>
#include <phigs/workstation.hpp>
#include <phigs/workstation_description.hpp>

#include <cmath>
#include <iterator>

namespace phigs {

Workstation::Workstation(WorkstationId id, std::string type) : id_(id), type_(std::move(type)) {
  // ISO requires 0 (background) and 1 (foreground) to exist; the rest is this
  // implementation's predefined table, so that a program's index 2 is red, not white.
  for (int i = 0; i < predefinedColourCount; ++i) colours_.emplace_hint(colours_.end(), i, predefinedColour(i));
  views_[0] = ViewRepresentation3{};
  patterns_[1] = predefinedPattern();
}

PatternRepresentation predefinedPattern() { return PatternRepresentation{2, 2, {1, 0, 0, 1}}; }

ViewRepresentation3 expand2D(const ViewRepresentation& view) noexcept {
  ViewRepresentation3 out;
  out.orientation = expand2D(view.orientation);
  out.mapping = expand2D(view.mapping);
  out.clipLimits = {view.clipLimits.xmin, view.clipLimits.xmax, view.clipLimits.ymin, view.clipLimits.ymax, 0.0, 1.0};
  out.xyClip = view.xyClip;
  out.backClip = out.frontClip = false;
  return out;
}

const PatternRepresentation& Workstation::realizedPattern(int index) const {
  const auto it = patterns_.find(index);
  return it != patterns_.end() ? it->second : patterns_.at(1);
}

Workstation::~Workstation() = default;

Colour predefinedColour(int index) noexcept {
  static constexpr Colour first[16] = {{0, 0, 0},       {1, 1, 1},          {1, 0, 0},     {0, 1, 0},
                                       {0, 0, 1},       {1, 1, 0},          {0, 1, 1},     {1, 0, 1},
                                       {0.5, 0.5, 0.5}, {0.75, 0.75, 0.75}, {0.5, 0, 0},   {0, 0.5, 0},
                                       {0, 0, 0.5},     {0.5, 0.5, 0},      {0, 0.5, 0.5}, {0.5, 0, 0.5}};
  if (index < 0 || index >= predefinedColourCount) return first[1];
  if (index < 16) return first[index];
  if (index < 232) {
    const int k = index - 16;
    return Colour{(k / 36) / 5.0, (k / 6 % 6) / 5.0, (k % 6) / 5.0};
  }
  const double grey = 0.04 + (index - 232) * (0.92 / 23);
  return Colour{grey, grey, grey};
}

double linearFromSrgb(double v) noexcept { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

double luminance(const Colour& c) noexcept {
  return 0.2126 * linearFromSrgb(c.red) + 0.7152 * linearFromSrgb(c.green) + 0.0722 * linearFromSrgb(c.blue);
}

double contrastRatio(const Colour& a, const Colour& b) noexcept {
  const double la = luminance(a) + 0.05, lb = luminance(b) + 0.05;
  return la > lb ? la / lb : lb / la;
}

namespace {
const std::shared_ptr<const WorkstationDescription>& coreDescription() {
  static const auto description = std::make_shared<const WorkstationDescription>();
  return description;
}
}  // namespace

const WorkstationDescription& Workstation::description() const noexcept {
  return description_ ? *description_ : *coreDescription();
}

std::array<int, 6> Workstation::inputDeviceCounts() const { return description().inputDevices; }

void Workstation::pictureUpToDate() noexcept {
  heldBackStructures_.clear();
  heldBackChange_ = false;
}

void Workstation::describe(std::shared_ptr<const WorkstationDescription> description) {
  description_ = std::move(description);
  const WorkstationDescription& d = *description_;
  colours_.clear();
  for (std::size_t i = 0; i < d.predefinedColours.size(); ++i)
    colours_.emplace_hint(colours_.end(), static_cast<int>(i), d.predefinedColours[i]);
  views_.clear();
  for (std::size_t i = 0; i < d.predefinedViews.size(); ++i) views_.emplace(static_cast<int>(i), d.predefinedViews[i]);
  patterns_.clear();
  for (std::size_t i = 0; i < d.predefinedPatterns.size(); ++i)
    patterns_.emplace(static_cast<int>(i) + 1, d.predefinedPatterns[i]);
  bundles_ = d.predefinedBundles;
  deferral_ = d.defaultDeferral;
  modification_ = d.defaultModification;
  colourModel_ = d.defaultColourModel;
}

std::vector<Colour> WorkstationDescription::predefinedColourTable() {
  std::vector<Colour> table;
  table.reserve(predefinedColourCount);
  for (int i = 0; i < predefinedColourCount; ++i) table.push_back(predefinedColour(i));
  return table;
}

void predefineBackground(WorkstationDescription& description, const Colour& background) {
  auto& table = description.predefinedColours;
  if (table.size() < 2) table.resize(2);
  table[0] = background;
  const Colour black{0, 0, 0}, white{1, 1, 1};
  table[1] = contrastRatio(background, black) >= contrastRatio(background, white) ? black : white;
}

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

const Colour& Workstation::realizedColour(int index) const {
  const auto it = colours_.find(index);
  return it != colours_.end() ? it->second : colours_.at(1);
}

const ViewRepresentation3& Workstation::view(int index) const {
  const auto it = views_.find(index);
  return it != views_.end() ? it->second : views_.at(0);
}

}  // namespace phigs
