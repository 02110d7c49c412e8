// Model-based randomized testing of the PHIGS editing model: thousands of random sequences of
// editing functions run against `Phigs` and against a small reference model written here the
// obvious way (plain maps and vectors, no bookkeeping), compared after every step: returned
// error, structure identifiers, every element, the open structure, the element pointer, the
// edit mode and the store's reference graph.
//
// Each sequence is seeded by its number. A failure names the seed and the steps that led to it;
// PHIGS_MODEL_SEED=k replays sequence k alone, PHIGS_MODEL_SEQUENCES=n runs n sequences.
#include "../core/structure_steps_check.hpp"

#include <phigs/phigs.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace phigs;

namespace {

/// The reference model: the PHIGS state list and a structure store as a sorted map.
struct Model {
  std::map<int, std::vector<Element>> structures;
  std::optional<int> open;
  int ep = 0;
  EditMode mode = EditMode::Insert;

  int size() const { return static_cast<int>(structures.at(*open).size()); }

  static std::vector<int> targetsOf(const std::vector<Element>& elements) {
    std::vector<int> out;
    for (const Element& e : elements)
      if (const auto* x = std::get_if<ExecuteStructure>(&e)) out.push_back(toInt(x->structure));
    return out;
  }

  /// True when the EXECUTE graph of `s` has a cycle (plain depth-first search with colours).
  static bool cyclic(const std::map<int, std::vector<Element>>& s) {
    std::map<int, int> colour;  // 0 new, 1 on the stack, 2 done
    std::function<bool(int)> visit = [&](int id) {
      colour[id] = 1;
      const auto it = s.find(id);
      if (it != s.end())
        for (int t : targetsOf(it->second)) {
          if (colour[t] == 1) return true;
          if (colour[t] == 0 && visit(t)) return true;
        }
      colour[id] = 2;
      return false;
    };
    for (const auto& [id, elements] : s)
      if (colour[id] == 0 && visit(id)) return true;
    return false;
  }

  bool referenced(int id) const {
    for (const auto& [sid, elements] : structures)
      for (int t : targetsOf(elements))
        if (t == id) return true;
    return false;
  }

  std::set<int> parentsOf(int id) const {
    std::set<int> out;
    for (const auto& [sid, elements] : structures)
      for (int t : targetsOf(elements))
        if (t == id) out.insert(sid);
    return out;
  }

  /// Label `label` searched forward from element `after` + 1; 0 when absent.
  int findLabel(int label, int after) const {
    const auto& elements = structures.at(*open);
    for (int i = after + 1; i <= static_cast<int>(elements.size()); ++i) {
      const auto* l = std::get_if<Label>(&elements[static_cast<std::size_t>(i - 1)]);
      if (l && l->label == label) return i;
    }
    return 0;
  }

  // ---- editing functions, written from ISO 9592-1's editing rules (docs/phigs-mapping.md) ----

