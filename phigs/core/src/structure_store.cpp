#include <phigs/structure_store.hpp>

#include <algorithm>
#include <cassert>
#include <set>
#include <type_traits>
#include <unordered_set>

namespace phigs {

namespace {

/// The step of one element, from its kind; `matrix` receives its 4×4 matrix when the step has one.
TraversalStep stepOf(const Element& element, Matrix4& matrix) {
  return std::visit(
      [&](const auto& e) -> TraversalStep {
        using T = std::decay_t<decltype(e)>;
        if constexpr (T::kind == ElementKind::LocalTransformation || T::kind == ElementKind::GlobalTransformation) {
          if constexpr (std::is_same_v<std::remove_cvref_t<decltype(e.matrix)>, Matrix3>)
            matrix = expand2D(e.matrix);
          else
            matrix = e.matrix;
          std::uint8_t compose = 0;
          if constexpr (T::kind == ElementKind::LocalTransformation) compose = static_cast<std::uint8_t>(e.compose);
          return {T::kind, compose, 0};
        } else if constexpr (T::kind == ElementKind::Execute) {
          return {T::kind, 0, static_cast<std::uint32_t>(toInt(e.structure))};
        } else {
          return {T::kind, 0, 0};
        }
      },
      element);
}

}  // namespace

void Structure::spliceSteps(std::size_t first, std::size_t last, std::size_t added) {
  // The first matrix slot at or after `first` (the slots before it are untouched).
  std::size_t slot = matrices_.size();
  std::size_t removedMatrices = 0;
  bool found = false;
  for (std::size_t i = first; i < steps_.size() && (i < last || !found); ++i)
    if (steps_[i].hasMatrix()) {
      if (!found) slot = steps_[i].value;
      found = true;
      if (i < last) ++removedMatrices;
    }
  std::vector<TraversalStep> steps;
  std::vector<Matrix4> matrices;
  steps.reserve(added);
  for (std::size_t i = 0; i < added; ++i) {
    Matrix4 m;
    TraversalStep step = stepOf(elements_[first + i], m);
    if (step.hasMatrix()) {
      step.value = static_cast<std::uint32_t>(slot + matrices.size());
      matrices.push_back(m);
    }
    steps.push_back(step);
  }
  // Same shape (the common REPLACE of one transformation by another): overwrite in place.
  const auto begin = static_cast<std::ptrdiff_t>(first);
  if (last - first == added && removedMatrices == matrices.size()) {
    std::copy(steps.begin(), steps.end(), steps_.begin() + begin);
    std::copy(matrices.begin(), matrices.end(), matrices_.begin() + static_cast<std::ptrdiff_t>(slot));
    return;
  }
  const auto slotBegin = matrices_.begin() + static_cast<std::ptrdiff_t>(slot);
  matrices_.erase(slotBegin, slotBegin + static_cast<std::ptrdiff_t>(removedMatrices));
  matrices_.insert(matrices_.begin() + static_cast<std::ptrdiff_t>(slot), matrices.begin(), matrices.end());
  steps_.erase(steps_.begin() + begin, steps_.begin() + static_cast<std::ptrdiff_t>(last));
  steps_.insert(steps_.begin() + begin, steps.begin(), steps.end());
  const std::uint32_t shift = static_cast<std::uint32_t>(matrices.size() - removedMatrices);
  if (shift != 0)  // unsigned wrap-around adds a negative shift correctly
    for (std::size_t i = first + added; i < steps_.size(); ++i)
      if (steps_[i].hasMatrix()) steps_[i].value += shift;
}

void Structure::rebuildSteps() {
  steps_.clear();
  matrices_.clear();
  spliceSteps(0, 0, elements_.size());
}

const Structure* StructureStore::find(StructureId id) const {
  const auto it = nodes_.find(id);
  return it == nodes_.end() ? nullptr : &it->second;
}

std::vector<StructureId> StructureStore::identifiers() const {
  std::vector<StructureId> ids;
  ids.reserve(nodes_.size());
  for (const auto& [id, node] : nodes_) ids.push_back(id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

Structure& StructureStore::node(StructureId id) { return nodes_[id]; }

void StructureStore::create(StructureId id) { nodes_.try_emplace(id); }

void StructureStore::addReference(StructureId parent, StructureId child) {
  node(child);  // EXECUTE of a missing structure creates it empty
  ++nodes_[parent].children_[child];
  ++nodes_[child].parents_[parent];
}

void StructureStore::dropReference(StructureId parent, StructureId child) {
  auto decrement = [](Structure::Counts& counts, StructureId key) {
    const auto it = counts.find(key);
    assert(it != counts.end());
    if (--it->second == 0) counts.erase(it);
  };
  decrement(nodes_.at(parent).children_, child);
  decrement(nodes_.at(child).parents_, parent);
}

void StructureStore::referenceAll(StructureId parent, const Element& e) {
  if (const StructureId* child = executedStructure(e)) addReference(parent, *child);
}

void StructureStore::unreferenceAll(StructureId parent, const Element& e) {
  if (const StructureId* child = executedStructure(e)) dropReference(parent, *child);
}

void StructureStore::insert(StructureId id, std::size_t position, Element element) {
  node(id);
  referenceAll(id, element);
  Structure& s = nodes_.at(id);
  s.elements_.insert(s.elements_.begin() + static_cast<std::ptrdiff_t>(position), std::move(element));
  s.spliceSteps(position, position, 1);
}

void StructureStore::insert(StructureId id, std::size_t position, std::vector<Element> added) {
  node(id);
  for (const Element& e : added) referenceAll(id, e);
  Structure& s = nodes_.at(id);
  s.elements_.insert(s.elements_.begin() + static_cast<std::ptrdiff_t>(position),
                     std::make_move_iterator(added.begin()), std::make_move_iterator(added.end()));
  s.spliceSteps(position, position, added.size());
}

void StructureStore::replace(StructureId id, std::size_t position, Element element) {
  Structure& s = nodes_.at(id);
  referenceAll(id, element);  // first: the new target may equal the old one
  unreferenceAll(id, s.elements_[position]);
  s.elements_[position] = std::move(element);
  s.spliceSteps(position, position + 1, 1);
}

void StructureStore::erase(StructureId id, std::size_t first, std::size_t last) {
  Structure& s = nodes_.at(id);
  for (std::size_t i = first; i < last; ++i) unreferenceAll(id, s.elements_[i]);
  s.elements_.erase(s.elements_.begin() + static_cast<std::ptrdiff_t>(first),
                    s.elements_.begin() + static_cast<std::ptrdiff_t>(last));
  s.spliceSteps(first, last, 0);
}

void StructureStore::assign(StructureId id, std::vector<Element> elements) {
  node(id);
  for (const Element& e : elements) referenceAll(id, e);
  Structure& s = nodes_.at(id);
  for (const Element& e : s.elements_) unreferenceAll(id, e);
  s.elements_ = std::move(elements);
  s.rebuildSteps();
}

std::vector<Element> StructureStore::take(StructureId id) {
  Structure& s = nodes_.at(id);
  for (const Element& e : s.elements_) unreferenceAll(id, e);
  std::vector<Element> out = std::move(s.elements_);
  s.elements_.clear();
  s.rebuildSteps();
  return out;
}

void StructureStore::remove(StructureId id) {
  const auto it = nodes_.find(id);
  if (it == nodes_.end()) return;
  assert(it->second.parents_.empty());
  for (const auto& [child, count] : it->second.children_)
    if (child != id) nodes_.at(child).parents_.erase(id);
  nodes_.erase(it);
}

std::vector<std::pair<StructureId, std::vector<int>>> StructureStore::removeReferencesTo(StructureId child) {
  std::vector<std::pair<StructureId, std::vector<int>>> removed;
  const auto it = nodes_.find(child);
  if (it == nodes_.end()) return removed;
  std::vector<StructureId> parentIds;
  for (const auto& [parent, count] : it->second.parents_) parentIds.push_back(parent);
  std::sort(parentIds.begin(), parentIds.end());
  for (StructureId parent : parentIds) {
    auto& elements = nodes_.at(parent).elements_;
    std::vector<int> numbers;
    // One stable compaction pass: linear in the parent's size, whatever the number of hits.
    std::size_t out = 0;
    for (std::size_t in = 0; in < elements.size(); ++in) {
      const StructureId* target = executedStructure(elements[in]);
      if (target && *target == child) {
        numbers.push_back(static_cast<int>(in) + 1);
        continue;
      }
      if (out != in) elements[out] = std::move(elements[in]);
      ++out;
    }
    elements.resize(out);
    nodes_.at(parent).rebuildSteps();
    nodes_.at(parent).children_.erase(child);
    removed.emplace_back(parent, std::move(numbers));
  }
  nodes_.at(child).parents_.clear();
  return removed;
}

void StructureStore::redirectReferences(StructureId from, StructureId to) {
  if (from == to || !isReferenced(from)) return;
  node(to);
  std::vector<StructureId> parentIds = parents(from);
  for (StructureId parent : parentIds) {
    Structure& p = nodes_.at(parent);
    for (std::size_t i = 0; i < p.elements_.size(); ++i) {
      auto* exec = std::get_if<ExecuteStructure>(&p.elements_[i]);
      if (exec && exec->structure == from) {
        dropReference(parent, from);
        addReference(parent, to);
        exec->structure = to;
        p.steps_[i].value = static_cast<std::uint32_t>(toInt(to));
      }
    }
  }
}

bool StructureStore::isReferenced(StructureId id) const {
  const Structure* s = find(id);
  return s && !s->parents_.empty();
}

namespace {
std::vector<StructureId> sortedKeys(const std::unordered_map<StructureId, std::uint32_t>& m) {
  std::vector<StructureId> keys;
  keys.reserve(m.size());
  for (const auto& [k, v] : m) keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  return keys;
}
}  // namespace

std::vector<StructureId> StructureStore::parents(StructureId id) const {
  const Structure* s = find(id);
  return s ? sortedKeys(s->parents_) : std::vector<StructureId>{};
}

std::vector<StructureId> StructureStore::children(StructureId id) const {
  const Structure* s = find(id);
  return s ? sortedKeys(s->children_) : std::vector<StructureId>{};
}

std::vector<StructureId> StructureStore::network(StructureId id) const {
  std::vector<StructureId> order;
  if (!exists(id)) return order;
  std::unordered_set<StructureId> seen{id};
  std::vector<StructureId> stack{id};
  while (!stack.empty()) {
    const StructureId current = stack.back();
    stack.pop_back();
    order.push_back(current);
    for (const Element& e : nodes_.at(current).elements_)
      if (const StructureId* child = executedStructure(e))
        if (seen.insert(*child).second) stack.push_back(*child);
  }
  return order;
}

bool StructureStore::wouldCreateCycle(StructureId parent, const std::vector<StructureId>& newChildren) const {
  for (StructureId child : newChildren)
    if (child == parent) return true;
  // Cheap exits that make both build orders (top-down and bottom-up) O(1) per EXECUTE.
  const Structure* p = find(parent);
  if (!p || p->parents_.empty()) {
    // parent has no ancestors: a cycle needs parent reachable from a child, i.e. a path
    // child → … → parent, whose last step makes parent referenced. None exists.
    return false;
  }
  // Depth-first from the new children: is parent among their descendants? Each structure is
  // visited once, marked with this check's number (the store is not shared between threads).
  const std::uint64_t mark = ++cycleChecks_;
  std::vector<const Structure*> stack;
  for (StructureId child : newChildren)
    if (const Structure* s = find(child); s && s->cycleCheckMark_ != mark) {
      s->cycleCheckMark_ = mark;
      stack.push_back(s);
    }
  while (!stack.empty()) {
    const Structure* s = stack.back();
    stack.pop_back();
    for (const auto& [next, count] : s->children_) {
      if (next == parent) return true;
      const Structure* n = find(next);
      if (n && n->cycleCheckMark_ != mark) {
        n->cycleCheckMark_ = mark;
        stack.push_back(n);
      }
    }
  }
  return false;
}

namespace {

/// Collects a path inquiry's answer: truncates each path found to the depth at the end the
/// order keeps, drops duplicates (keeping the first), and stops after `maxPaths`.
class PathCollector {
 public:
  PathCollector(PathOrder keep, PathOrder walkStart, int depth, std::size_t maxPaths)
      : keepWalkStart_(keep == walkStart),
        depth_(depth > 0 ? static_cast<std::size_t>(depth) : 0),
        maxPaths_(maxPaths) {}

  /// True when the kept pairs are the walk's first `depth` ones: the walk never goes deeper.
  bool cutsAtWalkStart() const noexcept { return depth_ > 0 && keepWalkStart_; }
  /// True when the kept pairs are the walk's last `depth` ones: a structure reached again only
  /// needs the walk of a few pairs beyond it (a longer path ends in pairs that were all found
  /// when it was first walked in full); see revisitBudget.
  bool cutsAtWalkEnd() const noexcept { return depth_ > 0 && !keepWalkStart_; }
  /// Pairs a structure reached again may add, its own included: `depth` - 1 when its own pair
  /// belongs to what lies beyond it (walking down: (s, EXECUTE element of s)), `depth` when it
  /// names the way it was reached (walking up: (parent, its EXECUTE element)).
  std::size_t revisitBudget(bool ownPairIsTheWayIn) const noexcept { return ownPairIsTheWayIn ? depth_ : depth_ - 1; }
  /// Pairs the walk may take from its start (cutsAtWalkStart) or unlimited.
  std::size_t startBudget() const noexcept { return cutsAtWalkStart() ? depth_ : unlimited; }
  bool full() const noexcept { return !result_.complete; }

  /// Adds the path `pairs` in walk order; `reversed`: the answer lists them the other way.
  void add(const Path& pairs, bool reversed) {
    if (full()) return;
    Path path;
    const std::size_t n = depth_ > 0 && pairs.size() > depth_ ? depth_ : pairs.size();
    // Kept: the walk's first n pairs or its last n.
    const auto first = keepWalkStart_ ? pairs.begin() : pairs.end() - static_cast<std::ptrdiff_t>(n);
    path.assign(first, first + static_cast<std::ptrdiff_t>(n));
    if (reversed) std::reverse(path.begin(), path.end());
    if (cutsAtWalkEnd() && !seen_.insert(path).second) return;  // only then can paths repeat
    if (result_.paths.size() == maxPaths_) {
      result_.complete = false;
      return;
    }
    result_.paths.push_back(std::move(path));
  }
  StructureStore::PathList take() { return std::move(result_); }

  static constexpr std::size_t unlimited = SIZE_MAX;

 private:
  bool keepWalkStart_;
  std::size_t depth_;
  std::size_t maxPaths_;
  std::set<Path> seen_;
  StructureStore::PathList result_;
};

}  // namespace

std::vector<Path> StructureStore::pathsToDescendants(StructureId id, PathOrder order, int depth) const {
  return pathsToDescendants(id, order, depth, SIZE_MAX).paths;
}

std::vector<Path> StructureStore::pathsToAncestors(StructureId id, PathOrder order, int depth) const {
  return pathsToAncestors(id, order, depth, SIZE_MAX).paths;
}

StructureStore::PathList StructureStore::pathsToDescendants(StructureId id, PathOrder order, int depth,
                                                            std::size_t maxPaths) const {
  PathCollector collect(order, PathOrder::TopFirst, depth, maxPaths);
  if (!exists(id)) return collect.take();
  constexpr std::size_t unlimited = PathCollector::unlimited;
  // Iterative depth-first walk. Each frame: structure, next element index, whether it executes
  // anything, and how many pairs the path may still take from it down, its own included.
  struct Frame {
    StructureId structure;
    std::size_t next;
    bool hadChild;
    std::size_t budget;
  };
  std::vector<Frame> stack{{id, 0, false, collect.startBudget()}};
  std::unordered_set<StructureId> walked{id};  // structures walked in full once (cutsAtWalkEnd)
  Path prefix;
  while (!stack.empty() && !collect.full()) {
    Frame& top = stack.back();
    const auto& elements = nodes_.at(top.structure).elements_;
    bool descended = false;
    while (top.next < elements.size()) {
      const std::size_t index = top.next++;
      const StructureId* child = executedStructure(elements[index]);
      if (!child) continue;
      top.hadChild = true;
      const ElementReference pair{top.structure, static_cast<int>(index) + 1};
      if (top.budget == 1) {
        // The path goes on below the last pair kept: kept from the top it ends here; kept from
        // the bottom, its last pairs lie below a structure already walked in full.
        if (collect.cutsAtWalkStart()) {
          prefix.push_back(pair);
          collect.add(prefix, false);
          prefix.pop_back();
        }
        continue;
      }
      std::size_t budget = top.budget == unlimited ? unlimited : top.budget - 1;
      if (budget == unlimited && collect.cutsAtWalkEnd() && !walked.insert(*child).second)
        budget = collect.revisitBudget(false);
      if (budget == 0) continue;
      prefix.push_back(pair);
      stack.push_back({*child, 0, false, budget});
      descended = true;
      break;
    }
    if (descended) continue;
    if (!top.hadChild) {
      prefix.push_back({top.structure, 0});
      collect.add(prefix, false);
      prefix.pop_back();
    }
    stack.pop_back();
    if (!prefix.empty() && !stack.empty()) prefix.pop_back();
  }
  return collect.take();
}

StructureStore::PathList StructureStore::pathsToAncestors(StructureId id, PathOrder order, int depth,
                                                          std::size_t maxPaths) const {
  // The walk goes up from `id`: its start is the bottom of the paths.
  PathCollector collect(order, PathOrder::BottomFirst, depth, maxPaths);
  if (!exists(id)) return collect.take();
  constexpr std::size_t unlimited = PathCollector::unlimited;
  // Each frame lists the (parent, element number) references to its structure, whose pair is
  // the last one of `suffix` (bottom first); `budget` counts the pairs the path may still take
  // upwards, that one included.
  struct Frame {
    std::vector<ElementReference> references;
    std::size_t next;
    std::size_t budget;
  };
  auto referencesTo = [this](StructureId s) {
    std::vector<ElementReference> refs;
    for (StructureId parent : parents(s)) {
      const auto& elements = nodes_.at(parent).elements_;
      for (std::size_t i = 0; i < elements.size(); ++i) {
        const StructureId* target = executedStructure(elements[i]);
        if (target && *target == s) refs.push_back({parent, static_cast<int>(i) + 1});
      }
    }
    return refs;
  };
  Path suffix{{id, 0}};  // bottom first
  std::unordered_set<StructureId> walked{id};
  // Enters the structure whose pair was just added to `suffix`; false if the path ends there.
  std::vector<Frame> stack;
  auto enter = [&](StructureId s, std::size_t budget) {
    std::vector<ElementReference> above = referencesTo(s);
    if (above.empty()) {
      collect.add(suffix, true);  // a root: the path is complete
      return false;
    }
    if (budget == 1) {
      // The path goes on above the last pair it may take: kept from the bottom it ends here;
      // kept from the top, its first pairs lie above a structure already walked in full.
      if (collect.cutsAtWalkStart()) collect.add(suffix, true);
      return false;
    }
    stack.push_back({std::move(above), 0, budget});
    return true;
  };
  if (!enter(id, collect.startBudget())) return collect.take();
  while (!stack.empty() && !collect.full()) {
    Frame& top = stack.back();
    if (top.next == top.references.size()) {
      stack.pop_back();
      suffix.pop_back();
      continue;
    }
    const ElementReference ref = top.references[top.next++];
    std::size_t budget = top.budget == unlimited ? unlimited : top.budget - 1;
    if (budget == unlimited && collect.cutsAtWalkEnd() && !walked.insert(ref.structure).second)
      budget = collect.revisitBudget(true);
    if (budget == 0) continue;
    suffix.push_back(ref);
    if (!enter(ref.structure, budget)) suffix.pop_back();
  }
  return collect.take();
}

}  // namespace phigs
