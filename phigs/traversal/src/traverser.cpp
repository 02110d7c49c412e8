#include <phigs/traverser.hpp>

#include <phigs/compose.hpp>

#include <type_traits>

namespace phigs {

enum class Traverser::Field : std::uint8_t {
  PolylineColourIndex, Linetype, LinewidthScaleFactor, PolymarkerColourIndex, MarkerType,
  MarkerSizeScaleFactor, InteriorColourIndex, InteriorStyle, EdgeColourIndex, EdgeFlag,
  Edgetype, EdgewidthScaleFactor, TextColourIndex, CharacterHeight, CharacterUpVector,
  TextPath, NameAdded, NameRemoved, PickIdentifier, ViewIndex, TextFont, TextPrecision,
  CharacterExpansionFactor, CharacterSpacing, TextAlignment, AnnotationCharacterHeight,
  AnnotationCharacterUpVector, AnnotationTextPath, AnnotationTextAlignment, AnnotationStyle,
  InteriorStyleIndex, PatternSize,
  PatternReference,  ///< integer k: values 2k and 2k+1 of the point and vectors (patternValue)
};

namespace {
/// The pattern reference point and vectors as nine numbers (x, y, z of the point, then of each
/// vector), so that their undo records hold two each.
double& patternValue(TraversalState& s, int k) {
  return k < 3 ? s.patternReferencePoint[k] : s.patternReferenceVectors[static_cast<std::size_t>((k - 3) / 3)][(k - 3) % 3];
}
} // namespace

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
      case Field::TextFont: s.textFont = u.integer; break;
      case Field::TextPrecision: s.textPrecision = static_cast<TextPrecision>(u.integer); break;
      case Field::CharacterExpansionFactor: s.characterExpansionFactor = u.first; break;
      case Field::CharacterSpacing: s.characterSpacing = u.first; break;
      case Field::TextAlignment:
        s.textAlignment = {static_cast<HorizontalAlignment>(u.integer), static_cast<VerticalAlignment>(u.first)};
        break;
      case Field::AnnotationCharacterHeight: s.annotationCharacterHeight = u.first; break;
      case Field::AnnotationCharacterUpVector: s.annotationCharacterUpVector = Vector2(u.first, u.second); break;
      case Field::AnnotationTextPath: s.annotationTextPath = static_cast<TextPath>(u.integer); break;
      case Field::AnnotationTextAlignment:
        s.annotationTextAlignment = {static_cast<HorizontalAlignment>(u.integer),
                                     static_cast<VerticalAlignment>(u.first)};
        break;
      case Field::AnnotationStyle: s.annotationStyle = u.integer; break;
      case Field::InteriorStyleIndex: s.interiorStyleIndex = u.integer; break;
      case Field::PatternSize: s.patternSize = Vector2(u.first, u.second); break;
      case Field::PatternReference:
        patternValue(s, 2 * u.integer) = u.first;
        if (2 * u.integer + 1 < 9) patternValue(s, 2 * u.integer + 1) = u.second;
        break;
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
        } else if constexpr (std::is_same_v<T, SetTextFont>) {
          log(Field::TextFont, s.textFont);
          s.textFont = e.font;
        } else if constexpr (std::is_same_v<T, SetTextPrecision>) {
          log(Field::TextPrecision, static_cast<int>(s.textPrecision));
          s.textPrecision = e.precision;
        } else if constexpr (std::is_same_v<T, SetCharacterExpansionFactor>) {
          log(Field::CharacterExpansionFactor, 0, s.characterExpansionFactor);
          s.characterExpansionFactor = e.factor;
        } else if constexpr (std::is_same_v<T, SetCharacterSpacing>) {
          log(Field::CharacterSpacing, 0, s.characterSpacing);
          s.characterSpacing = e.spacing;
        } else if constexpr (std::is_same_v<T, SetTextAlignment>) {
          log(Field::TextAlignment, static_cast<int>(s.textAlignment.horizontal),
              static_cast<double>(s.textAlignment.vertical));
          s.textAlignment = e.alignment;
        } else if constexpr (std::is_same_v<T, SetAnnotationTextCharacterHeight>) {
          log(Field::AnnotationCharacterHeight, 0, s.annotationCharacterHeight);
          s.annotationCharacterHeight = e.height;
        } else if constexpr (std::is_same_v<T, SetAnnotationTextCharacterUpVector>) {
          log(Field::AnnotationCharacterUpVector, 0, s.annotationCharacterUpVector.x, s.annotationCharacterUpVector.y);
          s.annotationCharacterUpVector = e.up;
        } else if constexpr (std::is_same_v<T, SetAnnotationTextPath>) {
          log(Field::AnnotationTextPath, static_cast<int>(s.annotationTextPath));
          s.annotationTextPath = e.path;
        } else if constexpr (std::is_same_v<T, SetAnnotationTextAlignment>) {
          log(Field::AnnotationTextAlignment, static_cast<int>(s.annotationTextAlignment.horizontal),
              static_cast<double>(s.annotationTextAlignment.vertical));
          s.annotationTextAlignment = e.alignment;
        } else if constexpr (std::is_same_v<T, SetAnnotationStyle>) {
          log(Field::AnnotationStyle, s.annotationStyle);
          s.annotationStyle = e.style;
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
        } else if constexpr (std::is_same_v<T, SetInteriorStyleIndex>) {
          log(Field::InteriorStyleIndex, s.interiorStyleIndex);
          s.interiorStyleIndex = e.index;
        } else if constexpr (std::is_same_v<T, SetPatternSize>) {
          log(Field::PatternSize, 0, s.patternSize.x, s.patternSize.y);
          s.patternSize = e.size;
        } else if constexpr (std::is_same_v<T, SetPatternReferencePoint> ||
                             std::is_same_v<T, SetPatternReferencePointAndVectors>) {
          for (int k = 0; k < 5; ++k)
            log(Field::PatternReference, k, patternValue(s, 2 * k), 2 * k + 1 < 9 ? patternValue(s, 2 * k + 1) : 0.0);
          if constexpr (std::is_same_v<T, SetPatternReferencePoint>) {
            s.patternReferencePoint = Point3(e.point, 0.0);
            s.patternReferenceVectors = {Vector3(1, 0, 0), Vector3(0, 1, 0)};
          } else {
            s.patternReferencePoint = e.point;
            s.patternReferenceVectors = e.vectors;
          }
        }
        // Transformations, EXECUTE, primitives, LABEL and APPLICATION DATA never get here.
      },
      element);
}