  ErrorCode openStructure(int id) {
    if (open) return ErrorCode::RequiresStructureClosed;
    structures[id];
    open = id;
    ep = size();
    return ErrorCode::None;
  }
  ErrorCode closeStructure() {
    if (!open) return ErrorCode::RequiresStructureOpen;
    open.reset();
    ep = 0;
    return ErrorCode::None;
  }
  ErrorCode setElementPointer(int n) {
    if (!open) return ErrorCode::RequiresStructureOpen;
    ep = std::clamp(n, 0, size());
    return ErrorCode::None;
  }
  ErrorCode offsetElementPointer(int offset) {
    if (!open) return ErrorCode::RequiresStructureOpen;
    ep = std::clamp(ep + offset, 0, size());
    return ErrorCode::None;
  }
  ErrorCode setElementPointerAtLabel(int label) {
    if (!open) return ErrorCode::RequiresStructureOpen;
    const int found = findLabel(label, ep);
    if (!found) return ErrorCode::LabelNotFound;
    ep = found;
    return ErrorCode::None;
  }
  ErrorCode deleteElement() {
    if (!open) return ErrorCode::RequiresStructureOpen;
    if (ep == 0) return ErrorCode::None;
    auto& elements = structures[*open];
    elements.erase(elements.begin() + (ep - 1));
    --ep;
    return ErrorCode::None;
  }
  ErrorCode deleteElementRange(int a, int b) {
    if (!open) return ErrorCode::RequiresStructureOpen;
    const int n = size();
    int low = std::min(a, b), high = std::max(a, b);
    if (n == 0 || high < 1) return ErrorCode::None;  // nothing deleted, EP unchanged
    low = std::clamp(low, 1, n);
    high = std::clamp(high, 1, n);
    auto& elements = structures[*open];
    elements.erase(elements.begin() + (low - 1), elements.begin() + high);
    ep = low - 1;
    return ErrorCode::None;
  }
  ErrorCode deleteElementsBetweenLabels(int label1, int label2) {
    if (!open) return ErrorCode::RequiresStructureOpen;
    const int first = findLabel(label1, ep);
    const int second = first ? findLabel(label2, first) : 0;
    if (!first || !second) return ErrorCode::LabelsNotFound;
    auto& elements = structures[*open];
    elements.erase(elements.begin() + first, elements.begin() + (second - 1));
    ep = first;
    return ErrorCode::None;
  }
  ErrorCode emptyStructure(int id) {
    structures[id].clear();
    if (open == id) ep = 0;
    return ErrorCode::None;
  }
  void removeStructure(int id) {
    if (!structures.contains(id)) return;
    const int epBefore = ep;
    for (auto& [sid, elements] : structures) {
      std::vector<Element> kept;
      for (std::size_t i = 0; i < elements.size(); ++i) {
        const auto* x = std::get_if<ExecuteStructure>(&elements[i]);
        if (x && toInt(x->structure) == id) {
          if (open == sid && static_cast<int>(i) + 1 <= epBefore) --ep;  // keeps designating its element
          continue;
        }
        kept.push_back(elements[i]);
      }
      elements = kept;
    }
    if (open == id) {
      structures[id].clear();
      ep = 0;
    } else {
      structures.erase(id);
    }
  }
  ErrorCode deleteStructure(int id) {
    removeStructure(id);
    return ErrorCode::None;
  }
  ErrorCode deleteStructureNetwork(int root, ReferenceFlag flag) {
    if (!structures.contains(root)) return ErrorCode::None;
    std::set<int> network{root};
    std::vector<int> stack{root};
    while (!stack.empty()) {
      const int id = stack.back();
      stack.pop_back();
      for (int t : targetsOf(structures.at(id)))
        if (network.insert(t).second) stack.push_back(t);
    }
    std::set<int> doomed = network;
    if (flag == ReferenceFlag::Keep) {
      for (bool again = true; again;) {
        again = false;
        for (int id : std::set<int>(doomed)) {
          if (id == root) continue;
          for (int parent : parentsOf(id))
            if (!doomed.contains(parent)) {
              doomed.erase(id);
              again = true;
              break;
            }
        }
      }
    }
    for (int id : doomed) removeStructure(id);
    return ErrorCode::None;
  }
  ErrorCode copyAllElementsFromStructure(int id) {
    if (!open) return ErrorCode::RequiresStructureOpen;
    const auto it = structures.find(id);
    if (it == structures.end() || it->second.empty()) return ErrorCode::None;
    auto next = structures;
    const std::vector<Element> copies = it->second;
    auto& elements = next[*open];
    elements.insert(elements.begin() + ep, copies.begin(), copies.end());
    if (cyclic(next)) return ErrorCode::NetworkWouldBeCyclic;
    structures = next;
    ep += static_cast<int>(copies.size());
    return ErrorCode::None;
  }
  ErrorCode changeStructureIdentifier(int orig, int res) {
    if (orig == res) {
      structures[res];
      return ErrorCode::None;
    }
    const bool existed = structures.contains(orig);
    Model next = *this;
    next.structures[res] = existed ? next.structures[orig] : std::vector<Element>{};
    if (existed) next.structures[orig].clear();
    if (cyclic(next.structures)) return ErrorCode::NetworkWouldBeCyclic;
    if (existed) {
      if (next.open == orig)
        next.ep = 0;
      else if (!next.referenced(orig))
        next.structures.erase(orig);  // no workstations here, so never posted
    }
    if (next.open == res) next.ep = next.size();
    *this = next;
    return ErrorCode::None;
  }
  static void redirect(std::map<int, std::vector<Element>>& s, int from, int to) {
    for (auto& [sid, elements] : s)
      for (Element& e : elements)
        if (auto* x = std::get_if<ExecuteStructure>(&e); x && toInt(x->structure) == from)
          x->structure = StructureId{to};
  }
  ErrorCode changeStructureReferences(int orig, int res) {
    if (orig == res || !referenced(orig)) return ErrorCode::None;
    auto next = structures;
    redirect(next, orig, res);
    next[res];
    if (cyclic(next)) return ErrorCode::NetworkWouldBeCyclic;
    structures = next;
    return ErrorCode::None;
  }
  ErrorCode changeStructureIdentifierAndReferences(int orig, int res) {
    if (orig == res) {
      structures[res];
      return ErrorCode::None;
    }
    const bool existed = structures.contains(orig);
    Model next = *this;
    next.structures[res] = existed ? next.structures[orig] : std::vector<Element>{};
    if (existed) {
      next.structures[orig].clear();
      redirect(next.structures, orig, res);
    }
    if (cyclic(next.structures)) return ErrorCode::NetworkWouldBeCyclic;
    if (existed) {
      if (next.open == orig)
        next.ep = 0;
      else
        next.structures.erase(orig);
    }
    if (next.open == res) next.ep = next.size();
    *this = next;
    return ErrorCode::None;
  }
  ErrorCode addElement(const Element& e) {
    if (!open) return ErrorCode::RequiresStructureOpen;
    if (const auto* c = std::get_if<SetPolylineColourIndex>(&e); c && c->index < 0)
      return ErrorCode::ColourIndexInvalid;
    const bool insert = mode == EditMode::Insert || ep == 0;
    auto place = [&](std::map<int, std::vector<Element>>& s) {
      auto& elements = s[*open];
      if (insert)
        elements.insert(elements.begin() + ep, e);
      else
        elements[static_cast<std::size_t>(ep - 1)] = e;
    };
    if (const auto* x = std::get_if<ExecuteStructure>(&e)) {
      auto next = structures;  // only an EXECUTE can close a cycle: try it on a copy
      place(next);
      next[toInt(x->structure)];
      if (cyclic(next)) return ErrorCode::NetworkWouldBeCyclic;
      structures = std::move(next);
    } else {
      place(structures);
    }
    if (insert) ++ep;
    return ErrorCode::None;
  }
};

/// Applies one random editing function to both; returns its description.
class Step {
 public:
  explicit Step(std::mt19937& random) : random_(random) {}

