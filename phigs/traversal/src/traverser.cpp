#include <phigs/traverser.hpp>

#include <phigs/compose.hpp>

#include <algorithm>
#include <type_traits>

namespace phigs {

void Traverser::UndoLog::push(Restore restore, void* entry, const void* old, std::size_t size) {
  const std::size_t padded = (size + 7) & ~std::size_t{7};
  const std::size_t at = bytes_.size();
  bytes_.resize(at + padded + sizeof(Header));
  std::memcpy(bytes_.data() + at, old, size);
  const Header header{restore, entry, padded};
  std::memcpy(bytes_.data() + at + padded, &header, sizeof header);
}

void Traverser::UndoLog::undoTo(std::size_t mark) noexcept {
  while (bytes_.size() > mark) {
    Header header;
    std::memcpy(&header, bytes_.data() + bytes_.size() - sizeof header, sizeof header);
    const std::size_t old = bytes_.size() - sizeof header - header.size;
    header.restore(header.entry, bytes_.data() + old);
    bytes_.resize(old);
  }
}

void Traverser::UndoLog::eraseName(void* set, const std::byte* old) {
  int name;
  std::memcpy(&name, old, sizeof name);
  static_cast<NameSet*>(set)->erase(name);
}
void Traverser::UndoLog::insertName(void* set, const std::byte* old) {
  int name;
  std::memcpy(&name, old, sizeof name);
  static_cast<NameSet*>(set)->insert(name);
}

void Traverser::applyAttribute(const Element& element) {
  UndoTarget undo{undo_, state_.nameSet, depth_ > 0};
  std::visit(
      [&](const auto& e) {
        using T = std::decay_t<decltype(e)>;
        if constexpr (T::kind == ElementKind::Attribute) {
          phigs::applyAttribute(state_, e, undo);
          // The path level holds the pick identifier current in its structure; only this
          // element changes it there (a child's changes are undone before its level is left).
          if constexpr (std::is_same_v<T, SetPickIdentifier>) levels_[depth_].pickIdentifier = e.pickIdentifier;
        }
        // Only attribute steps get here (the structure's steps say which elements are).
      },
      element);
}

void Traverser::restoreVolume(void* traverser, const std::byte* old) noexcept {
  SavedVolume saved;
  std::memcpy(&saved, old, sizeof saved);
  auto* t = static_cast<Traverser*>(traverser);
  t->state_.volume_ = saved.range;
  t->volumes_.resize(saved.arenaSize);  // shrinks: never allocates
}

void Traverser::applyModellingClipping(const Element& element, const Matrix4& composite,
                                       TraversalState::VolumeRange inherited, bool record) {
  TraversalState::VolumeRange& current = state_.volume_;
  if (record) undo_.saveWith(&restoreVolume, this, SavedVolume{current, volumes_.size()});
  auto set = [&](ModellingClippingOperator op, const auto& halfSpaces, auto toSpace) {
    const auto first = static_cast<std::uint32_t>(volumes_.size());
    const std::uint32_t kept = op == ModellingClippingOperator::Intersect ? current.count : 0;
    // The copies below must stay valid; the capacity doubles, so a structure that sets many
    // volumes does not copy the arena each time.
    const std::size_t needed = volumes_.size() + kept + halfSpaces.size();
    if (needed > volumes_.capacity()) volumes_.reserve(std::max(needed, 2 * volumes_.capacity()));
    for (std::uint32_t i = 0; i < kept; ++i) volumes_.push_back(volumes_[current.first + i]);
    for (const auto& h : halfSpaces) volumes_.push_back(transformHalfSpace(toSpace(h), composite));
    current = {first, static_cast<std::uint32_t>(volumes_.size()) - first};
  };
  std::visit(
      [&](const auto& e) {
        using T = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<T, SetModellingClippingVolume3>)
          set(e.op, e.halfSpaces, [](const HalfSpace3& h) { return h; });
        else if constexpr (std::is_same_v<T, SetModellingClippingVolume>)
          set(e.op, e.halfSpaces, [](const HalfSpace& h) { return expand2D(h); });
        else if constexpr (std::is_same_v<T, RestoreModellingClippingVolume>)
          current = inherited;
        // Only modelling clipping steps get here.
      },
      element);
}

Traverser::Entry Traverser::entryOf(StructureId id, const Structure& s) noexcept {
  const TraversalStep* begin = s.steps().data();
  return {
      id, &s, begin, begin + s.steps().size(), s.elements().data(), s.stepMatrices().data(), s.executesStructures()};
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
}  // namespace

void Traverser::traverse(StructureId root, TraversalObserver& observer) {
  const Structure* rootStructure = store_.find(root);
  if (!rootStructure) return;
  const TraversalEvents wanted = observer.wantedEvents();
  if (has(wanted, TraversalEvents::ModellingFactors))
    walk<true>(root, *rootStructure, observer, wanted);
  else
    walk<false>(root, *rootStructure, observer, wanted);
  observer.endPosted(root);
}