Traverser::Entry Traverser::entryOf(StructureId id, const Structure& s) noexcept {
  const TraversalStep* begin = s.steps().data();
  return {id, &s, begin, begin + s.steps().size(), s.elements().data(), s.stepMatrices().data(),
          s.executesStructures()};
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
  // L, G and C live in registers; the state list points at them only when an observer looks
  // (`publish`). Kept in memory they would be stored and reloaded around every observer call.
  const Matrix4* L = &identity;
  const Matrix4* G = &identity;
  const Matrix4* C = &identity;
  auto publish = [&] {
    state.local_ = L;
    state.global_ = G;
    state.composite_ = C;
  };
  cache_.assign(cacheSize, Entry{});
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
  // Products are kept in the frame of the level that makes them.
  const MultiplyFunction multiply = multiplyFunction();
  auto updateComposite = [&L, &G, &C, multiply](Frame& f) {
    if (L == &identity) {
      C = G;
    } else if (G == &identity) {
      C = L;
    } else {
      multiply(f.composite, *G, *L);
      C = &f.composite;
    }
  };
  auto setLocal = [&L, &updateComposite, multiply](TraversalStep step, const Matrix4* matrices, Frame& f) {
    // compose.hpp's rule on pointers: a product goes to the frame (multiply allows `out` to
    // alias a factor), REPLACE points at T itself.
    L = composeLocal(L, &matrices[step.value], step.compose(), [&f, multiply](const Matrix4* a, const Matrix4* b) {
      multiply(f.local, *a, *b);
      return static_cast<const Matrix4*>(&f.local);
    });
    updateComposite(f);
  };
  auto setGlobal = [&G, &updateComposite](TraversalStep step, const Matrix4* matrices, Frame& f) {
    G = &matrices[step.value];
    updateComposite(f);
  };
  publish();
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
  Entry lastChild;  // the structure executed last (see the EXECUTE case)
  constexpr std::size_t noMark = ~std::size_t{0};  // a leaf's undo mark before it sets anything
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
      L = frame->savedLocal;
      G = frame->savedGlobal;
      C = frame->savedComposite;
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
        publish();
        observer.returned(at, child, state);
        if (observer.stopped()) break;
      }
      continue;
    }
    const TraversalStep step = *next++;
    switch (step.kind) {
      case TraversalStep::Kind::LocalTransformation:
        setLocal(step, matrices, *frame);
        break;
      case TraversalStep::Kind::GlobalTransformation:
        setGlobal(step, matrices, *frame);
        break;
      case TraversalStep::Kind::Execute: {
        const StructureId childId = step.child();
        // The structure executed last is kept in this stack frame: a structure executes the
        // same child again and again, and a heap load right after the observer's stores can be
        // held up by a false (4 KiB-aliased) dependency on them.
        if (childId != lastChild.id || !lastChild.structure) {
          const Entry* found = findStructure(childId);
          if (!found) continue;  // cannot happen: the store creates EXECUTE targets
          lastChild = *found;
        }
        const Entry* const child = &lastChild;
        const int at = number();
        levels[depth].element = at;
        const std::size_t childDepth = depth + 1;
        if (childDepth == capacity) {  // deepest level so far: the only time frames grow
          framePointers_.push_back(&frames_.emplace_back());
          levels_.emplace_back();
          frames = framePointers_.data();
          levels = levels_.data();
          capacity = frames_.size();
        }
        Frame& childFrame = *frames[childDepth];
        const Matrix4* const savedLocal = L;
        const Matrix4* const savedGlobal = G;
        const Matrix4* const savedComposite = C;
        // The child inherits everything; G ← C, L ← I (so C is unchanged).
        enterStructure(L, G, C, &identity);
        if (wantExecute) {
          const TraversalContext context{frame->id, at, static_cast<int>(depth), path(depth)};
          publish();
          observer.execute(context, childId, state);
          if (observer.stopped()) goto stopped;  // out of the switch and the loop
        }
        levels[childDepth].structure = childId;  // its element is written before anyone reads it
        levels[childDepth].pickIdentifier = state.pickIdentifier;
        if (child->executes) {
          // The child gets a frame: its cursor must survive its own EXECUTEs.
          frame->next = next;
          frame = &childFrame;
          enter(*frame, *child);
          frame->savedLocal = savedLocal;
          frame->savedGlobal = savedGlobal;
          frame->savedComposite = savedComposite;
          depth = childDepth;
          begin = next = child->begin;
          end = child->end;
          matrices = child->matrices;
          continue;
        }
        // A leaf (it executes nothing) runs right here: its cursor never has to be kept, and
        // the parent's stays in registers. Every event is the same as through a frame.
        std::size_t undoMark = noMark;  // taken at the leaf's first attribute
        const TraversalStep* const leafBegin = child->begin;
        const TraversalStep* const leafEnd = child->end;
        const Matrix4* const leafMatrices = child->matrices;
        const Element* const leafElements = child->elements;
        for (const TraversalStep* p = leafBegin; p != leafEnd;) {
          const TraversalStep leafStep = *p++;
          const int k = static_cast<int>(p - leafBegin);
          switch (leafStep.kind) {
            case TraversalStep::Kind::LocalTransformation:
              setLocal(leafStep, leafMatrices, childFrame);
              break;
            case TraversalStep::Kind::GlobalTransformation:
              setGlobal(leafStep, leafMatrices, childFrame);
              break;
            case TraversalStep::Kind::Primitive:
              if (wantPrimitive) {
                levels[childDepth].element = k;
                const TraversalContext context{childId, k, static_cast<int>(childDepth), path(childDepth)};
                publish();
                observer.primitive(context, leafElements[k - 1], state);
                if (observer.stopped()) goto stopped;
              }
              continue;
            case TraversalStep::Kind::Attribute:
              if (undoMark == noMark) undoMark = undo_.size();
              depth_ = childDepth;
              applyAttribute(leafElements[k - 1]);
              break;
            case TraversalStep::Kind::Execute:  // a leaf holds none
            case TraversalStep::Kind::Passive:
              break;
          }
          if (wantElement) {
            levels[childDepth].element = k;
            const TraversalContext context{childId, k, static_cast<int>(childDepth), path(childDepth)};
            publish();
            observer.element(context, leafElements[k - 1], state);
            if (observer.stopped()) goto stopped;
          }
        }
        if (undoMark != noMark) undoTo(undoMark);
        L = savedLocal;
        G = savedGlobal;
        C = savedComposite;
        if (wantReturn) {
          const TraversalContext context{frame->id, at, static_cast<int>(depth), path(depth)};
          publish();
          observer.returned(context, childId, state);
          if (observer.stopped()) goto stopped;
        }
        continue;
      }
      case TraversalStep::Kind::Primitive:
        if (wantPrimitive) {
          const int at = number();
          levels[depth].element = at;
          const TraversalContext context{frame->id, at, static_cast<int>(depth), path(depth)};
          publish();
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
      publish();
      observer.element(context, element(), state);
      if (observer.stopped()) break;
    }
  }
stopped:
  observer.endPosted(root);
}

void Traverser::traversePosted(const Workstation& ws, TraversalObserver& observer) {
  // Copy: an observer may not edit the store, but keep the walk independent of the list.
  const std::vector<PostedStructure> posted = ws.postedStructures().toVector();
  for (const PostedStructure& p : posted) {
    if (observer.stopped()) break;
    traverse(p.structure, observer);
  }
}

} // namespace phigs
