#include <phigs/traverser.hpp>

#include <phigs/compose.hpp>

#include <type_traits>

namespace phigs {

enum class Traverser::Field : std::uint8_t {
  PolylineColourIndex, Linetype, LinewidthScaleFactor, PolymarkerColourIndex, MarkerType,
  MarkerSizeScaleFactor, InteriorColourIndex, InteriorStyle, EdgeColourIndex, EdgeFlag,
  Edgetype, EdgewidthScaleFactor, TextColourIndex, CharacterHeight, CharacterUpVector,
  TextPath, NameAdded, NameRemoved, PickIdentifier, ViewIndex,
};

void Traverser::log(Field f, int i, double a, double b) {
  // The root's changes never need undoing: nothing is restored after the posted structure.
  if (depth_ > 0) undo_.push_back(Undo{f, i, a, b});
}

void Traverser::undoTo(std::size_t mark) {
  TraversalState& s = state_;
  while (undo_.size() > mark) {
    const Undo u = undo_.back();
    undo_.pop_back();
    switch (u.field) {
      case Field::PolylineColourIndex: s.polylineColourIndex = u.integer; break;
      case Field::Linetype: s.linetype = u.integer; break;
      case Field::LinewidthScaleFactor: s.linewidthScaleFactor = u.first; break;
      case Field::PolymarkerColourIndex: s.polymarkerColourIndex = u.integer; break;
      case Field::MarkerType: s.markerType = u.integer; break;
      case Field::MarkerSizeScaleFactor: s.markerSizeScaleFactor = u.first; break;
      case Field::InteriorColourIndex: s.interiorColourIndex = u.integer; break;
      case Field::InteriorStyle: s.interiorStyle = static_cast<InteriorStyle>(u.integer); break;
      case Field::EdgeColourIndex: s.edgeColourIndex = u.integer; break;
      case Field::EdgeFlag: s.edgeFlag = static_cast<EdgeFlag>(u.integer); break;
      case Field::Edgetype: s.edgetype = u.integer; break;
      case Field::EdgewidthScaleFactor: s.edgewidthScaleFactor = u.first; break;
      case Field::TextColourIndex: s.textColourIndex = u.integer; break;
      case Field::CharacterHeight: s.characterHeight = u.first; break;
      case Field::CharacterUpVector: s.characterUpVector = Vector2(u.first, u.second); break;
      case Field::TextPath: s.textPath = static_cast<TextPath>(u.integer); break;
      case Field::NameAdded: s.nameSet.erase(u.integer); break;
      case Field::NameRemoved: s.nameSet.insert(u.integer); break;
      case Field::PickIdentifier: s.pickIdentifier = u.integer; break;
      case Field::ViewIndex: s.viewIndex = u.integer; break;
    }
  }
}

bool Traverser::apply(const Element& element, Frame& frame) {
  TraversalState& s = state_;
  // The parent's C equals the child's G until the child sets G: save it then, not at EXECUTE.
  auto saveComposite = [&] {
    if (depth_ > 0 && !frame.compositeSaved) {
      frame.savedComposite = s.global;
      frame.compositeSaved = true;
    }
  };
  return std::visit(
      [&](const auto& e) -> bool {
        using T = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<T, Polyline3> || std::is_same_v<T, Polyline> ||
                      std::is_same_v<T, Polymarker3> || std::is_same_v<T, Polymarker> ||
                      std::is_same_v<T, FillArea3> || std::is_same_v<T, FillArea> ||
                      std::is_same_v<T, FillAreaSet3> || std::is_same_v<T, FillAreaSet> ||
                      std::is_same_v<T, Text3> || std::is_same_v<T, Text>) {
          return true;  // output primitives bind the state but do not change it
        } else if constexpr (std::is_same_v<T, SetLocalTransformation3>) {
          s.local = composeLocalTransformation(s.local, e.matrix, e.compose);
          s.composite = s.global * s.local;
        } else if constexpr (std::is_same_v<T, SetLocalTransformation>) {
          s.local = composeLocalTransformation(s.local, expand2D(e.matrix), e.compose);
          s.composite = s.global * s.local;
        } else if constexpr (std::is_same_v<T, SetGlobalTransformation3>) {
          saveComposite();
          s.global = e.matrix;
          s.composite = s.global * s.local;
        } else if constexpr (std::is_same_v<T, SetGlobalTransformation>) {
          saveComposite();
          s.global = expand2D(e.matrix);
          s.composite = s.global * s.local;
        } else if constexpr (std::is_same_v<T, SetPolylineColourIndex>) {
          log(Field::PolylineColourIndex, s.polylineColourIndex);
          s.polylineColourIndex = e.index;
        } else if constexpr (std::is_same_v<T, SetLinetype>) {
          log(Field::Linetype, s.linetype);
          s.linetype = e.linetype;
        } else if constexpr (std::is_same_v<T, SetLinewidthScaleFactor>) {
          log(Field::LinewidthScaleFactor, 0, s.linewidthScaleFactor);
          s.linewidthScaleFactor = e.factor;
        } else if constexpr (std::is_same_v<T, SetPolymarkerColourIndex>) {
          log(Field::PolymarkerColourIndex, s.polymarkerColourIndex);
          s.polymarkerColourIndex = e.index;
        } else if constexpr (std::is_same_v<T, SetMarkerType>) {
          log(Field::MarkerType, s.markerType);
          s.markerType = e.markerType;
        } else if constexpr (std::is_same_v<T, SetMarkerSizeScaleFactor>) {
          log(Field::MarkerSizeScaleFactor, 0, s.markerSizeScaleFactor);
          s.markerSizeScaleFactor = e.factor;
        } else if constexpr (std::is_same_v<T, SetInteriorColourIndex>) {
          log(Field::InteriorColourIndex, s.interiorColourIndex);
          s.interiorColourIndex = e.index;
        } else if constexpr (std::is_same_v<T, SetInteriorStyle>) {
          log(Field::InteriorStyle, static_cast<int>(s.interiorStyle));
          s.interiorStyle = e.style;
        } else if constexpr (std::is_same_v<T, SetEdgeColourIndex>) {
          log(Field::EdgeColourIndex, s.edgeColourIndex);
          s.edgeColourIndex = e.index;
        } else if constexpr (std::is_same_v<T, SetEdgeFlag>) {
          log(Field::EdgeFlag, static_cast<int>(s.edgeFlag));
          s.edgeFlag = e.flag;
        } else if constexpr (std::is_same_v<T, SetEdgetype>) {
          log(Field::Edgetype, s.edgetype);
          s.edgetype = e.edgetype;
        } else if constexpr (std::is_same_v<T, SetEdgewidthScaleFactor>) {
          log(Field::EdgewidthScaleFactor, 0, s.edgewidthScaleFactor);
          s.edgewidthScaleFactor = e.factor;
        } else if constexpr (std::is_same_v<T, SetTextColourIndex>) {
          log(Field::TextColourIndex, s.textColourIndex);
          s.textColourIndex = e.index;
        } else if constexpr (std::is_same_v<T, SetCharacterHeight>) {
          log(Field::CharacterHeight, 0, s.characterHeight);
          s.characterHeight = e.height;
        } else if constexpr (std::is_same_v<T, SetCharacterUpVector>) {
          log(Field::CharacterUpVector, 0, s.characterUpVector.x, s.characterUpVector.y);
          s.characterUpVector = e.up;
        } else if constexpr (std::is_same_v<T, SetTextPath>) {
          log(Field::TextPath, static_cast<int>(s.textPath));
          s.textPath = e.path;
        } else if constexpr (std::is_same_v<T, AddNamesToSet>) {
          for (int name : e.names)
            if (s.nameSet.insert(name)) log(Field::NameAdded, name);
        } else if constexpr (std::is_same_v<T, RemoveNamesFromSet>) {
          for (int name : e.names)
            if (s.nameSet.erase(name)) log(Field::NameRemoved, name);
        } else if constexpr (std::is_same_v<T, SetPickIdentifier>) {
          log(Field::PickIdentifier, s.pickIdentifier);
          s.pickIdentifier = e.pickIdentifier;
        } else if constexpr (std::is_same_v<T, SetViewIndex>) {
          log(Field::ViewIndex, s.viewIndex);
          s.viewIndex = e.viewIndex;
        }
        // LABEL and APPLICATION DATA do not change the state list (EXECUTE never gets here).
        return false;
      },
      element);
}