template <bool Factors>
void Traverser::walk(StructureId root, const Structure& rootStructure, TraversalObserver& observer,
                     TraversalEvents wanted) {
  const bool wantElement = has(wanted, TraversalEvents::Elements);
  const bool wantPrimitive = has(wanted, TraversalEvents::Primitives);
  const bool wantExecute = has(wanted, TraversalEvents::Executes);
  const bool wantReturn = has(wanted, TraversalEvents::Returns);

  state_ = TraversalState{};
  volumes_.clear();
  state_.volumeArena_ = &volumes_;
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
    f.undoMark = undo_.mark();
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
  // The modelling factors (Factors only): EXECUTE pushes a level and return pops it; a local
  // transformation is appended to its level's factors, which a REPLACE first drops.
  std::uint64_t instances = 0;
  [[maybe_unused]] auto enterFactors = [&] { factors_.levels.push_back({++instances, {}, factors_.local.size()}); };
  [[maybe_unused]] auto leaveFactors = [&] {
    factors_.local.resize(factors_.levels.back().firstLocal);
    factors_.levels.pop_back();
  };
  [[maybe_unused]] auto noteLocal = [&](TraversalStep step, StructureId id, int k, const Element& e) {
    if (step.compose() == ComposeType::Replace) factors_.local.resize(factors_.levels.back().firstLocal);
    factors_.local.push_back({id, k, &e});
  };
  [[maybe_unused]] auto noteGlobal = [&](StructureId id, int k, const Element& e) {
    factors_.levels.back().global = {id, k, &e};
  };
  if constexpr (Factors) {
    factors_.levels.assign(1, ModellingLevel{});
    factors_.local.clear();
    state.factors_ = &factors_;
  }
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
  enter(*frame, entryOf(root, rootStructure));
  frame->inheritedVolume = {};
  levels[0] = PathLevel{root, 0, 0};
  const TraversalStep* begin = frame->begin;
  const TraversalStep* next = frame->next;
  const TraversalStep* end = frame->end;
  const Matrix4* matrices = frame->matrices;
  Entry lastChild;                                 // the structure executed last (see the EXECUTE case)
  constexpr std::size_t noMark = ~std::size_t{0};  // a leaf's undo mark before it sets anything
  // The 1-based number of the element whose step was just taken, and that element; computed
  // only where an observer, a child's path or an attribute needs them.
  auto number = [&] { return static_cast<int>(next - begin); };
  auto element = [&]() -> const Element& { return frame->elements[next - begin - 1]; };

  for (;;) {
    if (next == end) {
      if (depth == 0) return;
      // Return: the parent's matrices were never touched; point back at them and undo the
      // child's attributes.
      if (undo_.mark() > frame->undoMark) undoTo(frame->undoMark);
      L = frame->savedLocal;
      G = frame->savedGlobal;
      C = frame->savedComposite;
      if constexpr (Factors) leaveFactors();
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
        if (observer.stopped()) [[unlikely]]
          return;
      }
      continue;
    }
    const TraversalStep step = *next++;
    switch (step.kind) {
      case TraversalStep::Kind::LocalTransformation:
        setLocal(step, matrices, *frame);
        if constexpr (Factors) noteLocal(step, frame->id, number(), element());
        break;
      case TraversalStep::Kind::GlobalTransformation:
        setGlobal(step, matrices, *frame);
        if constexpr (Factors) noteGlobal(frame->id, number(), element());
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
        if constexpr (Factors) enterFactors();
        childFrame.inheritedVolume = state.volume_;
        if (wantExecute) {
          const TraversalContext context{frame->id, at, static_cast<int>(depth), path(depth)};
          publish();
          observer.execute(context, childId, state);
          if (observer.stopped()) [[unlikely]]
            return;  // stopped: traverse() calls endPosted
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
              if constexpr (Factors) noteLocal(leafStep, childId, k, leafElements[k - 1]);
              break;
            case TraversalStep::Kind::GlobalTransformation:
              setGlobal(leafStep, leafMatrices, childFrame);
              if constexpr (Factors) noteGlobal(childId, k, leafElements[k - 1]);
              break;
            case TraversalStep::Kind::Primitive:
              if (wantPrimitive) {
                levels[childDepth].element = k;
                const TraversalContext context{childId, k, static_cast<int>(childDepth), path(childDepth)};
                publish();
                observer.primitive(context, leafElements[k - 1], state);
                if (observer.stopped()) [[unlikely]]
                  return;
              }
              continue;
            case TraversalStep::Kind::Attribute:
              if (undoMark == noMark) undoMark = undo_.mark();
              depth_ = childDepth;
              applyAttribute(leafElements[k - 1]);
              break;
            case TraversalStep::Kind::ModellingClipping:
              if (undoMark == noMark) undoMark = undo_.mark();
              applyModellingClipping(leafElements[k - 1], *C, childFrame.inheritedVolume, true);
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
            if (observer.stopped()) [[unlikely]]
              return;
          }
        }
        if (undoMark != noMark) undoTo(undoMark);
        if constexpr (Factors) leaveFactors();
        L = savedLocal;
        G = savedGlobal;
        C = savedComposite;
        if (wantReturn) {
          const TraversalContext context{frame->id, at, static_cast<int>(depth), path(depth)};
          publish();
          observer.returned(context, childId, state);
          if (observer.stopped()) [[unlikely]]
            return;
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
          if (observer.stopped()) [[unlikely]]
            return;
        }
        continue;
      case TraversalStep::Kind::Attribute:
        depth_ = depth;  // for the undo log and the path level; kept out of EXECUTE and return
        applyAttribute(element());
        break;
      case TraversalStep::Kind::ModellingClipping:
        applyModellingClipping(element(), *C, frame->inheritedVolume, depth > 0);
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
      if (observer.stopped()) [[unlikely]]
        return;
    }
  }
}

void Traverser::traversePosted(const Workstation& ws, TraversalObserver& observer) {
  // Copy: an observer may not edit the store, but keep the walk independent of the list.
  const std::vector<PostedStructure> posted = ws.postedStructures().toVector();
  for (const PostedStructure& p : posted) {
    if (observer.stopped()) break;
    traverse(p.structure, observer);
  }
}

}  // namespace phigs