  std::string run(Phigs& phigs, Model& model, ErrorCode& actual, ErrorCode& expected) {
    const int id = pick(1, 6), other = pick(1, 6), label = pick(1, 3), label2 = pick(1, 3);
    const int a = pick(-2, 12), b = pick(-2, 12);
    std::ostringstream what;
    auto both = [&](ErrorCode x, ErrorCode y) {
      actual = x;
      expected = y;
    };
    switch (pick(0, 22)) {
      case 0:
      case 1:
        what << "OPEN STRUCTURE (" << id << ")";
        both(phigs.openStructure(StructureId{id}), model.openStructure(id));
        break;
      case 2:
        what << "CLOSE STRUCTURE";
        both(phigs.closeStructure(), model.closeStructure());
        break;
      case 3: {
        const EditMode mode = pick(0, 1) ? EditMode::Replace : EditMode::Insert;
        what << "SET EDIT MODE (" << static_cast<int>(mode) << ")";
        actual = phigs.setEditMode(mode);
        model.mode = mode;
        expected = ErrorCode::None;
        break;
      }
      case 4:
        what << "SET ELEMENT POINTER (" << a << ")";
        both(phigs.setElementPointer(a), model.setElementPointer(a));
        break;
      case 5:
        what << "OFFSET ELEMENT POINTER (" << a - 5 << ")";
        both(phigs.offsetElementPointer(a - 5), model.offsetElementPointer(a - 5));
        break;
      case 6:
        what << "SET ELEMENT POINTER AT LABEL (" << label << ")";
        both(phigs.setElementPointerAtLabel(label), model.setElementPointerAtLabel(label));
        break;
      case 7:
        what << "DELETE ELEMENT";
        both(phigs.deleteElement(), model.deleteElement());
        break;
      case 8:
        what << "DELETE ELEMENT RANGE (" << a << ", " << b << ")";
        both(phigs.deleteElementRange(a, b), model.deleteElementRange(a, b));
        break;
      case 9:
        what << "DELETE ELEMENTS BETWEEN LABELS (" << label << ", " << label2 << ")";
        both(phigs.deleteElementsBetweenLabels(label, label2), model.deleteElementsBetweenLabels(label, label2));
        break;
      case 10:
        what << "EMPTY STRUCTURE (" << id << ")";
        both(phigs.emptyStructure(StructureId{id}), model.emptyStructure(id));
        break;
      case 11:
        what << "DELETE STRUCTURE (" << id << ")";
        both(phigs.deleteStructure(StructureId{id}), model.deleteStructure(id));
        break;
      case 12: {
        const ReferenceFlag flag = pick(0, 1) ? ReferenceFlag::Keep : ReferenceFlag::Delete;
        what << "DELETE STRUCTURE NETWORK (" << id << ", " << static_cast<int>(flag) << ")";
        both(phigs.deleteStructureNetwork(StructureId{id}, flag), model.deleteStructureNetwork(id, flag));
        break;
      }
      case 13:
        what << "COPY ALL ELEMENTS FROM STRUCTURE (" << id << ")";
        both(phigs.copyAllElementsFromStructure(StructureId{id}), model.copyAllElementsFromStructure(id));
        break;
      case 14:
        what << "CHANGE STRUCTURE IDENTIFIER (" << id << ", " << other << ")";
        both(phigs.changeStructureIdentifier(StructureId{id}, StructureId{other}),
             model.changeStructureIdentifier(id, other));
        break;
      case 15:
        what << "CHANGE STRUCTURE REFERENCES (" << id << ", " << other << ")";
        both(phigs.changeStructureReferences(StructureId{id}, StructureId{other}),
             model.changeStructureReferences(id, other));
        break;
      case 16:
        what << "CHANGE STRUCTURE IDENTIFIER AND REFERENCES (" << id << ", " << other << ")";
        both(phigs.changeStructureIdentifierAndReferences(StructureId{id}, StructureId{other}),
             model.changeStructureIdentifierAndReferences(id, other));
        break;
      case 17:
      case 18:
        what << "EXECUTE STRUCTURE (" << id << ")";
        both(phigs.executeStructure(StructureId{id}), model.addElement(ExecuteStructure{StructureId{id}}));
        break;
      case 19:
      case 20:
        what << "LABEL (" << label << ")";
        both(phigs.label(label), model.addElement(Label{label}));
        break;
      case 21:
        what << "SET POLYLINE COLOUR INDEX (" << a - 1 << ")";
        both(phigs.setPolylineColourIndex(a - 1), model.addElement(SetPolylineColourIndex{a - 1}));
        break;
      default: {
        const std::vector<Point3> points{{double(a), 0, 0}, {0, double(b), 1}};
        what << "POLYLINE 3 ((" << a << ",0,0), (0," << b << ",1))";
        both(phigs.polyline3(points), model.addElement(Polyline3{points}));
        break;
      }
    }
    return what.str();
  }