const Structure* Traverser::findStructure(StructureId id) {
  const auto key = static_cast<std::uint32_t>(toInt(id));
  CachedStructure& slot = cache_[(key * 2654435761u) >> 24];  // Fibonacci hash to 8 bits
  if (slot.structure && slot.id == id) return slot.structure;
  const Structure* found = store_.find(id);
  slot = CachedStructure{id, found};
  return found;
}

void Traverser::traverse(StructureId root, TraversalObserver& observer) {
  const Structure* rootStructure = store_.find(root);
  if (!rootStructure) return;
  state_ = TraversalState{};
  cache_.assign(cacheSize, CachedStructure{StructureId{}, nullptr});
  undo_.clear();
  depth_ = 0;
  if (frames_.empty()) {
    frames_.emplace_back();
    levels_.emplace_back();
  }
  auto enter = [this](Frame& f, const Structure& s, StructureId id) {
    f.begin = f.next = s.elements().data();
    f.end = f.begin + s.size();
    f.id = id;
    f.compositeSaved = false;
    f.undoMark = undo_.size();
  };
  observer.beginPosted(root, state_);
  // Locals, not members, in the loop: the compiler must assume an observer call can change any
  // member, so members would be reloaded after every hook. Refreshed only when frames grow.
  Frame* frames = frames_.data();
  PathLevel* levels = levels_.data();
  std::size_t capacity = frames_.size();
  std::size_t depth = 0;
  auto path = [&levels](std::size_t d) { return std::span<const PathLevel>(levels, d + 1); };
  enter(frames[0], *rootStructure, root);
  levels[0] = PathLevel{root, 0, 0};

  for (;;) {
    Frame* frame = frames + depth;
    if (frame->next == frame->end) {
      if (depth == 0) break;
      // Return: restore exactly what the EXECUTE saved, and undo the child's attributes.
      if (undo_.size() > frame->undoMark) undoTo(frame->undoMark);
      state_.composite = frame->compositeSaved ? frame->savedComposite : state_.global;
      state_.global = frame->savedGlobal;
      state_.local = frame->savedLocal;
      const StructureId child = frame->id;
      depth_ = --depth;
      PathLevel& level = levels[depth];
      level.pickIdentifier = state_.pickIdentifier;
      const TraversalContext at{frames[depth].id, level.element, static_cast<int>(depth), path(depth)};
      observer.returned(at, child, state_);
      continue;
    }
    const Element& element = *frame->next++;
    const int number = static_cast<int>(frame->next - frame->begin);
    levels[depth].element = number;

    if (const auto* execute = std::get_if<ExecuteStructure>(&element)) {
      const Structure* child = findStructure(execute->structure);
      if (!child) continue;  // cannot happen: the store creates EXECUTE targets
      levels[depth].pickIdentifier = state_.pickIdentifier;
      const StructureId parentId = frame->id;
      const std::size_t parentDepth = depth++;
      if (depth == capacity) {  // deepest level so far: the only time frames grow
        frames_.emplace_back();
        levels_.emplace_back();
        frames = frames_.data();
        levels = levels_.data();
        capacity = frames_.size();
      }
      depth_ = depth;
      Frame& f = frames[depth];
      enter(f, *child, execute->structure);
      f.savedLocal = state_.local;
      f.savedGlobal = state_.global;
      // The child inherits everything; G ← C, L ← I (so C is unchanged).
      state_.global = state_.composite;
      state_.local = Matrix4(1.0);
      const TraversalContext at{parentId, number, static_cast<int>(parentDepth), path(parentDepth)};
      observer.execute(at, execute->structure, state_);
      levels[depth] = PathLevel{execute->structure, 0, state_.pickIdentifier};
      continue;
    }

    bool primitive = false;
    if (const auto* t = std::get_if<SetLocalTransformation3>(&element)) {
      // The most frequent element, dispatched before the variant's jump table.
      state_.local = composeLocalTransformation(state_.local, t->matrix, t->compose);
      state_.composite = state_.global * state_.local;
    } else {
      primitive = apply(element, *frame);
    }
    const TraversalContext at{frame->id, number, static_cast<int>(depth), path(depth)};
    if (primitive) {
      levels[depth].pickIdentifier = state_.pickIdentifier;
      observer.primitive(at, element, state_);
    } else {
      observer.element(at, element, state_);
    }
  }
  observer.endPosted(root);
}

void Traverser::traversePosted(const Workstation& ws, TraversalObserver& observer) {
  // Copy: an observer may not edit the store, but keep the walk independent of the list.
  const std::vector<PostedStructure> posted = ws.postedStructures();
  for (const PostedStructure& p : posted) traverse(p.structure, observer);
}

} // namespace phigs
