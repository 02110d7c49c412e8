// Model-based randomized testing of the workstations' posted lists: random sequences of POST
// (new and re-POST with another or the same priority), UNPOST, UNPOST ALL, DELETE STRUCTURE,
// DELETE ALL STRUCTURES, CHANGE STRUCTURE REFERENCES and CHANGE STRUCTURE IDENTIFIER (AND
// REFERENCES) on two workstations, run against `Phigs` and against a reference model written
// the obvious way (a vector in traversal order, linear scans), compared after every step:
// the posted list in traversal order (structure and priority), `isPosted` and the set of
// workstations a structure is posted to.
//
// Sequence k is seeded by k. A failure names the seed and the steps that led to it;
// PHIGS_POSTING_SEED=k replays sequence k alone.
#include <phigs/phigs.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace phigs;

namespace {

struct Posting {
  int structure;
  double priority;
  bool operator==(const Posting&) const = default;
};

/// The reference: each workstation's postings in traversal order, edited by linear scans.
struct Model {
  std::map<int, std::vector<Posting>> posted;  // by workstation

  static void erase(std::vector<Posting>& list, int id) {
    std::erase_if(list, [id](const Posting& p) { return p.structure == id; });
  }
  static bool contains(const std::vector<Posting>& list, int id) {
    return std::any_of(list.begin(), list.end(), [id](const Posting& p) { return p.structure == id; });
  }
  void post(int ws, int id, double priority) {
    auto& list = posted[ws];
    erase(list, id);
    // After every posting of lower or equal priority: the newest is traversed last among equals.
    auto at = list.begin();
    while (at != list.end() && at->priority <= priority) ++at;
    list.insert(at, Posting{id, priority});
  }
  void unpostEverywhere(int id) {
    for (auto& [ws, list] : posted) erase(list, id);
  }
  /// CHANGE STRUCTURE REFERENCES / ... IDENTIFIER AND REFERENCES: the result takes over the
  /// original's priority and place unless it is posted itself (then it keeps its own).
  void movePostings(int from, int to) {
    for (auto& [ws, list] : posted) {
      if (!contains(list, from)) continue;
      if (contains(list, to)) {
        erase(list, from);
      } else {
        for (Posting& p : list)
          if (p.structure == from) p.structure = to;
      }
    }
  }
};

std::vector<Posting> actualPostings(const Phigs& ph, WorkstationId ws) {
  std::vector<Posting> out;
  for (const PostedStructure& p : ph.workstation(ws)->postedStructures())
    out.push_back({toInt(p.structure), p.priority});
  return out;
}

/// Runs sequence `seed` of `steps` steps over structures 1..`ids`; returns "" or the failure.
std::string runSequence(unsigned seed, int steps, int ids) {
  std::mt19937 rng(seed);
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  // Few distinct priorities, so that ties (decided by posting order) are the common case.
  static constexpr double priorities[] = {0.0, 0.25, 0.5, 0.5, 0.75, 1.0};
  auto priority = [&] {
    return uniform(0, 7) == 0 ? std::uniform_real_distribution<double>(0, 1)(rng) : priorities[uniform(0, 5)];
  };

  Phigs ph;
  ph.setErrorHandler([](ErrorCode, std::string_view) {});
  ph.registerWorkstationType(
      "test", [](WorkstationId id, const std::string&) { return std::make_unique<Workstation>(id, "test"); });
  const int workstations[] = {1, 2};
  for (int ws : workstations) ph.openWorkstation(WorkstationId{ws}, "test");
  Model model;
  for (int ws : workstations) model.posted[ws];

  std::ostringstream log;
  for (int step = 0; step < steps; ++step) {
    const int ws = workstations[uniform(0, 1)];
    const WorkstationId w{ws};
    const int id = uniform(1, ids);
    const int other = uniform(1, ids);
    const int kind = uniform(0, 99);
    if (kind < 45) {
      const double p = priority();
      log << "POST STRUCTURE (" << ws << ", " << id << ", " << p << ")\n";
      ph.postStructure(w, StructureId{id}, p);
      model.post(ws, id, p);
    } else if (kind < 55) {  // re-POST of something posted, often with the same priority
      const auto& list = model.posted[ws];
      if (list.empty()) continue;
      const Posting& old = list[static_cast<std::size_t>(uniform(0, static_cast<int>(list.size()) - 1))];
      const int again = old.structure;
      const double p = uniform(0, 1) ? old.priority : priority();
      log << "POST STRUCTURE (" << ws << ", " << again << ", " << p << ")  // again\n";
      ph.postStructure(w, StructureId{again}, p);
      model.post(ws, again, p);
    } else if (kind < 80) {
      log << "UNPOST STRUCTURE (" << ws << ", " << id << ")\n";
      ph.unpostStructure(w, StructureId{id});
      Model::erase(model.posted[ws], id);
    } else if (kind < 86) {
      log << "DELETE STRUCTURE (" << id << ")\n";
      ph.deleteStructure(StructureId{id});
      model.unpostEverywhere(id);
    } else if (kind < 91) {
      log << "CHANGE STRUCTURE REFERENCES (" << id << ", " << other << ")\n";
      ph.changeStructureReferences(StructureId{id}, StructureId{other});
      if (id != other) model.movePostings(id, other);
    } else if (kind < 96) {
      log << "CHANGE STRUCTURE IDENTIFIER AND REFERENCES (" << id << ", " << other << ")\n";
      ph.changeStructureIdentifierAndReferences(StructureId{id}, StructureId{other});
      if (id != other) model.movePostings(id, other);
    } else if (kind < 98) {
      log << "CHANGE STRUCTURE IDENTIFIER (" << id << ", " << other << ")  // postings stay\n";
      ph.changeStructureIdentifier(StructureId{id}, StructureId{other});
    } else if (kind < 99) {
      log << "UNPOST ALL STRUCTURES (" << ws << ")\n";
      ph.unpostAllStructures(w);
      model.posted[ws].clear();
    } else {
      if (uniform(0, 9)) continue;  // rare: it empties everything
      log << "DELETE ALL STRUCTURES\n";
      ph.deleteAllStructures();
      for (auto& [k, list] : model.posted) list.clear();
    }

    for (int k : workstations) {
      const WorkstationId kw{k};
      const std::vector<Posting>& expected = model.posted[k];
      if (actualPostings(ph, kw) != expected || ph.inquirePostedStructures(kw).value.size() != expected.size())
        return "posted list of workstation " + std::to_string(k) + " differs after step " + std::to_string(step) +
               " of sequence " + std::to_string(seed) + ":\n" + log.str();
      for (const Posting& p : expected)
        if (!ph.workstation(kw)->isPosted(StructureId{p.structure}))
          return "isPosted(" + std::to_string(p.structure) + ") false after step " + std::to_string(step) +
                 " of sequence " + std::to_string(seed) + ":\n" + log.str();
    }
    // The set of workstations to which the touched structures are posted.
    for (int s : {id, other}) {
      std::vector<WorkstationId> expected;
      for (int k : workstations)
        if (Model::contains(model.posted[k], s)) expected.push_back(WorkstationId{k});
      const auto inquired = ph.inquireSetOfWorkstationsToWhichPosted(StructureId{s});
      if (inquired.error == ErrorCode::None ? inquired.value != expected : !expected.empty())
        return "set of workstations of structure " + std::to_string(s) + " differs after step " + std::to_string(step) +
               " of sequence " + std::to_string(seed) + ":\n" + log.str();
    }
  }
  return "";
}

}  // namespace

TEST(PostingModel, RandomPostUnpostAndRenameSequencesKeepTheReferenceOrder) {
  if (const char* seed = std::getenv("PHIGS_POSTING_SEED")) {
    const std::string failure = runSequence(static_cast<unsigned>(std::atoi(seed)), 400, 30);
    EXPECT_EQ(failure, "");
    return;
  }
  for (unsigned seed = 0; seed < 300; ++seed) {
    const std::string failure = runSequence(seed, 400, 30);
    ASSERT_EQ(failure, "");
  }
}

TEST(PostingModel, ManyStructuresPostedAndUnpostedKeepTheReferenceOrder) {
  // Thousands of postings at once, mostly ties: a long run over a large identifier range.
  for (unsigned seed = 1000; seed < 1003; ++seed) {
    const std::string failure = runSequence(seed, 6000, 3000);
    ASSERT_EQ(failure, "");
  }
}