 private:
  int pick(int low, int high) { return std::uniform_int_distribution<int>(low, high)(random_); }
  std::mt19937& random_;
};

/// Everything observable of the session, compared with the model; empty when equal.
std::string difference(const Phigs& phigs, const Model& model) {
  std::ostringstream out;
  std::vector<StructureId> expectedIds;
  for (const auto& [id, elements] : model.structures) expectedIds.push_back(StructureId{id});
  if (phigs.inquireStructureIdentifiers() != expectedIds) {
    out << "structure identifiers differ: phigs has";
    for (StructureId id : phigs.inquireStructureIdentifiers()) out << ' ' << toInt(id);
    out << ", model has";
    for (StructureId id : expectedIds) out << ' ' << toInt(id);
    return out.str();
  }
  for (const auto& [id, elements] : model.structures) {
    const Structure* s = phigs.store().find(StructureId{id});
    if (s->elements() != elements)
      out << "structure " << id << ": " << s->size() << " elements, model " << elements.size()
          << " (or different content)\n";
    if (const std::string steps = test_support::stepsMismatch(*s); !steps.empty())
      out << "structure " << id << ": traversal steps out of step: " << steps << '\n';
    std::vector<StructureId> expectedParents;
    for (int p : model.parentsOf(id)) expectedParents.push_back(StructureId{p});
    if (phigs.store().parents(StructureId{id}) != expectedParents)
      out << "structure " << id << ": reference bookkeeping (parents) differs\n";
  }
  const auto open = phigs.inquireOpenStructure();
  if ((open ? std::optional<int>(toInt(*open)) : std::nullopt) != model.open) out << "open structure differs\n";
  const auto ep = phigs.inquireElementPointer();
  if (model.open && ep.value != model.ep) out << "element pointer " << ep.value << ", model " << model.ep << '\n';
  if (!model.open && ep.error != ErrorCode::RequiresStructureOpen) out << "EP inquiry without open structure\n";
  if (phigs.inquireEditMode() != model.mode) out << "edit mode differs\n";
  return out.str();
}

int environmentNumber(const char* name, int fallback) {
  const char* value = std::getenv(name);
  return value ? std::atoi(value) : fallback;
}

/// Runs sequence `seed`; returns the failure report, or an empty string.
std::string runSequence(unsigned seed, int steps) {
  std::mt19937 random(seed);
  Phigs phigs;
  phigs.setErrorHandler([](ErrorCode, std::string_view) {});
  Model model;
  Step step(random);
  std::vector<std::string> log;
  for (int i = 0; i < steps; ++i) {
    ErrorCode actual{}, expected{};
    log.push_back(step.run(phigs, model, actual, expected));
    std::string problem;
    if (actual != expected)
      problem = "returned " + std::to_string(static_cast<int>(actual)) + ", model " +
                std::to_string(static_cast<int>(expected)) + "\n";
    problem += difference(phigs, model);
    if (!problem.empty()) {
      std::ostringstream report;
      report << "seed " << seed << " (replay: PHIGS_MODEL_SEED=" << seed << "), step " << i + 1 << ":\n";
      for (const std::string& line : log) report << "  " << line << '\n';
      report << problem;
      return report.str();
    }
  }
  return {};
}

}  // namespace

