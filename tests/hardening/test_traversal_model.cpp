// Model-based randomized testing of the traverser: random acyclic networks mixing every kind of
// transformation (3D and 2D, local with all compose types, global) with attributes, name sets,
// pick identifiers, labels and primitives are traversed by the real, iterative, save-what-
// changed `Traverser` and by a reference traverser written here the obvious way (recursion,
// the whole state list copied on EXECUTE, restored on return). Every observer call — kind,
// location, path and the complete state list — must be identical. Seeds are printed on failure;
// PHIGS_MODEL_SEED=k replays network k.
#include <phigs/compose.hpp>
#include <phigs/phigs.hpp>
#include <phigs/traverser.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace phigs;

namespace {

/// One observer call, with everything it was handed.
struct Event {
  std::string kind;
  StructureId structure{};
  int element = 0;
  int depth = 0;
  std::vector<PathLevel> path;
  StructureId child{};
  TraversalState state;
  bool operator==(const Event&) const = default;
};

class Recorder : public TraversalObserver {
 public:
  std::vector<Event> events;
  void beginPosted(StructureId root, const TraversalState& s) override {
    events.push_back({"begin", root, 0, 0, {}, {}, s});
  }
  void element(const TraversalContext& at, const Element&, const TraversalState& s) override {
    add("element", at, {}, s);
  }
  void primitive(const TraversalContext& at, const Element&, const TraversalState& s) override {
    add("primitive", at, {}, s);
  }
  void execute(const TraversalContext& at, StructureId child, const TraversalState& s) override {
    add("execute", at, child, s);
  }
  void returned(const TraversalContext& at, StructureId child, const TraversalState& s) override {
    add("return", at, child, s);
  }
  void add(std::string kind, const TraversalContext& at, StructureId child, const TraversalState& s) {
    events.push_back({std::move(kind), at.structure, at.element, at.depth,
                      std::vector<PathLevel>(at.path.begin(), at.path.end()), child, s});
  }
};

/// The reference traverser: recursive, copies the whole state list on EXECUTE.
struct ReferenceTraverser {
  const StructureStore& store;
  Recorder& out;
  std::vector<PathLevel> path;

  void traverse(StructureId root) {
    TraversalState state;
    out.beginPosted(root, state);
    path = {PathLevel{root, 0, 0}};
    Matrices m;
    walk(root, state, 0, m);
  }

  void emit(const std::string& kind, StructureId s, int n, int depth, StructureId child, const TraversalState& state) {
    out.events.push_back({kind, s, n, depth, path, child, state});
  }

  /// The reference keeps L, G and C as plain values and copies them into each state it emits.
  struct Matrices {
    Matrix4 local{1.0}, global{1.0}, composite{1.0};
  };
  void emit(const std::string& kind, StructureId s, int n, int depth, StructureId child, TraversalState state,
            const Matrices& m) {
    state.setTransformations(m.local, m.global, m.composite);
    emit(kind, s, n, depth, child, state);
  }

  void walk(StructureId id, TraversalState& state, int depth, Matrices& m) {
    const auto& elements = store.find(id)->elements();
    for (std::size_t i = 0; i < elements.size(); ++i) {
      const int n = static_cast<int>(i) + 1;
      const Element& e = elements[i];
      path.back().element = n;
      if (const auto* x = std::get_if<ExecuteStructure>(&e)) {
        path.back().pickIdentifier = state.pickIdentifier;
        TraversalState child = state;  // inherits everything
        Matrices childMatrices{Matrix4(1.0), m.composite, m.composite};
        emit("execute", id, n, depth, x->structure, child, childMatrices);
        path.push_back(PathLevel{x->structure, 0, child.pickIdentifier});
        walk(x->structure, child, depth + 1, childMatrices);
        path.pop_back();
        path.back().pickIdentifier = state.pickIdentifier;
        emit("return", id, n, depth, x->structure, state, m);  // the parent's state, untouched
        continue;
      }
      std::visit(
          [&](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, SetLocalTransformation3>) {
              m.local = composeLocalTransformation(m.local, v.matrix, v.compose);
            } else if constexpr (std::is_same_v<T, SetLocalTransformation>) {
              m.local = composeLocalTransformation(m.local, expand2D(v.matrix), v.compose);
            } else if constexpr (std::is_same_v<T, SetGlobalTransformation3>) {
              m.global = v.matrix;
            } else if constexpr (std::is_same_v<T, SetGlobalTransformation>) {
              m.global = expand2D(v.matrix);
            } else if constexpr (std::is_same_v<T, SetPolylineColourIndex>) {
              state.polylineColourIndex = v.index;
            } else if constexpr (std::is_same_v<T, SetLinewidthScaleFactor>) {
              state.linewidthScaleFactor = v.factor;
            } else if constexpr (std::is_same_v<T, SetInteriorStyle>) {
              state.interiorStyle = v.style;
            } else if constexpr (std::is_same_v<T, SetCharacterUpVector>) {
              state.characterUpVector = v.up;
            } else if constexpr (std::is_same_v<T, AddNamesToSet>) {
              for (int name : v.names) state.nameSet.insert(name);
            } else if constexpr (std::is_same_v<T, RemoveNamesFromSet>) {
              for (int name : v.names) state.nameSet.erase(name);
            } else if constexpr (std::is_same_v<T, SetPickIdentifier>) {
              state.pickIdentifier = v.pickIdentifier;
            } else if constexpr (std::is_same_v<T, SetViewIndex>) {
              state.viewIndex = v.viewIndex;
            } else if constexpr (std::is_same_v<T, SetIndividualAsf>) {
              state.aspectSourceFlags[static_cast<std::size_t>(v.aspect)] = v.flag;
            } else if constexpr (std::is_same_v<T, SetPolylineIndex>) {
              state.polylineIndex = v.index;
            }
          },
          e);
      m.composite = m.global * m.local;
      path.back().pickIdentifier = state.pickIdentifier;  // the one current after the element
      if (isOutputPrimitive(typeOf(e))) {
        emit("primitive", id, n, depth, {}, state, m);
      } else {
        emit("element", id, n, depth, {}, state, m);
      }
    }
  }
};

