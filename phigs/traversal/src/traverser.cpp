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

void Traverser::applyAttribute(const Element& element) {
  TraversalState& s = state_;
  std::visit(
      [&](const auto& e) {
        using T = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<T, SetPolylineColourIndex>) {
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
          // The path level holds the pick identifier current in its structure; only this
          // element changes it there (a child's changes are undone before its level is left).
          levels_[depth_].pickIdentifier = e.pickIdentifier;
        } else if constexpr (std::is_same_v<T, SetViewIndex>) {
          log(Field::ViewIndex, s.viewIndex);
          s.viewIndex = e.viewIndex;
        }
        // Transformations, EXECUTE, primitives, LABEL and APPLICATION DATA never get here.
      },
      element);
}

Traverser::Entry Traverser::entryOf(StructureId id, const Structure& s) noexcept {
  const TraversalStep* begin = s.steps().data();
  return {id, &s, begin, begin + s.steps().size(), s.elements().data(), s.stepMatrices().data()};
}

const Traverser::Entry* Traverser::findStructure(StructureId id) {
  const auto key = static_cast<std::uint32_t>(toInt(id));
  Entry& slot = cache_[(key * 2654435761u) >> 24];  // Fibonacci hash to 8 bits
  if (slot.structure && slot.id == id) return &slot;
  const Structure* found = store_.find(id);
  if (!found) return nullptr;
  slot = entryOf(id, *found);
  return &slot;
}

namespace {
const Matrix4 identity(1.0);
} // namespace