TEST(EditingModel, RandomEditingSequencesMatchTheReferenceModelStepByStep) {
  const int steps = 100;
  const int replay = environmentNumber("PHIGS_MODEL_SEED", 0);
  const int sequences = replay ? 1 : environmentNumber("PHIGS_MODEL_SEQUENCES", 2000);
  const unsigned first = replay ? static_cast<unsigned>(replay) : 1u;
  std::cout << "editing model: seeds " << first << ".." << first + static_cast<unsigned>(sequences) - 1 << ", " << steps
            << " steps each\n";
  for (unsigned seed = first; seed < first + static_cast<unsigned>(sequences); ++seed) {
    const std::string failure = runSequence(seed, steps);
    ASSERT_EQ(failure, "");
  }
}

TEST(EditingModel, TheReferenceModelDetectsACycleThroughChangeStructureReferences) {
  // Guards the model itself: 1 executes 2, 3 executes 1; redirecting references to 2 onto 3
  // would make 1 → 3 → 1.
  Model model;
  model.openStructure(1);
  model.addElement(ExecuteStructure{StructureId{2}});
  model.closeStructure();
  model.openStructure(3);
  model.addElement(ExecuteStructure{StructureId{1}});
  model.closeStructure();
  const auto before = model.structures;
  EXPECT_EQ(model.changeStructureReferences(2, 3), ErrorCode::NetworkWouldBeCyclic);
  EXPECT_EQ(model.structures, before);
}
