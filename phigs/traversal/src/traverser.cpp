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
  if (frames_.size() > 1) undo_.push_back(Undo{f, i, a, b});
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

void Traverser::apply(const Element& element) {
  TraversalState& s = state_;
  std::visit(
      [&](const auto& e) {
        using T = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<T, SetLocalTransformation3>) {
          s.local = composeLocalTransformation(s.local, e.matrix, e.compose);
          s.composite = s.global * s.local;
        } else if constexpr (std::is_same_v<T, SetLocalTransformation>) {
          s.local = composeLocalTransformation(s.local, expand2D(e.matrix), e.compose);
          s.composite = s.global * s.local;
        } else if constexpr (std::is_same_v<T, SetGlobalTransformation3>) {
          s.global = e.matrix;
          s.composite = s.global * s.local;
        } else if constexpr (std::is_same_v<T, SetGlobalTransformation>) {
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
        // LABEL, APPLICATION DATA and primitives do not change the state list.
      },
      element);
}

void Traverser::traverse(StructureId root, TraversalObserver& observer) {
  const Structure* rootStructure = store_.find(root);
  if (!rootStructure) return;
  state_ = TraversalState{};
  frames_.clear();
  levels_.clear();
  undo_.clear();
  observer.beginPosted(root, state_);
  frames_.push_back(Frame{rootStructure, root, 0, 0, Matrix4(1.0), Matrix4(1.0), Matrix4(1.0)});
  levels_.push_back(PathLevel{root, 0, 0});

  while (!frames_.empty()) {
    Frame& frame = frames_.back();
    const int depth = static_cast<int>(frames_.size()) - 1;
    if (frame.next == frame.structure->size()) {
      if (depth == 0) break;
      // Return: restore exactly what the EXECUTE saved, and undo the child's attributes.
      undoTo(frame.undoMark);
      state_.local = frame.savedLocal;
      state_.global = frame.savedGlobal;
      state_.composite = frame.savedComposite;
      const StructureId child = frame.id;
      frames_.pop_back();
      levels_.pop_back();
      const Frame& parent = frames_.back();
      levels_.back().pickIdentifier = state_.pickIdentifier;
      const TraversalContext at{parent.id, static_cast<int>(parent.next), depth - 1, levels_};
      observer.returned(at, child, state_);
      continue;
    }
    const Element& element = frame.structure->elements()[frame.next++];
    const int number = static_cast<int>(frame.next);
    levels_.back().element = number;

    if (const StructureId* childId = executedStructure(element)) {
      const Structure* child = store_.find(*childId);
      if (!child) continue;  // cannot happen: the store creates EXECUTE targets
      levels_.back().pickIdentifier = state_.pickIdentifier;
      const StructureId parentId = frame.id;
      frames_.push_back(Frame{child, *childId, 0, undo_.size(), state_.local, state_.global,
                              state_.composite});
      // The child inherits everything; G ← C, L ← I (so C is unchanged).
      state_.global = state_.composite;
      state_.local = Matrix4(1.0);
      const TraversalContext at{parentId, number, depth, std::span(levels_)};
      observer.execute(at, *childId, state_);
      levels_.push_back(PathLevel{*childId, 0, state_.pickIdentifier});
      continue;
    }

    apply(element);
    const TraversalContext at{frame.id, number, depth, levels_};
    if (isOutputPrimitive(typeOf(element))) {
      levels_.back().pickIdentifier = state_.pickIdentifier;
      observer.primitive(at, element, state_);
    } else {
      observer.element(at, element, state_);
    }
  }
  frames_.clear();
  observer.endPosted(root);
}

void Traverser::traversePosted(const Workstation& ws, TraversalObserver& observer) {
  // Copy: an observer may not edit the store, but keep the walk independent of the list.
  const std::vector<PostedStructure> posted = ws.postedStructures();
  for (const PostedStructure& p : posted) traverse(p.structure, observer);
}

} // namespace phigs