/// A random acyclic network: structure k only executes structures with larger identifiers.
void buildRandomNetwork(Phigs& phigs, std::mt19937& random) {
  auto pick = [&](int low, int high) { return std::uniform_int_distribution<int>(low, high)(random); };
  auto number = [&] { return pick(-8, 8) * 0.25; };
  auto matrix = [&] {
    Matrix4 m = rotateZ(number()) * rotateX(number());
    entry(m, 0, 3) = number();
    entry(m, 1, 3) = number();
    if (pick(0, 4) == 0) entry(m, 3, 0) = 0.125;  // a projective entry now and then
    return m;
  };
  const int structures = pick(2, 7);
  for (int id = 1; id <= structures; ++id) {
    phigs.openStructure(StructureId{id});
    const int elements = pick(0, 9);
    for (int k = 0; k < elements; ++k) {
      const auto compose = static_cast<ComposeType>(pick(0, 2));
      switch (pick(0, 16)) {
        case 0:
          phigs.setLocalTransformation3(matrix(), compose);
          break;
        case 1:
          phigs.setLocalTransformation(rotate(number()), compose);
          break;
        case 2:
          phigs.setGlobalTransformation3(matrix());
          break;
        case 3:
          phigs.setGlobalTransformation(translate(Vector2(number(), number())));
          break;
        case 4:
        case 5:
          if (id < structures) phigs.executeStructure(StructureId{pick(id + 1, structures)});
          break;
        case 6:
          phigs.setPolylineColourIndex(pick(0, 5));
          break;
        case 7:
          phigs.setLinewidthScaleFactor(number());
          break;
        case 8:
          phigs.setInteriorStyle(static_cast<InteriorStyle>(pick(0, 4)));
          break;
        case 9:
          phigs.setCharacterUpVector(Vector2(number(), 1.0));
          break;
        case 10:
          phigs.addNamesToSet({pick(0, 5), pick(0, 5)});
          break;
        case 11:
          phigs.removeNamesFromSet({pick(0, 5)});
          break;
        case 12:
          phigs.setPickIdentifier(pick(0, 9));
          break;
        case 13:
          phigs.label(pick(1, 3));
          break;
        case 14:
          phigs.setIndividualAsf(static_cast<Aspect>(pick(0, 17)), static_cast<AspectSourceFlag>(pick(0, 1)));
          break;
        case 15:
          phigs.setPolylineIndex(pick(1, 4));
          break;
        default:
          phigs.polyline3({Point3(number(), 0, 0), Point3(0, number(), 0)});
          break;
      }
    }
    phigs.closeStructure();
  }
}

}  // namespace

namespace {
/// The first difference between two event lists, or an empty string.
std::string firstDifference(const std::vector<Event>& actual, const std::vector<Event>& expected) {
  for (std::size_t i = 0; i < std::max(actual.size(), expected.size()); ++i) {
    if (i >= actual.size()) return "traverser stopped early at event " + std::to_string(i);
    if (i >= expected.size()) return "traverser produced extra event " + std::to_string(i);
    if (!(actual[i] == expected[i])) {
      const Event& a = actual[i];
      const Event& e = expected[i];
      std::ostringstream out;
      out << "event " << i << ": traverser " << a.kind << " at " << toInt(a.structure) << ":" << a.element
          << ", reference " << e.kind << " at " << toInt(e.structure) << ":" << e.element
          << (a.path == e.path ? "" : " (paths differ)") << (a.state == e.state ? "" : " (states differ)");
      return out.str();
    }
  }
  return {};
}
}  // namespace

TEST(TraversalModel, RandomNetworksTraverseExactlyLikeTheRecursiveCopyingReference) {
  const char* replay = std::getenv("PHIGS_MODEL_SEED");
  const unsigned first = replay ? static_cast<unsigned>(std::atoi(replay)) : 1u;
  const unsigned count = replay ? 1u : 1500u;
  std::size_t events = 0;
  for (unsigned seed = first; seed < first + count; ++seed) {
    std::mt19937 random(seed);
    Phigs phigs;
    phigs.setErrorHandler([](ErrorCode, std::string_view) {});
    buildRandomNetwork(phigs, random);
    // One traverser for several roots: its frames are reused from one traversal to the next.
    Traverser traverser(phigs.store());
    for (const int root : {1, 2, 1}) {
      if (!phigs.store().exists(StructureId{root})) continue;
      Recorder actual, expected;
      traverser.traverse(StructureId{root}, actual);
      ReferenceTraverser{phigs.store(), expected, {}}.traverse(StructureId{root});
      events += expected.events.size();
      ASSERT_EQ(firstDifference(actual.events, expected.events), "")
          << "seed " << seed << " (replay: PHIGS_MODEL_SEED=" << seed << "), root " << root;
    }
  }
  EXPECT_GT(events, count * 10u);  // the networks are not trivially empty
}