void Traverser::traverse(StructureId root, TraversalObserver& observer) {
  const Structure* rootStructure = store_.find(root);
  if (!rootStructure) return;
  const TraversalEvents wanted = observer.wantedEvents();
  const bool wantElement = has(wanted, TraversalEvents::Elements);
  const bool wantPrimitive = has(wanted, TraversalEvents::Primitives);
  const bool wantExecute = has(wanted, TraversalEvents::Executes);
  const bool wantReturn = has(wanted, TraversalEvents::Returns);

  state_ = TraversalState{};
  TraversalState& state = state_;
  state.local_ = state.global_ = state.composite_ = &identity;
  cache_.assign(cacheSize, Entry{StructureId{}, nullptr, nullptr, nullptr, nullptr, nullptr});
  undo_.clear();
  depth_ = 0;
  if (frames_.empty()) {
    framePointers_.push_back(&frames_.emplace_back());
    levels_.emplace_back();
  }
  auto enter = [this](Frame& f, const Entry& e) {
    f.begin = f.next = e.begin;
    f.end = e.end;
    f.elements = e.elements;
    f.matrices = e.matrices;
    f.id = e.id;
    f.undoMark = undo_.size();
  };
  // C = G·L, multiplied only when neither factor is the identity (then C is the other one).
  auto updateComposite = [&state](Frame& f) {
    if (state.local_ == &identity) {
      state.composite_ = state.global_;
    } else if (state.global_ == &identity) {
      state.composite_ = state.local_;
    } else {
      multiply(f.composite, *state.global_, *state.local_);
      state.composite_ = &f.composite;
    }
  };
  observer.beginPosted(root, state);
  // Locals, not members, in the loop: the compiler must assume an observer call can change any
  // member, so members would be reloaded after every hook. The executing structure's cursor
  // lives in registers and goes to its frame only across an EXECUTE.
  Frame* const* frames = framePointers_.data();
  PathLevel* levels = levels_.data();
  std::size_t capacity = frames_.size();
  std::size_t depth = 0;
  auto path = [&levels](std::size_t d) { return std::span<const PathLevel>(levels, d + 1); };
  Frame* frame = frames[0];
  enter(*frame, entryOf(root, *rootStructure));
  levels[0] = PathLevel{root, 0, 0};
  const TraversalStep* begin = frame->begin;
  const TraversalStep* next = frame->next;
  const TraversalStep* end = frame->end;
  const Matrix4* matrices = frame->matrices;
  // The 1-based number of the element whose step was just taken, and that element; computed
  // only where an observer, a child's path or an attribute needs them.
  auto number = [&] { return static_cast<int>(next - begin); };
  auto element = [&]() -> const Element& { return frame->elements[next - begin - 1]; };

  for (;;) {
    if (next == end) {
      if (depth == 0) break;
      // Return: the parent's matrices were never touched; point back at them and undo the
      // child's attributes.
      if (undo_.size() > frame->undoMark) undoTo(frame->undoMark);
      state.local_ = frame->savedLocal;
      state.global_ = frame->savedGlobal;
      state.composite_ = frame->savedComposite;
      const StructureId child = frame->id;
      --depth;
      frame = frames[depth];
      begin = frame->begin;
      next = frame->next;
      end = frame->end;
      matrices = frame->matrices;
      const PathLevel& level = levels[depth];
      if (wantReturn) {
        const TraversalContext at{frame->id, level.element, static_cast<int>(depth), path(depth)};
        observer.returned(at, child, state);
        if (observer.stopped()) break;
      }
      continue;
    }
    const TraversalStep step = *next++;
    switch (step.kind) {
      case TraversalStep::Kind::LocalTransformation: {
        const Matrix4& t = matrices[step.value];
        switch (step.compose()) {
          case ComposeType::Replace: state.local_ = &t; break;
          case ComposeType::Preconcatenate:  // L ← L·T (multiply allows out to alias a factor)
            multiply(frame->local, *state.local_, t);
            state.local_ = &frame->local;
            break;
          case ComposeType::Postconcatenate:  // L ← T·L
            multiply(frame->local, t, *state.local_);
            state.local_ = &frame->local;
            break;
        }
        updateComposite(*frame);
        break;
      }
      case TraversalStep::Kind::GlobalTransformation:
        state.global_ = &matrices[step.value];
        updateComposite(*frame);
        break;
      case TraversalStep::Kind::Execute: {
        const StructureId childId = step.child();
        const Entry* child = findStructure(childId);
        if (!child) continue;  // cannot happen: the store creates EXECUTE targets
        const int at = number();
        levels[depth].element = at;
        frame->next = next;
        const StructureId parentId = frame->id;
        const std::size_t parentDepth = depth++;
        if (depth == capacity) {  // deepest level so far: the only time frames grow
          framePointers_.push_back(&frames_.emplace_back());
          levels_.emplace_back();
          frames = framePointers_.data();
          levels = levels_.data();
          capacity = frames_.size();
        }
        frame = frames[depth];
        enter(*frame, *child);
        begin = next = child->begin;
        end = child->end;
        matrices = child->matrices;
        frame->savedLocal = state.local_;
        frame->savedGlobal = state.global_;
        frame->savedComposite = state.composite_;
        // The child inherits everything; G ← C, L ← I (so C is unchanged).
        state.global_ = state.composite_;
        state.local_ = &identity;
        if (wantExecute) {
          const TraversalContext context{parentId, at, static_cast<int>(parentDepth), path(parentDepth)};
          observer.execute(context, childId, state);
          if (observer.stopped()) goto stopped;  // out of the switch and the loop
        }
        levels[depth].structure = childId;  // its element is written before anyone reads it
        levels[depth].pickIdentifier = state.pickIdentifier;
        continue;
      }
      case TraversalStep::Kind::Primitive:
        if (wantPrimitive) {
          const int at = number();
          levels[depth].element = at;
          const TraversalContext context{frame->id, at, static_cast<int>(depth), path(depth)};
          observer.primitive(context, element(), state);
          if (observer.stopped()) goto stopped;
        }
        continue;
      case TraversalStep::Kind::Attribute:
        depth_ = depth;  // for the undo log and the path level; kept out of EXECUTE and return
        applyAttribute(element());
        break;
      case TraversalStep::Kind::Passive:
        break;
    }
    if (wantElement) {
      const int at = number();
      levels[depth].element = at;
      const TraversalContext context{frame->id, at, static_cast<int>(depth), path(depth)};
      observer.element(context, element(), state);
      if (observer.stopped()) break;
    }
  }
stopped:
  observer.endPosted(root);
}

void Traverser::traversePosted(const Workstation& ws, TraversalObserver& observer) {
  // Copy: an observer may not edit the store, but keep the walk independent of the list.
  const std::vector<PostedStructure> posted = ws.postedStructures();
  for (const PostedStructure& p : posted) {
    if (observer.stopped()) break;
    traverse(p.structure, observer);
  }
}

} // namespace phigs
