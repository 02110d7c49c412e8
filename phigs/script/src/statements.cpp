// The statement table: one entry per PHIGS function, in the order of phigs.hpp.
#include <phigs/script/statements.hpp>

#include "animation_statements.hpp"
#include "case_folding.hpp"

#include <phigs/files/file_lock.hpp>
#include <phigs/files/input_file.hpp>
#include <phigs/script/archive.hpp>
#include <phigs/script/archive_file.hpp>
#include <phigs/script/element_statements.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>
#include <cstdint>
#include <ostream>

namespace phigs::script {

namespace {

using Args = std::vector<Expr>;

StructureId structureId(const Interpreter& in, const Expr& e) { return StructureId{in.integer(e)}; }
WorkstationId workstationId(const Interpreter& in, const Expr& e) { return WorkstationId{in.integer(e)}; }

Limit3 limit(const Interpreter& in, const Expr& e) {
  const auto v = in.tuple(e, 6);
  return Limit3{v[0], v[1], v[2], v[3], v[4], v[5]};
}

Limit2 limit2D(const Interpreter& in, const Expr& e) {
  const auto v = in.tuple(e, 4);
  return Limit2{v[0], v[1], v[2], v[3]};
}

Filter filter(const Interpreter& in, const Expr& inclusion, const Expr& exclusion) {
  return Filter{NameSet::of(in.integers(inclusion)), NameSet::of(in.integers(exclusion))};
}

bool clip(const Interpreter& in, const Expr& e) {
  return in.keyword(e, {{"CLIP"}, {"NOCLIP"}}, "clipping indicator") == 0;
}

using detail::lower;

/// Element types by their trace names (polyline3, execute_structure, ...), plus all and nil.
std::vector<ElementType> elementTypes(const Expr& e) {
  std::vector<ElementType> out;
  const std::vector<Expr> single{e};
  const std::vector<Expr>& items = e.kind == Expr::Kind::Tuple ? e.items : single;
  for (const Expr& item : items) {
    if (item.kind != Expr::Kind::Name)
      throw ScriptError(item.where, "expected an element type name such as polyline3, label, all");
    const std::string name = lower(item.text);
    bool found = false;
    for (int t = 0; t < elementTypeCount && !found; ++t) {
      const auto type = static_cast<ElementType>(t);
      const std::string candidate = t == 0 ? "all" : t == 1 ? "nil" : traceName(type);
      if (candidate == name) {
        out.push_back(type);
        found = true;
      }
    }
    if (!found)
      throw ScriptError(
          item.where,
          "unknown element type '" + item.text +
              "' (use trace names: polyline3, execute_structure, local_transformation3, label, all, nil, ...)");
  }
  return out;
}

/// Inquiries return their error indicator instead of calling the handler; the interpreter
/// reports it the same way (and, like the handler, not while error handling is OFF).
void inquiryFailed(Interpreter& in, ErrorCode code, const char* function) {
  if (in.phigs().errorHandlingMode() == ErrorHandlingMode::On)
    in.reportPhigsError(code, function);
  else
    in.silencedPhigsError(code, function);
}

std::string pathText(const Path& path) {
  std::string out;
  for (const ElementReference& r : path)
    out += (out.empty() ? "" : " ") + std::string("(") + std::to_string(toInt(r.structure)) + ", " +
           std::to_string(r.element) + ")";
  return out;
}

PathOrder pathOrder(const Interpreter& in, const Expr& e) {
  return in.keyword(e, {{"TOP_FIRST", "TOPFIRST", "TOP"}, {"BOTTOM_FIRST", "BOTTOMFIRST", "BOTTOM"}}, "path order") == 0
             ? PathOrder::TopFirst
             : PathOrder::BottomFirst;
}

const char* editModeName(EditMode m) { return m == EditMode::Insert ? "INSERT" : "REPLACE"; }

/// Path inquiries print at most this many paths: a few structures can have 2^60.
constexpr std::size_t maxInquiredPaths = 1'000'000;

void printPaths(Interpreter& in, const std::string& title, StructureId id, const StructureStore::PathList& r) {
  if (!r.complete)
    throw ScriptError(in.statementLocation(),
                      title + " " + std::to_string(toInt(id)) + ": more than " + std::to_string(maxInquiredPaths) +
                          " paths; nothing is printed (a depth, the last argument, bounds the answer)");
  in.out() << title << " " << toInt(id) << ": " << r.paths.size() << (r.paths.size() == 1 ? " path\n" : " paths\n");
  for (const Path& p : r.paths) in.out() << "  " << pathText(p) << '\n';
}

using Table = std::map<std::string, StatementInfo>;

// ---- Archive files: the interpreter keeps each open archive's structures; every function
// that changes one writes the whole file again, atomically, or changes nothing.

/// Simultaneously open archive files (error 401 beyond).

ConflictResolution conflictResolution(const Interpreter& in, const Expr& e) {
  static constexpr ConflictResolution values[] = {ConflictResolution::Maintain, ConflictResolution::Abandon,
                                                  ConflictResolution::Update};
  return values[in.keyword(e, {{"MAINTAIN"}, {"ABANDON"}, {"UPDATE"}}, "conflict resolution")];
}

/// The open archive named by `e`, or nullptr after reporting error 7 (none open) or 404.
Interpreter::OpenArchive* openArchive(Interpreter& in, const Expr& e, const char* function) {
  auto& archives = in.archives();
  if (archives.empty()) {
    in.reportPhigsError(ErrorCode::RequiresArchiveOpen, function);
    return nullptr;
  }
  const auto it = archives.find(in.integer(e));
  if (it == archives.end()) {
    in.reportPhigsError(ErrorCode::ArchiveNotOpen, function);
    return nullptr;
  }
  return &it->second;
}

std::vector<StructureId> structureIds(const Interpreter& in, const Expr& e) {
  std::vector<StructureId> ids;
  for (int id : in.integers(e)) ids.push_back(StructureId{id});
  return ids;
}

/// Replaces the archive's structures by `updated` (script::commitArchive), reporting its error.
void commitArchive(Interpreter& in, Interpreter::OpenArchive& archive, ArchivedStructures updated,
                   const char* function) {
  const ArchiveResult result = script::commitArchive(archive, std::move(updated));
  if (result.error != ErrorCode::None) in.reportPhigsError(result.error, function, result.note);
}

/// ARCHIVE STRUCTURES and its variants (script::archiveStructures), reporting ISO warning 200
/// for requested structures that do not exist, then any error.
void archiveStructures(Interpreter& in, const Expr& archiveArg, const std::vector<StructureId>& ids,
                       const char* function, const std::vector<StructureId>& requested) {
  Interpreter::OpenArchive* archive = openArchive(in, archiveArg, function);
  if (!archive) return;
  bool missing = false;
  const ArchiveResult result = script::archiveStructures(in.phigs(), *archive, ids, requested, missing);
  if (missing) in.reportPhigsError(ErrorCode::IgnoringNonexistentStructures, function);
  if (result.error != ErrorCode::None) in.reportPhigsError(result.error, function, result.note);
}

void retrievePaths(Interpreter& in, const std::vector<Expr>& a, bool ancestors) {
  const char* function = ancestors ? "RETRIEVE PATHS TO ANCESTORS" : "RETRIEVE PATHS TO DESCENDANTS";
  const Interpreter::OpenArchive* archive = openArchive(in, a[0], function);
  if (!archive) return;
  const StructureId id = structureId(in, a[1]);
  const PathOrder order = pathOrder(in, a[2]);
  const int depth = in.integer(a[3]);
  if (depth < 0) return in.reportPhigsError(ErrorCode::PathDepthInvalid, function);
  const std::unique_ptr<Phigs> session = archivedNetwork(archive->structures);
  const StructureStore& network = session->store();
  StructureStore::PathList paths;
  if (network.exists(id))
    paths = ancestors ? network.pathsToAncestors(id, order, depth, maxInquiredPaths)
                      : network.pathsToDescendants(id, order, depth, maxInquiredPaths);
  printPaths(
      in, "ARCHIVE " + std::to_string(in.integer(a[0])) + (ancestors ? " PATHS TO ANCESTORS" : " PATHS TO DESCENDANTS"),
      id, paths);
}

void retrieve(Interpreter& in, const Expr& archiveArg, const std::vector<StructureId>* ids, bool networks,
              const char* function) {
  Interpreter::OpenArchive* archive = openArchive(in, archiveArg, function);
  if (!archive) return;
  if (!ids) {
    in.phigs().retrieveAllStructures(archive->structures);
    return;
  }
  if (networks)
    in.phigs().retrieveStructureNetworks(archive->structures, *ids);
  else
    in.phigs().retrieveStructures(archive->structures, *ids);
}

void printIds(Interpreter& in, const std::string& title, const std::vector<StructureId>& ids) {
  in.out() << title << ':';
  for (StructureId id : ids) in.out() << ' ' << toInt(id);
  in.out() << '\n';
}

/// What INQUIRE ... REPRESENTATION prints of each bundle type: its words and values.
template <class Bundle>
struct BundleText;
template <>
struct BundleText<PolylineBundle> {
  static constexpr const char* kind = "POLYLINE";
  static constexpr auto inquire = &Phigs::inquirePolylineRepresentation;
  static void print(std::ostream& out, const PolylineBundle& b) {
    out << "linetype " << b.linetype << ", linewidth " << exactNumber(b.linewidthScaleFactor) << ", colour "
        << b.colourIndex;
  }
};
template <>
struct BundleText<PolymarkerBundle> {
  static constexpr const char* kind = "POLYMARKER";
  static constexpr auto inquire = &Phigs::inquirePolymarkerRepresentation;
  static void print(std::ostream& out, const PolymarkerBundle& b) {
    out << "marker type " << b.markerType << ", marker size " << exactNumber(b.markerSizeScaleFactor) << ", colour "
        << b.colourIndex;
  }
};
template <>
struct BundleText<TextBundle> {
  static constexpr const char* kind = "TEXT";
  static constexpr auto inquire = &Phigs::inquireTextRepresentation;
  static void print(std::ostream& out, const TextBundle& b) {
    out << "font " << b.font << ", " << toString(b.precision) << ", expansion "
        << exactNumber(b.characterExpansionFactor) << ", spacing " << exactNumber(b.characterSpacing) << ", colour "
        << b.colourIndex;
  }
};
template <>
struct BundleText<InteriorBundle> {
  static constexpr const char* kind = "INTERIOR";
  static constexpr auto inquire = &Phigs::inquireInteriorRepresentation;
  static void print(std::ostream& out, const InteriorBundle& b) {
    out << toString(b.style) << ", style index " << b.styleIndex << ", colour " << b.colourIndex;
  }
};
template <>
struct BundleText<EdgeBundle> {
  static constexpr const char* kind = "EDGE";
  static constexpr auto inquire = &Phigs::inquireEdgeRepresentation;
  static void print(std::ostream& out, const EdgeBundle& b) {
    out << "edge flag " << toString(b.flag) << ", edgetype " << b.edgetype << ", edgewidth "
        << exactNumber(b.edgewidthScaleFactor) << ", colour " << b.colourIndex;
  }
};

/// INQUIRE <kind> REPRESENTATION (workstation, index, SET | REALIZED): "<kind> REPRESENTATION 1 2: values".
template <class Bundle>
void inquireRepresentation(Interpreter& in, const Args& a) {
  using T = BundleText<Bundle>;
  const ReturnedValues type = in.keyword(a[2], {{"SET"}, {"REALIZED"}}, "returned values") == 0
                                  ? ReturnedValues::Set
                                  : ReturnedValues::Realized;
  const auto r = (in.phigs().*T::inquire)(workstationId(in, a[0]), in.integer(a[1]), type);
  const std::string function = std::string("INQUIRE ") + T::kind + " REPRESENTATION";
  if (!r) return inquiryFailed(in, r.error, function.c_str());
  in.out() << T::kind << " REPRESENTATION " << in.integer(a[0]) << " " << in.integer(a[1]) << ": ";
  T::print(in.out(), r.value);
  in.out() << '\n';
}

Table makeTable() {
  Table t;
  auto add = [&t](std::string name, std::size_t min, std::size_t max, std::string parameters,
                  StatementInfo::Handler run) {
    t.emplace(std::move(name), StatementInfo{min, max, std::move(parameters), run});
  };

  // ---- Error handling
  add("SET ERROR HANDLING MODE", 1, 1, "ON | OFF", [](Interpreter& in, const Args& a) {
    in.phigs().setErrorHandlingMode(in.keyword(a[0], {{"OFF"}, {"ON"}}, "error handling mode") == 0
                                        ? ErrorHandlingMode::Off
                                        : ErrorHandlingMode::On);
  });

  // ---- Structure editing
  add("OPEN STRUCTURE", 1, 1, "structure",
      [](Interpreter& in, const Args& a) { in.phigs().openStructure(structureId(in, a[0])); });
  add("CLOSE STRUCTURE", 0, 0, "", [](Interpreter& in, const Args&) { in.phigs().closeStructure(); });
  add("SET EDIT MODE", 1, 1, "INSERT | REPLACE", [](Interpreter& in, const Args& a) {
    in.phigs().setEditMode(in.keyword(a[0], {{"INSERT"}, {"REPLACE"}}, "edit mode") == 0 ? EditMode::Insert
                                                                                         : EditMode::Replace);
  });
  add("SET ELEMENT POINTER", 1, 1, "element number",
      [](Interpreter& in, const Args& a) { in.phigs().setElementPointer(in.integer(a[0])); });
  add("OFFSET ELEMENT POINTER", 1, 1, "offset",
      [](Interpreter& in, const Args& a) { in.phigs().offsetElementPointer(in.integer(a[0])); });
  add("SET ELEMENT POINTER AT LABEL", 1, 1, "label",
      [](Interpreter& in, const Args& a) { in.phigs().setElementPointerAtLabel(in.integer(a[0])); });
  add("DELETE ELEMENT", 0, 0, "", [](Interpreter& in, const Args&) { in.phigs().deleteElement(); });
  add("DELETE ELEMENT RANGE", 2, 2, "element number, element number",
      [](Interpreter& in, const Args& a) { in.phigs().deleteElementRange(in.integer(a[0]), in.integer(a[1])); });
  add("DELETE ELEMENTS BETWEEN LABELS", 2, 2, "label, label", [](Interpreter& in, const Args& a) {
    in.phigs().deleteElementsBetweenLabels(in.integer(a[0]), in.integer(a[1]));
  });
  add("EMPTY STRUCTURE", 1, 1, "structure",
      [](Interpreter& in, const Args& a) { in.phigs().emptyStructure(structureId(in, a[0])); });
  add("DELETE STRUCTURE", 1, 1, "structure",
      [](Interpreter& in, const Args& a) { in.phigs().deleteStructure(structureId(in, a[0])); });
  add("DELETE STRUCTURE NETWORK", 2, 2, "structure, DELETE | KEEP", [](Interpreter& in, const Args& a) {
    const int flag = in.keyword(a[1], {{"DELETE"}, {"KEEP"}}, "reference flag");
    in.phigs().deleteStructureNetwork(structureId(in, a[0]), flag == 0 ? ReferenceFlag::Delete : ReferenceFlag::Keep);
  });
  add("DELETE ALL STRUCTURES", 0, 0, "", [](Interpreter& in, const Args&) { in.phigs().deleteAllStructures(); });
  add("COPY ALL ELEMENTS FROM STRUCTURE", 1, 1, "structure",
      [](Interpreter& in, const Args& a) { in.phigs().copyAllElementsFromStructure(structureId(in, a[0])); });
  add("CHANGE STRUCTURE IDENTIFIER", 2, 2, "original structure, resulting structure",
      [](Interpreter& in, const Args& a) {
        in.phigs().changeStructureIdentifier(structureId(in, a[0]), structureId(in, a[1]));
      });
  add("CHANGE STRUCTURE REFERENCES", 2, 2, "original structure, resulting structure",
      [](Interpreter& in, const Args& a) {
        in.phigs().changeStructureReferences(structureId(in, a[0]), structureId(in, a[1]));
      });
  add("CHANGE STRUCTURE IDENTIFIER AND REFERENCES", 2, 2, "original structure, resulting structure",
      [](Interpreter& in, const Args& a) {
        in.phigs().changeStructureIdentifierAndReferences(structureId(in, a[0]), structureId(in, a[1]));
      });

  // ---- Element-creating functions: one statement per element type, from its description
  // (element.hpp; script/element_statements.hpp reads and writes its arguments).
  [&t]<std::size_t... I>(std::index_sequence<I...>) {
    (t.emplace(std::string(std::variant_alternative_t<I, Element>::function),
               elementStatement<std::variant_alternative_t<I, Element>>()),
     ...);
  }
  (std::make_index_sequence<std::variant_size_v<Element>>{});

  // ---- Structure inquiries: results go to the output stream
  add("INQUIRE OPEN STRUCTURE", 0, 0, "", [](Interpreter& in, const Args&) {
    const auto open = in.phigs().inquireOpenStructure();
    in.out() << "OPEN STRUCTURE: " << (open ? std::to_string(toInt(*open)) : std::string("NONE")) << '\n';
  });
  add("INQUIRE EDIT MODE", 0, 0, "", [](Interpreter& in, const Args&) {
    in.out() << "EDIT MODE: " << editModeName(in.phigs().inquireEditMode()) << '\n';
  });
  add("INQUIRE ELEMENT POINTER", 0, 0, "", [](Interpreter& in, const Args&) {
    const auto r = in.phigs().inquireElementPointer();
    if (!r) return inquiryFailed(in, r.error, "INQUIRE ELEMENT POINTER");
    in.out() << "ELEMENT POINTER: " << r.value << '\n';
  });
  add("INQUIRE CURRENT ELEMENT TYPE", 0, 0, "", [](Interpreter& in, const Args&) {
    const auto r = in.phigs().inquireCurrentElementType();
    if (!r) return inquiryFailed(in, r.error, "INQUIRE CURRENT ELEMENT TYPE");
    in.out() << "CURRENT ELEMENT TYPE: " << functionName(r.value) << '\n';
  });
  add("INQUIRE CURRENT ELEMENT CONTENT", 0, 0, "", [](Interpreter& in, const Args&) {
    const auto r = in.phigs().inquireCurrentElementContent();
    if (!r) return inquiryFailed(in, r.error, "INQUIRE CURRENT ELEMENT CONTENT");
    in.out() << "CURRENT ELEMENT CONTENT: " << (r.value ? describeElement(*r.value) : std::string("NIL")) << '\n';
  });
  add("INQUIRE ELEMENT TYPE", 2, 2, "structure, element number", [](Interpreter& in, const Args& a) {
    const auto r = in.phigs().inquireElementType(structureId(in, a[0]), in.integer(a[1]));
    if (!r) return inquiryFailed(in, r.error, "INQUIRE ELEMENT TYPE");
    in.out() << "ELEMENT TYPE " << in.integer(a[0]) << " " << in.integer(a[1]) << ": " << functionName(r.value) << '\n';
  });
  add("INQUIRE ELEMENT CONTENT", 2, 2, "structure, element number", [](Interpreter& in, const Args& a) {
    const auto r = in.phigs().inquireElementContent(structureId(in, a[0]), in.integer(a[1]));
    if (!r) return inquiryFailed(in, r.error, "INQUIRE ELEMENT CONTENT");
    in.out() << "ELEMENT CONTENT " << in.integer(a[0]) << " " << in.integer(a[1]) << ": "
             << (r.value ? describeElement(*r.value) : std::string("NIL")) << '\n';
  });
  add("INQUIRE STRUCTURE STATUS", 1, 1, "structure", [](Interpreter& in, const Args& a) {
    static constexpr const char* names[] = {"NON-EXISTENT", "EMPTY", "NOT EMPTY"};
    in.out() << "STRUCTURE STATUS " << in.integer(a[0]) << ": "
             << names[static_cast<int>(in.phigs().inquireStructureStatus(structureId(in, a[0])))] << '\n';
  });
  add("INQUIRE STRUCTURE IDENTIFIERS", 0, 0, "", [](Interpreter& in, const Args&) {
    in.out() << "STRUCTURE IDENTIFIERS:";
    for (StructureId id : in.phigs().inquireStructureIdentifiers()) in.out() << ' ' << toInt(id);
    in.out() << '\n';
  });
  add("INQUIRE PATHS TO ANCESTORS", 3, 3, "structure, TOP_FIRST | BOTTOM_FIRST, depth",
      [](Interpreter& in, const Args& a) {
        const auto r = in.phigs().inquirePathsToAncestors(structureId(in, a[0]), pathOrder(in, a[1]), in.integer(a[2]),
                                                          maxInquiredPaths);
        if (!r) return inquiryFailed(in, r.error, "INQUIRE PATHS TO ANCESTORS");
        printPaths(in, "PATHS TO ANCESTORS", structureId(in, a[0]), r.value);
      });
  add("INQUIRE PATHS TO DESCENDANTS", 3, 3, "structure, TOP_FIRST | BOTTOM_FIRST, depth",
      [](Interpreter& in, const Args& a) {
        const auto r = in.phigs().inquirePathsToDescendants(structureId(in, a[0]), pathOrder(in, a[1]),
                                                            in.integer(a[2]), maxInquiredPaths);
        if (!r) return inquiryFailed(in, r.error, "INQUIRE PATHS TO DESCENDANTS");
        printPaths(in, "PATHS TO DESCENDANTS", structureId(in, a[0]), r.value);
      });
  add("ELEMENT SEARCH", 5, 5, "structure, start element, FORWARD | BACKWARD, (included types), (excluded types)",
      [](Interpreter& in, const Args& a) {
        const auto direction = in.keyword(a[2], {{"BACKWARD"}, {"FORWARD"}}, "search direction") == 0
                                   ? SearchDirection::Backward
                                   : SearchDirection::Forward;
        const auto r = in.phigs().elementSearch(structureId(in, a[0]), in.integer(a[1]), direction, elementTypes(a[3]),
                                                elementTypes(a[4]));
        if (!r) return inquiryFailed(in, r.error, "ELEMENT SEARCH");
        in.out() << "ELEMENT SEARCH: " << (r.value ? "SUCCESS " + std::to_string(*r.value) : std::string("FAILURE"))
                 << '\n';
      });

  // ---- Workstations
  add("OPEN WORKSTATION", 1, 3, "workstation, \"type\", \"connection\"", [](Interpreter& in, const Args& a) {
    const std::string type = a.size() > 1 ? in.string(a[1]) : in.options().defaultWorkstationType;
    const std::string connection = a.size() > 2 ? in.string(a[2]) : std::string();
    // A connection names the file a workstation writes ("out.png@800x600"); "@WxH" is a size only.
    if (!in.options().allowArchiveFiles && !connection.substr(0, connection.rfind('@')).empty())
      return in.reportPhigsError(ErrorCode::WorkstationCannotOpen, "OPEN WORKSTATION",
                                 "  a connection that names a file is turned off (--no-files)");
    in.phigs().openWorkstation(workstationId(in, a[0]), type, connection);
  });
  add("CLOSE WORKSTATION", 1, 1, "workstation",
      [](Interpreter& in, const Args& a) { in.phigs().closeWorkstation(workstationId(in, a[0])); });
  add("POST STRUCTURE", 1, 3, "[workstation,] structure [, priority]", [](Interpreter& in, const Args& a) {
    if (a.size() == 2)
      throw ScriptError(a[1].where, "POST STRUCTURE takes (structure) or (workstation, structure, priority)");
    if (a.size() == 1) {
      // The textbook's one-argument form: workstation 1 (opened if needed), priority 0.5.
      const WorkstationId ws{1};
      if (!in.phigs().workstation(ws) &&
          in.phigs().openWorkstation(ws, in.options().defaultWorkstationType) != ErrorCode::None)
        return;
      in.phigs().postStructure(ws, structureId(in, a[0]), 0.5);
      return;
    }
    in.phigs().postStructure(workstationId(in, a[0]), structureId(in, a[1]), in.number(a[2]));
  });
  add("UNPOST STRUCTURE", 2, 2, "workstation, structure", [](Interpreter& in, const Args& a) {
    in.phigs().unpostStructure(workstationId(in, a[0]), structureId(in, a[1]));
  });
  add("UNPOST ALL STRUCTURES", 1, 1, "workstation",
      [](Interpreter& in, const Args& a) { in.phigs().unpostAllStructures(workstationId(in, a[0])); });
  add("UPDATE WORKSTATION", 1, 1, "workstation", [](Interpreter& in, const Args& a) {
    const WorkstationId ws = workstationId(in, a[0]);
    if (in.phigs().updateWorkstation(ws) == ErrorCode::None && in.hooks().workstationUpdated)
      in.hooks().workstationUpdated(ws);
  });
  add("REDRAW ALL STRUCTURES", 1, 1, "workstation", [](Interpreter& in, const Args& a) {
    const WorkstationId ws = workstationId(in, a[0]);
    if (in.phigs().redrawAllStructures(ws) == ErrorCode::None && in.hooks().workstationUpdated)
      in.hooks().workstationUpdated(ws);
  });
  add("SET DISPLAY UPDATE STATE", 2, 2, "workstation, ASAP | BNIG | BNIL | ASTI | WAIT",
      [](Interpreter& in, const Args& a) {
        const int mode = in.keyword(a[1], {{"ASAP"}, {"BNIG"}, {"BNIL"}, {"ASTI"}, {"WAIT"}}, "deferral mode");
        in.phigs().setDisplayUpdateState(workstationId(in, a[0]), static_cast<DeferralMode>(mode));
      });
  add("SET COLOUR REPRESENTATION", 3, 3, "workstation, colour index, (red, green, blue)",
      [](Interpreter& in, const Args& a) {
        const auto c = in.tuple(a[2], 3);
        in.phigs().setColourRepresentation(workstationId(in, a[0]), in.integer(a[1]), Colour{c[0], c[1], c[2]});
      });
  add("SET COLOUR MODEL", 2, 2, "workstation, RGB | CIELUV | HSV | HLS", [](Interpreter& in, const Args& a) {
    // The keywords in the order of the C binding's PMODEL_ values (1 to 4).
    const int model = in.keyword(a[1], {{"RGB"}, {"CIELUV"}, {"HSV"}, {"HLS"}}, "colour model");
    in.phigs().setColourModel(workstationId(in, a[0]), static_cast<ColourModel>(model + 1));
  });
  add("SET HLHSR MODE", 2, 2, "workstation, HLHSR mode",
      [](Interpreter& in, const Args& a) { in.phigs().setHlhsrMode(workstationId(in, a[0]), in.integer(a[1])); });
  add("SET PATTERN REPRESENTATION", 5, 5, "workstation, pattern index, dx, dy, (colour index, ...)",
      [](Interpreter& in, const Args& a) {
        // As the C binding's Ppat_rep: dimensions, then the dx · dy colour indices row by row.
        in.phigs().setPatternRepresentation(
            workstationId(in, a[0]), in.integer(a[1]),
            PatternRepresentation{in.integer(a[2]), in.integer(a[3]), in.integers(a[4])});
      });
  // The bundle representations: the bundle's values in the order of its C binding structure.
  add("SET POLYLINE REPRESENTATION", 5, 5,
      "workstation, polyline index, linetype, linewidth scale factor, colour index",
      [](Interpreter& in, const Args& a) {
        in.phigs().setPolylineRepresentation(workstationId(in, a[0]), in.integer(a[1]),
                                             PolylineBundle{in.integer(a[2]), in.number(a[3]), in.integer(a[4])});
      });
  add("SET POLYMARKER REPRESENTATION", 5, 5,
      "workstation, polymarker index, marker type, marker size scale factor, colour index",
      [](Interpreter& in, const Args& a) {
        in.phigs().setPolymarkerRepresentation(workstationId(in, a[0]), in.integer(a[1]),
                                               PolymarkerBundle{in.integer(a[2]), in.number(a[3]), in.integer(a[4])});
      });
  add("SET TEXT REPRESENTATION", 7, 7,
      "workstation, text index, font, STRING | CHAR | STROKE, character expansion factor, character spacing, colour "
      "index",
      [](Interpreter& in, const Args& a) {
        in.phigs().setTextRepresentation(
            workstationId(in, a[0]), in.integer(a[1]),
            TextBundle{in.integer(a[2]), argument::keywordValue<TextPrecision>(in, a[3], "text precision"),
                       in.number(a[4]), in.number(a[5]), in.integer(a[6])});
      });
  add("SET INTERIOR REPRESENTATION", 5, 5,
      "workstation, interior index, HOLLOW | SOLID | PATTERN | HATCH | EMPTY, interior style index, colour index",
      [](Interpreter& in, const Args& a) {
        in.phigs().setInteriorRepresentation(
            workstationId(in, a[0]), in.integer(a[1]),
            InteriorBundle{argument::keywordValue<InteriorStyle>(in, a[2], "interior style"), in.integer(a[3]),
                           in.integer(a[4])});
      });
  add("SET EDGE REPRESENTATION", 6, 6,
      "workstation, edge index, ON | OFF, edgetype, edgewidth scale factor, colour index",
      [](Interpreter& in, const Args& a) {
        in.phigs().setEdgeRepresentation(workstationId(in, a[0]), in.integer(a[1]),
                                         EdgeBundle{argument::keywordValue<EdgeFlag>(in, a[2], "edge flag"),
                                                    in.integer(a[3]), in.number(a[4]), in.integer(a[5])});
      });
  add("SET VIEW REPRESENTATION 3", 3, 8,
      "workstation, view index, orientation matrix [, mapping matrix, (clip limits), xy clip, back clip, front clip]",
      [](Interpreter& in, const Args& a) {
        if (a.size() != 3 && a.size() != 5 && a.size() != 8)
          throw ScriptError(a.back().where, "SET VIEW REPRESENTATION 3 takes 3, 5 or 8 arguments");
        ViewRepresentation3 view;
        view.orientation = in.matrix3D(a[2]);
        if (a.size() >= 5) {
          view.mapping = in.matrix3D(a[3]);
          view.clipLimits = limit(in, a[4]);
        }
        if (a.size() == 8) {
          view.xyClip = clip(in, a[5]);
          view.backClip = clip(in, a[6]);
          view.frontClip = clip(in, a[7]);
        }
        in.phigs().setViewRepresentation3(workstationId(in, a[0]), in.integer(a[1]), view);
      });
  add("SET VIEW REPRESENTATION", 3, 6,
      "workstation, view index, 3x3 orientation matrix [, 3x3 mapping matrix, (clip limits), xy clip]",
      [](Interpreter& in, const Args& a) {
        if (a.size() != 3 && a.size() != 5 && a.size() != 6)
          throw ScriptError(a.back().where, "SET VIEW REPRESENTATION takes 3, 5 or 6 arguments");
        ViewRepresentation view;
        view.orientation = in.matrix2D(a[2]);
        if (a.size() >= 5) {
          view.mapping = in.matrix2D(a[3]);
          view.clipLimits = limit2D(in, a[4]);
        }
        if (a.size() == 6) view.xyClip = clip(in, a[5]);
        in.phigs().setViewRepresentation(workstationId(in, a[0]), in.integer(a[1]), view);
      });
  add("SET WORKSTATION WINDOW", 2, 2, "workstation, (xmin, xmax, ymin, ymax)", [](Interpreter& in, const Args& a) {
    in.phigs().setWorkstationWindow(workstationId(in, a[0]), limit2D(in, a[1]));
  });
  add("SET WORKSTATION VIEWPORT", 2, 2, "workstation, (xmin, xmax, ymin, ymax)", [](Interpreter& in, const Args& a) {
    in.phigs().setWorkstationViewport(workstationId(in, a[0]), limit2D(in, a[1]));
  });
  add("SET WORKSTATION WINDOW 3", 2, 2, "workstation, (xmin, xmax, ymin, ymax, zmin, zmax)",
      [](Interpreter& in, const Args& a) {
        in.phigs().setWorkstationWindow3(workstationId(in, a[0]), limit(in, a[1]));
      });
  add("SET WORKSTATION VIEWPORT 3", 2, 2, "workstation, (xmin, xmax, ymin, ymax, zmin, zmax)",
      [](Interpreter& in, const Args& a) {
        in.phigs().setWorkstationViewport3(workstationId(in, a[0]), limit(in, a[1]));
      });
  add("SET INVISIBILITY FILTER", 3, 3, "workstation, (inclusion names), (exclusion names)",
      [](Interpreter& in, const Args& a) {
        in.phigs().setInvisibilityFilter(workstationId(in, a[0]), filter(in, a[1], a[2]));
      });
  add("SET HIGHLIGHTING FILTER", 3, 3, "workstation, (inclusion names), (exclusion names)",
      [](Interpreter& in, const Args& a) {
        in.phigs().setHighlightingFilter(workstationId(in, a[0]), filter(in, a[1], a[2]));
      });
  add("SET PICK FILTER", 3, 3, "workstation, (inclusion names), (exclusion names)", [](Interpreter& in, const Args& a) {
    in.phigs().setPickFilter(workstationId(in, a[0]), filter(in, a[1], a[2]));
  });
  add("INQUIRE OPEN WORKSTATIONS", 0, 0, "", [](Interpreter& in, const Args&) {
    in.out() << "OPEN WORKSTATIONS:";
    for (WorkstationId ws : in.phigs().inquireOpenWorkstations()) in.out() << ' ' << toInt(ws);
    in.out() << '\n';
  });
  add("INQUIRE WORKSTATION TYPES", 0, 0, "", [](Interpreter& in, const Args&) {
    in.out() << "WORKSTATION TYPES:";
    for (const std::string& type : in.phigs().workstationTypes()) in.out() << ' ' << type;
    in.out() << '\n';
  });
  add("INQUIRE POSTED STRUCTURES", 1, 1, "workstation", [](Interpreter& in, const Args& a) {
    const auto r = in.phigs().inquirePostedStructures(workstationId(in, a[0]));
    if (!r) return inquiryFailed(in, r.error, "INQUIRE POSTED STRUCTURES");
    in.out() << "POSTED STRUCTURES " << in.integer(a[0]) << ":";
    for (const PostedStructure& p : r.value)
      in.out() << ' ' << toInt(p.structure) << " (" << exactNumber(p.priority) << ")";
    in.out() << '\n';
  });
  add("INQUIRE SET OF WORKSTATIONS TO WHICH POSTED", 1, 1, "structure", [](Interpreter& in, const Args& a) {
    const auto r = in.phigs().inquireSetOfWorkstationsToWhichPosted(structureId(in, a[0]));
    if (!r) return inquiryFailed(in, r.error, "INQUIRE SET OF WORKSTATIONS TO WHICH POSTED");
    in.out() << "WORKSTATIONS TO WHICH " << in.integer(a[0]) << " IS POSTED:";
    for (WorkstationId ws : r.value) in.out() << ' ' << toInt(ws);
    in.out() << '\n';
  });
  add("INQUIRE COLOUR REPRESENTATION", 2, 2, "workstation, colour index", [](Interpreter& in, const Args& a) {
    const auto r = in.phigs().inquireColourRepresentation(workstationId(in, a[0]), in.integer(a[1]));
    if (!r) return inquiryFailed(in, r.error, "INQUIRE COLOUR REPRESENTATION");
    in.out() << "COLOUR REPRESENTATION " << in.integer(a[0]) << " " << in.integer(a[1]) << ": "
             << exactNumber(r.value.red) << ' ' << exactNumber(r.value.green) << ' ' << exactNumber(r.value.blue)
             << '\n';
  });
  add("INQUIRE PATTERN REPRESENTATION", 2, 2, "workstation, pattern index", [](Interpreter& in, const Args& a) {
    const auto r = in.phigs().inquirePatternRepresentation(workstationId(in, a[0]), in.integer(a[1]));
    if (!r) return inquiryFailed(in, r.error, "INQUIRE PATTERN REPRESENTATION");
    in.out() << "PATTERN REPRESENTATION " << in.integer(a[0]) << " " << in.integer(a[1]) << ": " << r.value.dx << " x "
             << r.value.dy << ":";
    for (int row = 0; row < r.value.dy; ++row) {
      in.out() << (row ? " /" : "");
      for (int column = 0; column < r.value.dx; ++column)
        in.out() << ' ' << r.value.colours[static_cast<std::size_t>(row * r.value.dx + column)];
    }
    in.out() << '\n';
  });
  add("INQUIRE POLYLINE REPRESENTATION", 3, 3, "workstation, polyline index, SET | REALIZED",
      &inquireRepresentation<PolylineBundle>);
  add("INQUIRE POLYMARKER REPRESENTATION", 3, 3, "workstation, polymarker index, SET | REALIZED",
      &inquireRepresentation<PolymarkerBundle>);
  add("INQUIRE TEXT REPRESENTATION", 3, 3, "workstation, text index, SET | REALIZED",
      &inquireRepresentation<TextBundle>);
  add("INQUIRE INTERIOR REPRESENTATION", 3, 3, "workstation, interior index, SET | REALIZED",
      &inquireRepresentation<InteriorBundle>);
  add("INQUIRE EDGE REPRESENTATION", 3, 3, "workstation, edge index, SET | REALIZED",
      &inquireRepresentation<EdgeBundle>);
  add("PICK", 3, 3, "workstation, x, y", [](Interpreter& in, const Args& a) {
    const auto r = in.phigs().pick(workstationId(in, a[0]), in.number(a[1]), in.number(a[2]));
    if (!r) return inquiryFailed(in, r.error, "PICK");
    in.out() << "PICK:";
    if (!r.value)
      in.out() << " NONE";
    else
      for (const PickPathItem& item : *r.value)
        in.out() << " (" << toInt(item.structure) << ", " << item.pickIdentifier << ", " << item.element << ")";
    in.out() << '\n';
  });

  // ---- Archive files (ARCHIVE / RETRIEVE with SET CONFLICT RESOLUTION)
  add("SET CONFLICT RESOLUTION", 2, 2, "archival, retrieval: MAINTAIN | ABANDON | UPDATE",
      [](Interpreter& in, const Args& a) {
        in.phigs().setConflictResolution(conflictResolution(in, a[0]), conflictResolution(in, a[1]));
      });
  add("OPEN ARCHIVE FILE", 2, 2, "archive, \"file\"", [](Interpreter& in, const Args& a) {
    static constexpr const char* function = "OPEN ARCHIVE FILE";
    const int id = in.integer(a[0]);
    const std::string& path = in.string(a[1]);
    auto& archives = in.archives();
    if (archives.contains(id)) return in.reportPhigsError(ErrorCode::ArchiveIdentifierInUse, function);
    if (archives.size() >= maxOpenArchives) return in.reportPhigsError(ErrorCode::TooManyArchives, function);
    const auto cannotOpen = [&in](const std::string& why) {
      in.reportPhigsError(ErrorCode::ArchiveCannotOpen, function, "  " + why);
    };
    if (!in.options().allowArchiveFiles) return cannotOpen("archive files are turned off (--no-files)");
    for (const auto& [other, open] : archives)
      if (files::sameFile(open.path, path))
        return cannotOpen("'" + path + "' is already open as archive " + std::to_string(other) + " (the same file)");
    Interpreter::OpenArchive archive;
    const ArchiveResult result = openArchiveFile(path, archive);
    if (result.error != ErrorCode::None) return in.reportPhigsError(result.error, function, result.note);
    archives.emplace(id, std::move(archive));
  });
  add("CLOSE ARCHIVE FILE", 1, 1, "archive", [](Interpreter& in, const Args& a) {
    if (openArchive(in, a[0], "CLOSE ARCHIVE FILE")) in.archives().erase(in.integer(a[0]));
  });
  add("ARCHIVE STRUCTURES", 2, 2, "archive, (structures)", [](Interpreter& in, const Args& a) {
    const std::vector<StructureId> ids = structureIds(in, a[1]);
    archiveStructures(in, a[0], ids, "ARCHIVE STRUCTURES", ids);
  });
  add("ARCHIVE STRUCTURE NETWORKS", 2, 2, "archive, (structures)", [](Interpreter& in, const Args& a) {
    const std::vector<StructureId> roots = structureIds(in, a[1]);
    archiveStructures(in, a[0], networksOf(in.phigs().store(), roots), "ARCHIVE STRUCTURE NETWORKS", roots);
  });
  add("ARCHIVE ALL STRUCTURES", 1, 1, "archive", [](Interpreter& in, const Args& a) {
    archiveStructures(in, a[0], in.phigs().store().identifiers(), "ARCHIVE ALL STRUCTURES", {});
  });
  add("RETRIEVE STRUCTURES", 2, 2, "archive, (structures)", [](Interpreter& in, const Args& a) {
    const std::vector<StructureId> ids = structureIds(in, a[1]);
    retrieve(in, a[0], &ids, false, "RETRIEVE STRUCTURES");
  });
  add("RETRIEVE STRUCTURE NETWORKS", 2, 2, "archive, (structures)", [](Interpreter& in, const Args& a) {
    const std::vector<StructureId> ids = structureIds(in, a[1]);
    retrieve(in, a[0], &ids, true, "RETRIEVE STRUCTURE NETWORKS");
  });
  add("RETRIEVE ALL STRUCTURES", 1, 1, "archive",
      [](Interpreter& in, const Args& a) { retrieve(in, a[0], nullptr, false, "RETRIEVE ALL STRUCTURES"); });
  add("RETRIEVE STRUCTURE IDENTIFIERS", 1, 1, "archive", [](Interpreter& in, const Args& a) {
    const Interpreter::OpenArchive* archive = openArchive(in, a[0], "RETRIEVE STRUCTURE IDENTIFIERS");
    if (!archive) return;
    std::vector<StructureId> ids;
    for (const auto& [id, elements] : archive->structures) ids.push_back(id);
    printIds(in, "ARCHIVE " + std::to_string(in.integer(a[0])) + " STRUCTURE IDENTIFIERS", ids);
  });
  add("DELETE STRUCTURES FROM ARCHIVE", 2, 2, "archive, (structures)", [](Interpreter& in, const Args& a) {
    static constexpr const char* function = "DELETE STRUCTURES FROM ARCHIVE";
    Interpreter::OpenArchive* archive = openArchive(in, a[0], function);
    if (!archive) return;
    ArchivedStructures updated = archive->structures;
    bool missing = false;
    for (StructureId id : structureIds(in, a[1])) missing = updated.erase(id) == 0 || missing;
    if (missing) in.reportPhigsError(ErrorCode::ArchiveMissingStructures, function);  // warning, once
    commitArchive(in, *archive, std::move(updated), function);
  });
  add("DELETE ALL STRUCTURES FROM ARCHIVE", 1, 1, "archive", [](Interpreter& in, const Args& a) {
    static constexpr const char* function = "DELETE ALL STRUCTURES FROM ARCHIVE";
    if (Interpreter::OpenArchive* archive = openArchive(in, a[0], function)) commitArchive(in, *archive, {}, function);
  });
  add("INQUIRE ARCHIVE FILES", 0, 0, "", [](Interpreter& in, const Args&) {
    in.out() << "ARCHIVE FILES:";
    for (const auto& [id, archive] : in.archives()) in.out() << " (" << id << ", " << quoted(archive.path) << ")";
    in.out() << '\n';
  });
  add("INQUIRE ALL CONFLICTING STRUCTURES", 1, 1, "archive", [](Interpreter& in, const Args& a) {
    const Interpreter::OpenArchive* archive = openArchive(in, a[0], "INQUIRE ALL CONFLICTING STRUCTURES");
    if (!archive) return;
    std::vector<StructureId> ids;
    for (const auto& [id, elements] : archive->structures)
      if (in.phigs().store().exists(id)) ids.push_back(id);
    printIds(in, "CONFLICTING STRUCTURES " + std::to_string(in.integer(a[0])), ids);
  });

  // RETRIEVE PATHS TO ANCESTORS / DESCENDANTS: INQUIRE PATHS over the network the archive's
  // structures form (with the structures they execute); an identifier outside it has no paths.
  for (const bool ancestors : {true, false}) {
    add(
        ancestors ? "RETRIEVE PATHS TO ANCESTORS" : "RETRIEVE PATHS TO DESCENDANTS", 4, 4,
        "archive, structure, TOP_FIRST | BOTTOM_FIRST, depth",
        ancestors ? +[](Interpreter& in, const Args& a) { retrievePaths(in, a, true); }
                  : +[](Interpreter& in, const Args& a) { retrievePaths(in, a, false); });
  }

  // ---- Utilities that print (the matrix utilities are matrix functions, see below)
  add("TRANSFORM POINT 3", 2, 2, "(x, y, z), matrix", [](Interpreter& in, const Args& a) {
    const auto r = transformPoint3(in.point3(a[0]), in.matrix3D(a[1]));
    if (!r) return inquiryFailed(in, r.error, "TRANSFORM POINT 3");
    in.out() << "TRANSFORM POINT 3: " << exactNumber(r.value.x) << ' ' << exactNumber(r.value.y) << ' '
             << exactNumber(r.value.z) << '\n';
  });
  add("TRANSFORM POINT", 2, 2, "(x, y), 3x3 matrix", [](Interpreter& in, const Args& a) {
    const auto r = transformPoint(in.point2(a[0]), in.matrix2D(a[1]));
    if (!r) return inquiryFailed(in, r.error, "TRANSFORM POINT");
    in.out() << "TRANSFORM POINT: " << exactNumber(r.value.x) << ' ' << exactNumber(r.value.y) << '\n';
  });
  add("PRINT MATRIX", 1, 1, "matrix", [](Interpreter& in, const Args& a) {
    const MatrixValue m = in.matrix(a[0]);
    const std::string name = in.matrixName(a[0]);
    in.out() << "MATRIX" << (name.empty() ? "" : " " + name) << (m.symbol ? " (symbol)" : "") << ": [";
    if (m.twoD) {
      const RowMajor3 v = toRowMajor(m.matrix2D);
      for (std::size_t i = 0; i < 9; ++i) in.out() << (i ? (i % 3 ? " " : "; ") : "") << exactNumber(v[i]);
    } else {
      const RowMajor4 v = toRowMajor(m.matrix3D);
      for (std::size_t i = 0; i < 16; ++i) in.out() << (i ? (i % 4 ? " " : "; ") : "") << exactNumber(v[i]);
    }
    in.out() << "]\n";
  });
  add("SLEEP", 1, 1, "milliseconds", [](Interpreter& in, const Args& a) {
    const double ms = in.number(a[0]);
    if (ms < 0) throw ScriptError(a[0].where, "SLEEP needs a duration of at least 0 milliseconds");
    if (in.hooks().sleep) in.hooks().sleep(ms);
  });
  addAnimationStatements(t);
  return t;
}

// ------------------------------------------------------------------------ matrix functions

MatrixValue of(const Matrix4& m) {
  MatrixValue v;
  v.matrix3D = m;
  return v;
}
MatrixValue of(const Matrix3& m) {
  MatrixValue v;
  v.twoD = true;
  v.matrix2D = m;
  return v;
}
Vector3 vector3(const Interpreter& in, const Args& a, std::size_t first) {
  return {in.number(a[first]), in.number(a[first + 1]), in.number(a[first + 2])};
}

using FunctionTable = std::map<std::string, MatrixFunctionInfo>;

FunctionTable makeFunctions() {
  FunctionTable t;
  auto add = [&t](std::string name, std::size_t n, std::string parameters, MatrixFunctionInfo::Handler f) {
    t.emplace(std::move(name), MatrixFunctionInfo{n, std::move(parameters), f});
  };
  add("IDENTITY 3", 0, "", [](const Interpreter&, const Args&) { return of(Matrix4(1.0)); });
  add("IDENTITY", 0, "", [](const Interpreter&, const Args&) { return of(Matrix3(1.0)); });
  add("TRANSLATE 3", 3, "dx, dy, dz",
      [](const Interpreter& in, const Args& a) { return of(translate3(vector3(in, a, 0))); });
  add("SCALE 3", 3, "sx, sy, sz", [](const Interpreter& in, const Args& a) { return of(scale3(vector3(in, a, 0))); });
  add("ROTATE X", 1, "angle", [](const Interpreter& in, const Args& a) { return of(rotateX(in.angle(a[0]))); });
  add("ROTATE Y", 1, "angle", [](const Interpreter& in, const Args& a) { return of(rotateY(in.angle(a[0]))); });
  add("ROTATE Z", 1, "angle", [](const Interpreter& in, const Args& a) { return of(rotateZ(in.angle(a[0]))); });
  add("COMPOSE MATRIX 3", 2, "matrix a, matrix b",
      [](const Interpreter& in, const Args& a) { return of(composeMatrix3(in.matrix3D(a[0]), in.matrix3D(a[1]))); });
  add("BUILD TRANSFORMATION MATRIX 3", 6, "(fixed point), (shift), x angle, y angle, z angle, (scale)",
      [](const Interpreter& in, const Args& a) {
        return of(buildTransformationMatrix3(in.point3(a[0]), in.point3(a[1]), in.angle(a[2]), in.angle(a[3]),
                                             in.angle(a[4]), in.point3(a[5])));
      });
  add("COMPOSE TRANSFORMATION MATRIX 3", 7, "matrix, (fixed point), (shift), x angle, y angle, z angle, (scale)",
      [](const Interpreter& in, const Args& a) {
        return of(composeTransformationMatrix3(in.matrix3D(a[0]), in.point3(a[1]), in.point3(a[2]), in.angle(a[3]),
                                               in.angle(a[4]), in.angle(a[5]), in.point3(a[6])));
      });
  add("TRANSLATE", 2, "dx, dy", [](const Interpreter& in, const Args& a) {
    return of(translate({in.number(a[0]), in.number(a[1])}));
  });
  add("SCALE", 2, "sx, sy", [](const Interpreter& in, const Args& a) {
    return of(scale({in.number(a[0]), in.number(a[1])}));
  });
  add("ROTATE", 1, "angle", [](const Interpreter& in, const Args& a) { return of(rotate(in.angle(a[0]))); });
  add("COMPOSE MATRIX", 2, "3x3 matrix a, 3x3 matrix b",
      [](const Interpreter& in, const Args& a) { return of(composeMatrix(in.matrix2D(a[0]), in.matrix2D(a[1]))); });
  add("BUILD TRANSFORMATION MATRIX", 4, "(fixed point), (shift), angle, (scale)",
      [](const Interpreter& in, const Args& a) {
        return of(buildTransformationMatrix(in.point2(a[0]), in.point2(a[1]), in.angle(a[2]), in.point2(a[3])));
      });
  add("COMPOSE TRANSFORMATION MATRIX", 5, "3x3 matrix, (fixed point), (shift), angle, (scale)",
      [](const Interpreter& in, const Args& a) {
        return of(composeTransformationMatrix(in.matrix2D(a[0]), in.point2(a[1]), in.point2(a[2]), in.angle(a[3]),
                                              in.point2(a[4])));
      });
  add("EVALUATE VIEW ORIENTATION MATRIX 3", 3, "(view reference point), (view plane normal), (view up vector)",
      [](const Interpreter& in, const Args& a) {
        const auto r = evaluateViewOrientationMatrix3(in.point3(a[0]), in.point3(a[1]), in.point3(a[2]));
        if (!r) in.utilityFailed(r.error, "EVALUATE VIEW ORIENTATION MATRIX 3");
        return of(r.value);
      });
  add("EVALUATE VIEW ORIENTATION MATRIX", 2, "(view reference point), (view up vector)",
      [](const Interpreter& in, const Args& a) {
        const auto r = evaluateViewOrientationMatrix(in.point2(a[0]), in.point2(a[1]));
        if (!r) in.utilityFailed(r.error, "EVALUATE VIEW ORIENTATION MATRIX");
        return of(r.value);
      });
  add("EVALUATE VIEW MAPPING MATRIX", 2, "(umin, umax, vmin, vmax), (projection viewport xmin, xmax, ymin, ymax)",
      [](const Interpreter& in, const Args& a) {
        const Limit2 window = limit2D(in, a[0]);
        const auto r =
            evaluateViewMappingMatrix({window.xmin, window.xmax, window.ymin, window.ymax, limit2D(in, a[1])});
        if (!r) in.utilityFailed(r.error, "EVALUATE VIEW MAPPING MATRIX");
        return of(r.value);
      });
  add("EVALUATE VIEW MAPPING MATRIX 3", 7,
      "(umin, umax, vmin, vmax), (projection viewport), PARALLEL | PERSPECTIVE, (projection reference point), "
      "view plane distance, back plane distance, front plane distance",
      [](const Interpreter& in, const Args& a) {
        ViewMapping3 m;
        const auto window = in.tuple(a[0], 4);
        m.umin = window[0];
        m.umax = window[1];
        m.vmin = window[2];
        m.vmax = window[3];
        m.projectionViewport = limit(in, a[1]);
        m.projection = in.keyword(a[2], {{"PARALLEL"}, {"PERSPECTIVE"}}, "projection type") == 0
                           ? ProjectionType::Parallel
                           : ProjectionType::Perspective;
        m.projectionReferencePoint = in.point3(a[3]);
        m.viewPlaneDistance = in.number(a[4]);
        m.backPlaneDistance = in.number(a[5]);
        m.frontPlaneDistance = in.number(a[6]);
        const auto r = evaluateViewMappingMatrix3(m);
        if (!r) in.utilityFailed(r.error, "EVALUATE VIEW MAPPING MATRIX 3");
        return of(r.value);
      });
  return t;
}

}  // namespace

const std::map<std::string, StatementInfo>& statementTable() {
  static const Table table = makeTable();
  return table;
}

const std::map<std::string, MatrixFunctionInfo>& matrixFunctionTable() {
  static const FunctionTable table = makeFunctions();
  return table;
}

}  // namespace phigs::script
