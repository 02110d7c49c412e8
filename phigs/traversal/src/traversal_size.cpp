#include <phigs/traversal_size.hpp>

#include <unordered_map>
#include <vector>

namespace phigs {

TraversalSize traversalSize(const StructureStore& store, StructureId root) {
  const Structure* rootStructure = store.find(root);
  if (!rootStructure) return {};
  std::unordered_map<StructureId, TraversalSize> sizes;  // of every structure finished so far
  struct Pending {
    StructureId id;
    const Structure* structure;
    std::size_t next;  ///< the first step not yet looked at
  };
  std::vector<Pending> stack{{root, rootStructure, 0}};
  while (!stack.empty()) {
    const std::size_t top = stack.size() - 1;  // an index: push_back may move the stack
    const std::vector<TraversalStep>& steps = stack[top].structure->steps();
    // Descend into the first child not sized yet; the network is acyclic, so this ends.
    const Structure* child = nullptr;
    StructureId childId{};
    while (!child && stack[top].next < steps.size()) {
      const TraversalStep& step = steps[stack[top].next++];
      if (step.kind != TraversalStep::Kind::Execute || sizes.contains(step.child())) continue;
      childId = step.child();
      child = store.find(childId);
    }
    if (child) {
      stack.push_back({childId, child, 0});
      continue;
    }
    // Every child is sized: this structure is itself plus one instance of a child per EXECUTE.
    TraversalSize size{1, static_cast<double>(steps.size()), 0};
    for (const TraversalStep& step : steps) {
      if (step.kind == TraversalStep::Kind::Primitive) ++size.primitiveVisits;
      if (step.kind != TraversalStep::Kind::Execute) continue;
      if (const auto it = sizes.find(step.child()); it != sizes.end()) {
        size.structureInstances += it->second.structureInstances;
        size.elementVisits += it->second.elementVisits;
        size.primitiveVisits += it->second.primitiveVisits;
      }
    }
    sizes.emplace(stack[top].id, size);
    stack.pop_back();
  }
  return sizes.at(root);
}

}  // namespace phigs
