#include <phigs/phigs.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <set>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace phigs {

namespace {
int clampInt(long long value, long long low, long long high) { return static_cast<int>(std::clamp(value, low, high)); }
}  // namespace

Phigs::Phigs(std::ostream& errorFile) : errorFile_(&errorFile), handler_(errorLoggingHandler()) {}

Phigs::Phigs() : Phigs(std::cerr) {}

void Phigs::errorLogging(ErrorCode code, std::string_view function) const {
  *errorFile_ << errorLogLine(static_cast<int>(code), function, errorText(code)) << std::flush;
}

Phigs::ErrorHandler Phigs::errorLoggingHandler() const {
  return [this](ErrorCode code, std::string_view function) { errorLogging(code, function); };
}

Phigs::~Phigs() {
  // CLOSE PHIGS closes what is open; workstations get their implicit update.
  for (auto& [id, ws] : workstations_) ws->close(*this);
}

void Phigs::setErrorHandler(ErrorHandler handler) { handler_ = std::move(handler); }
void Phigs::setErrorHandlingMode(ErrorHandlingMode mode) { errorMode_ = mode; }

void Phigs::setSilencedErrorHandler(ErrorHandler handler) { silencedHandler_ = std::move(handler); }

ErrorCode Phigs::report(ErrorCode code, std::string_view function) const {
  if (code == ErrorCode::None) return code;
  const ErrorHandler& handler = errorMode_ == ErrorHandlingMode::On ? handler_ : silencedHandler_;
  if (handler) handler(code, function);
  return code;
}

int Phigs::openSize() const { return static_cast<int>(store_.find(*open_)->size()); }

namespace {
bool isTransformation(const Element& e) {
  return std::holds_alternative<SetLocalTransformation3>(e) || std::holds_alternative<SetLocalTransformation>(e) ||
         std::holds_alternative<SetGlobalTransformation3>(e) || std::holds_alternative<SetGlobalTransformation>(e);
}
}  // namespace

void Phigs::changed(StructureId id) {
  for (auto& [wsId, ws] : workstations_) {
    // Whether `id` is part of a posted network is asked only when the visual state is.
    if (!ws->posted_.empty()) ws->heldBackStructures_.insert(id);
    ws->structureChanged(id);
  }
}

void Phigs::postingsChanged(Workstation& ws) {
  ws.heldBackChange_ = true;
  ws.postingsChanged();
}

void Phigs::representationChanged(Workstation& ws) {
  ws.heldBackChange_ = true;
  ws.representationChanged();
}

int Phigs::findLabel(int label, int after) const {
  const auto& elements = store_.find(*open_)->elements();
  for (std::size_t i = static_cast<std::size_t>(after); i < elements.size(); ++i) {
    const auto* l = std::get_if<Label>(&elements[i]);
    if (l && l->label == label) return static_cast<int>(i) + 1;
  }
  return 0;
}

// ---------------------------------------------------------------- structure editing

ErrorCode Phigs::openStructure(StructureId id) {
  if (open_) return report(ErrorCode::RequiresStructureClosed, "OPEN STRUCTURE");
  store_.create(id);
  open_ = id;
  elementPointer_ = openSize();  // EP at the last element, so INSERT appends
  return ErrorCode::None;
}

ErrorCode Phigs::closeStructure() {
  if (!open_) return report(ErrorCode::RequiresStructureOpen, "CLOSE STRUCTURE");
  open_.reset();
  elementPointer_ = 0;
  return ErrorCode::None;
}

ErrorCode Phigs::setEditMode(EditMode mode) {
  if (mode != EditMode::Insert && mode != EditMode::Replace)
    return report(ErrorCode::EnumerationOutOfRange, "SET EDIT MODE");
  editMode_ = mode;
  return ErrorCode::None;
}

ErrorCode Phigs::setElementPointer(int n) {
  if (!open_) return report(ErrorCode::RequiresStructureOpen, "SET ELEMENT POINTER");
  elementPointer_ = clampInt(n, 0, openSize());
  return ErrorCode::None;
}

ErrorCode Phigs::offsetElementPointer(int offset) {
  if (!open_) return report(ErrorCode::RequiresStructureOpen, "OFFSET ELEMENT POINTER");
  elementPointer_ = clampInt(static_cast<long long>(elementPointer_) + offset, 0, openSize());
  return ErrorCode::None;
}

ErrorCode Phigs::setElementPointerAtLabel(int label) {
  constexpr std::string_view fn = "SET ELEMENT POINTER AT LABEL";
  if (!open_) return report(ErrorCode::RequiresStructureOpen, fn);
  const int found = findLabel(label, elementPointer_);
  if (found == 0) return report(ErrorCode::LabelNotFound, fn);
  elementPointer_ = found;
  return ErrorCode::None;
}

ErrorCode Phigs::deleteElement() {
  if (!open_) return report(ErrorCode::RequiresStructureOpen, "DELETE ELEMENT");
  if (elementPointer_ == 0) return ErrorCode::None;
  const auto at = static_cast<std::size_t>(elementPointer_ - 1);
  store_.erase(*open_, at, at + 1);
  --elementPointer_;
  changed(*open_);
  return ErrorCode::None;
}

ErrorCode Phigs::deleteElementRange(int first, int second) {
  if (!open_) return report(ErrorCode::RequiresStructureOpen, "DELETE ELEMENT RANGE");
  const int n = openSize();
  const int low = std::max(std::min(first, second), 1);
  const int high = std::min(std::max(first, second), n);
  if (n == 0 || high < 1) return ErrorCode::None;  // nothing deleted: EP unchanged
  const int from = std::min(low, n);
  store_.erase(*open_, static_cast<std::size_t>(from - 1), static_cast<std::size_t>(high));
  elementPointer_ = from - 1;
  changed(*open_);
  return ErrorCode::None;
}

ErrorCode Phigs::deleteElementsBetweenLabels(int label1, int label2) {
  constexpr std::string_view fn = "DELETE ELEMENTS BETWEEN LABELS";
  if (!open_) return report(ErrorCode::RequiresStructureOpen, fn);
  const int first = findLabel(label1, elementPointer_);
  const int second = first ? findLabel(label2, first) : 0;
  if (first == 0 || second == 0) return report(ErrorCode::LabelsNotFound, fn);
  if (second > first + 1) {
    store_.erase(*open_, static_cast<std::size_t>(first), static_cast<std::size_t>(second - 1));
    changed(*open_);
  }
  elementPointer_ = first;
  return ErrorCode::None;
}

ErrorCode Phigs::emptyStructure(StructureId id) {
  store_.create(id);
  if (!store_.find(id)->empty()) {
    store_.take(id);
    changed(id);
  }
  if (open_ == id) elementPointer_ = 0;
  return ErrorCode::None;
}

void Phigs::unpostEverywhere(StructureId id) {
  for (auto& [wsId, ws] : workstations_) {
    if (ws->posted_.unpost(id)) postingsChanged(*ws);
  }
}

void Phigs::removeStructure(StructureId id) {
  if (!store_.exists(id)) return;
  const auto removed = store_.removeReferencesTo(id);
  for (const auto& [parent, numbers] : removed) {
    if (open_ == parent) {
      // Deletions at or before EP shift it so it keeps designating the same element (or the
      // one preceding a deleted element at EP).
      const auto atOrBefore = std::upper_bound(numbers.begin(), numbers.end(), elementPointer_) - numbers.begin();
      elementPointer_ -= static_cast<int>(atOrBefore);
    }
    changed(parent);
  }
  unpostEverywhere(id);
  store_.take(id);
  if (open_ == id) {
    // As if CLOSE, DELETE, OPEN: it exists again, open, empty, unreferenced, unposted.
    elementPointer_ = 0;
  } else {
    store_.remove(id);
  }
  changed(id);
}

ErrorCode Phigs::deleteStructure(StructureId id) {
  removeStructure(id);
  return ErrorCode::None;
}

ErrorCode Phigs::deleteStructureNetwork(StructureId root, ReferenceFlag flag) {
  if (flag != ReferenceFlag::Delete && flag != ReferenceFlag::Keep)
    return report(ErrorCode::EnumerationOutOfRange, "DELETE STRUCTURE NETWORK");
  if (!store_.exists(root)) return ErrorCode::None;
  const std::vector<StructureId> network = store_.network(root);
  std::unordered_set<StructureId> doomed(network.begin(), network.end());
  if (flag == ReferenceFlag::Keep) {
    // A descendant survives if anything outside the doomed set executes it; survivors keep
    // their sub-networks. Iterate to the fixpoint (each pass can only free more structures).
    bool again = true;
    while (again) {
      again = false;
      for (StructureId s : network) {
        if (s == root || !doomed.contains(s)) continue;
        for (StructureId parent : store_.parents(s)) {
          if (!doomed.contains(parent)) {
            doomed.erase(s);
            again = true;
            break;
          }
        }
      }
    }
  }
  for (StructureId s : network)
    if (doomed.contains(s)) removeStructure(s);
  return ErrorCode::None;
}

ErrorCode Phigs::deleteAllStructures() {
  for (auto& [wsId, ws] : workstations_) {
    if (ws->posted_.clear()) postingsChanged(*ws);
  }
  const std::vector<StructureId> ids = store_.identifiers();
  store_.clear();
  if (open_) {
    store_.create(*open_);
    elementPointer_ = 0;
  }
  for (StructureId id : ids) changed(id);
  return ErrorCode::None;
}

ErrorCode Phigs::copyAllElementsFromStructure(StructureId id) {
  constexpr std::string_view fn = "COPY ALL ELEMENTS FROM STRUCTURE";
  if (!open_) return report(ErrorCode::RequiresStructureOpen, fn);
  const Structure* source = store_.find(id);
  if (!source || source->empty()) return ErrorCode::None;
  std::vector<Element> copies = source->elements();  // snapshot: copying into itself is fine
  std::vector<StructureId> targets;
  for (const Element& e : copies)
    if (const StructureId* t = executedStructure(e)) targets.push_back(*t);
  if (!targets.empty() && store_.wouldCreateCycle(*open_, targets)) return report(ErrorCode::NetworkWouldBeCyclic, fn);
  const int count = static_cast<int>(copies.size());
  store_.insert(*open_, static_cast<std::size_t>(elementPointer_), std::move(copies));
  elementPointer_ += count;  // regardless of edit mode: inserted after EP, EP on the last copy
  changed(*open_);
  return ErrorCode::None;
}

void Phigs::movePostings(StructureId from, StructureId to) {
  for (auto& [wsId, ws] : workstations_) {
    PostingList& posted = ws->posted_;
    if (!posted.contains(from)) continue;
    if (posted.contains(to))
      posted.unpost(from);  // the result keeps its own priority
    else
      posted.rename(from, to);  // the result takes over the original's priority and place
    postingsChanged(*ws);
  }
}

ErrorCode Phigs::changeStructureIdentifier(StructureId original, StructureId result) {
  if (original == result) {
    store_.create(result);
    return ErrorCode::None;
  }
  const Structure* orig = store_.find(original);
  if (orig && store_.wouldCreateCycle(result, store_.children(original)))
    return report(ErrorCode::NetworkWouldBeCyclic, "CHANGE STRUCTURE IDENTIFIER");
  std::vector<Element> contents = orig ? store_.take(original) : std::vector<Element>{};
  store_.create(result);
  store_.assign(result, std::move(contents));
  if (orig) {
    bool posted = false;
    for (auto& [wsId, ws] : workstations_) posted = posted || ws->isPosted(original);
    if (open_ == original) {
      elementPointer_ = 0;
    } else if (!store_.isReferenced(original) && !posted) {
      store_.remove(original);
    }
    changed(original);
  }
  if (open_ == result) elementPointer_ = openSize();
  changed(result);
  return ErrorCode::None;
}

ErrorCode Phigs::changeStructureReferences(StructureId original, StructureId result) {
  if (original == result) return ErrorCode::None;
  if (store_.isReferenced(original)) {
    for (StructureId parent : store_.parents(original))
      if (store_.wouldCreateCycle(parent, {result}))
        return report(ErrorCode::NetworkWouldBeCyclic, "CHANGE STRUCTURE REFERENCES");
    const std::vector<StructureId> parents = store_.parents(original);
    store_.redirectReferences(original, result);
    for (StructureId parent : parents) changed(parent);
  }
  bool posted = false;
  for (auto& [wsId, ws] : workstations_) posted = posted || ws->isPosted(original);
  if (posted) {
    store_.create(result);
    movePostings(original, result);
  }
  return ErrorCode::None;
}

ErrorCode Phigs::changeStructureIdentifierAndReferences(StructureId original, StructureId result) {
  if (original == result) {
    store_.create(result);
    return ErrorCode::None;
  }
  constexpr std::string_view fn = "CHANGE STRUCTURE IDENTIFIER AND REFERENCES";
  const Structure* orig = store_.find(original);
  // A new cycle must run through `result` and one of its new children (the original's). One
  // closed by a redirected reference p → result would need child ⇝ p, but p → original → child
  // exists today, so that cycle would exist already. The result's current children are
  // discarded, so testing "p executes result" on today's graph would refuse valid calls.
  if (orig && store_.wouldCreateCycle(result, store_.children(original)))
    return report(ErrorCode::NetworkWouldBeCyclic, fn);
  std::vector<Element> contents = orig ? store_.take(original) : std::vector<Element>{};
  store_.create(result);
  store_.assign(result, std::move(contents));
  if (orig) {
    const std::vector<StructureId> parents = store_.parents(original);
    store_.redirectReferences(original, result);
    for (StructureId parent : parents) changed(parent);
    movePostings(original, result);
    if (open_ == original)
      elementPointer_ = 0;
    else
      store_.remove(original);
    changed(original);
  }
  if (open_ == result) elementPointer_ = openSize();
  changed(result);
  return ErrorCode::None;
}

ErrorCode Phigs::addElement(Element element) {
  const std::string_view fn = functionName(typeOf(element));
  if (!open_) return report(ErrorCode::RequiresStructureOpen, fn);
  if (const ErrorCode invalid = validate(element); invalid != ErrorCode::None) return report(invalid, fn);
  if (const StructureId* target = executedStructure(element))
    if (store_.wouldCreateCycle(*open_, {*target})) return report(ErrorCode::NetworkWouldBeCyclic, fn);
  if (editMode_ == EditMode::Insert || elementPointer_ == 0) {
    store_.insert(*open_, static_cast<std::size_t>(elementPointer_), std::move(element));
    ++elementPointer_;
    changed(*open_);
    return ErrorCode::None;
  }
  const auto at = static_cast<std::size_t>(elementPointer_ - 1);
  const bool moved = isTransformation(store_.find(*open_)->elements()[at]) && isTransformation(element);
  store_.replace(*open_, at, std::move(element));
  if (!moved) {
    changed(*open_);
    return ErrorCode::None;
  }
  for (auto& [wsId, ws] : workstations_) {
    if (!ws->posted_.empty()) ws->heldBackStructures_.insert(*open_);
    ws->transformationReplaced(*open_);
  }
  return ErrorCode::None;
}

ErrorCode Phigs::setConflictResolution(ConflictResolution archival, ConflictResolution retrieval) {
  auto valid = [](ConflictResolution r) {
    return r == ConflictResolution::Maintain || r == ConflictResolution::Abandon || r == ConflictResolution::Update;
  };
  if (!valid(archival) || !valid(retrieval)) return report(ErrorCode::EnumerationOutOfRange, "SET CONFLICT RESOLUTION");
  archivalResolution_ = archival;
  retrievalResolution_ = retrieval;
  return ErrorCode::None;
}

ErrorCode Phigs::retrieveAllStructures(const ArchivedStructures& archive) {
  std::vector<StructureId> all;
  all.reserve(archive.size());
  for (const auto& [id, elements] : archive) all.push_back(id);
  return retrieve(archive, all, "RETRIEVE ALL STRUCTURES");
}

ErrorCode Phigs::retrieveStructures(const ArchivedStructures& archive, const std::vector<StructureId>& requested) {
  return retrieve(archive, requested, "RETRIEVE STRUCTURES");
}

ErrorCode Phigs::retrieveStructureNetworks(const ArchivedStructures& archive, const std::vector<StructureId>& roots) {
  // Depth-first from the roots, in the order given, through the archive's own references.
  std::vector<StructureId> order, stack(roots.rbegin(), roots.rend());
  std::unordered_set<StructureId> seen;
  while (!stack.empty()) {
    const StructureId id = stack.back();
    stack.pop_back();
    if (!seen.insert(id).second) continue;
    order.push_back(id);
    if (const auto it = archive.find(id); it != archive.end())
      for (const Element& e : it->second)
        if (const StructureId* child = executedStructure(e); child && archive.contains(*child)) stack.push_back(*child);
  }
  return retrieve(archive, order, "RETRIEVE STRUCTURE NETWORKS");
}

ErrorCode Phigs::retrieve(const ArchivedStructures& archive, const std::vector<StructureId>& requested,
                          std::string_view fn) {
  // Decide everything first; change nothing until the whole retrieval is known to succeed.
  std::vector<StructureId> writes;  // structures whose content the archive replaces
  std::vector<StructureId> missing;
  std::unordered_set<StructureId> seen;
  for (StructureId id : requested) {
    if (!seen.insert(id).second) continue;
    const bool inArchive = archive.contains(id);
    const bool conflict = store_.exists(id);
    if (conflict && retrievalResolution_ == ConflictResolution::Abandon)
      return report(ErrorCode::ArchiveConflictAbandon, fn);
    if (conflict && retrievalResolution_ == ConflictResolution::Maintain) continue;
    if (inArchive)
      writes.push_back(id);
    else
      missing.push_back(id);
  }
  // The network after retrieval must be acyclic: written structures take their archived
  // children, every other structure keeps its own. Colour-marking DFS from the written ones.
  std::unordered_set<StructureId> written(writes.begin(), writes.end());
  auto childrenAfter = [&](StructureId s) {
    std::vector<StructureId> out;
    if (written.contains(s)) {
      for (const Element& e : archive.at(s))
        if (const StructureId* t = executedStructure(e)) out.push_back(*t);
    } else {
      out = store_.children(s);
    }
    return out;
  };
  {
    enum class Mark { Open, Done };
    std::unordered_map<StructureId, Mark> marks;
    for (StructureId start : writes) {
      if (marks.contains(start)) continue;
      std::vector<std::pair<StructureId, std::vector<StructureId>>> stack;
      stack.emplace_back(start, childrenAfter(start));
      marks[start] = Mark::Open;
      while (!stack.empty()) {
        auto& [node, pending] = stack.back();
        if (pending.empty()) {
          marks[node] = Mark::Done;
          stack.pop_back();
          continue;
        }
        const StructureId next = pending.back();
        pending.pop_back();
        const auto m = marks.find(next);
        if (m != marks.end()) {
          if (m->second == Mark::Open) return report(ErrorCode::NetworkWouldBeCyclic, fn);
          continue;
        }
        marks[next] = Mark::Open;
        stack.emplace_back(next, childrenAfter(next));
      }
    }
  }
  for (StructureId id : writes) {
    store_.create(id);
    store_.assign(id, archive.at(id));  // references to it and its postings stay
    changed(id);
  }
  for (StructureId id : missing) {
    // Not in the archive: an empty structure takes its place (UPDATE empties an existing one).
    if (store_.exists(id) && !store_.find(id)->empty()) {
      store_.take(id);
      changed(id);
    }
    store_.create(id);
  }
  if (open_) elementPointer_ = std::min(elementPointer_, openSize());
  if (!missing.empty()) return report(ErrorCode::ArchiveMissingCreatedEmpty, fn);
  return ErrorCode::None;
}

// ---------------------------------------------------------------- inquiries

Inquiry<int> Phigs::inquireElementPointer() const {
  if (!open_) return {ErrorCode::RequiresStructureOpen, 0};
  return {ErrorCode::None, elementPointer_};
}

Inquiry<ElementType> Phigs::inquireCurrentElementType() const {
  if (!open_) return {ErrorCode::RequiresStructureOpen, ElementType::Nil};
  return inquireElementType(*open_, elementPointer_);
}

Inquiry<std::optional<Element>> Phigs::inquireCurrentElementContent() const {
  if (!open_) return {ErrorCode::RequiresStructureOpen, std::nullopt};
  return inquireElementContent(*open_, elementPointer_);
}

Inquiry<ElementType> Phigs::inquireElementType(StructureId id, int n) const {
  const auto content = inquireElementContent(id, n);
  if (!content) return {content.error, ElementType::Nil};
  return {ErrorCode::None, content.value ? typeOf(*content.value) : ElementType::Nil};
}

Inquiry<std::optional<Element>> Phigs::inquireElementContent(StructureId id, int n) const {
  const Structure* s = store_.find(id);
  if (!s) return {ErrorCode::StructureDoesNotExist, std::nullopt};
  if (n < 0 || n > static_cast<int>(s->size())) return {ErrorCode::ElementDoesNotExist, std::nullopt};
  if (n == 0) return {ErrorCode::None, std::nullopt};
  return {ErrorCode::None, s->elements()[static_cast<std::size_t>(n - 1)]};
}

StructureStatus Phigs::inquireStructureStatus(StructureId id) const {
  const Structure* s = store_.find(id);
  if (!s) return StructureStatus::NonExistent;
  return s->empty() ? StructureStatus::Empty : StructureStatus::NotEmpty;
}

Inquiry<std::vector<Path>> Phigs::inquirePathsToAncestors(StructureId id, PathOrder order, int depth) const {
  if (!store_.exists(id)) return {ErrorCode::StructureDoesNotExist, {}};
  if (depth < 0) return {ErrorCode::PathDepthInvalid, {}};
  return {ErrorCode::None, store_.pathsToAncestors(id, order, depth)};
}

Inquiry<std::vector<Path>> Phigs::inquirePathsToDescendants(StructureId id, PathOrder order, int depth) const {
  if (!store_.exists(id)) return {ErrorCode::StructureDoesNotExist, {}};
  if (depth < 0) return {ErrorCode::PathDepthInvalid, {}};
  return {ErrorCode::None, store_.pathsToDescendants(id, order, depth)};
}

Inquiry<StructureStore::PathList> Phigs::inquirePathsToAncestors(StructureId id, PathOrder order, int depth,
                                                                 std::size_t maxPaths) const {
  if (!store_.exists(id)) return {ErrorCode::StructureDoesNotExist, {}};
  if (depth < 0) return {ErrorCode::PathDepthInvalid, {}};
  return {ErrorCode::None, store_.pathsToAncestors(id, order, depth, maxPaths)};
}

Inquiry<StructureStore::PathList> Phigs::inquirePathsToDescendants(StructureId id, PathOrder order, int depth,
                                                                   std::size_t maxPaths) const {
  if (!store_.exists(id)) return {ErrorCode::StructureDoesNotExist, {}};
  if (depth < 0) return {ErrorCode::PathDepthInvalid, {}};
  return {ErrorCode::None, store_.pathsToDescendants(id, order, depth, maxPaths)};
}

Inquiry<SearchResult> Phigs::elementSearch(StructureId id, int start, SearchDirection direction,
                                           const std::vector<ElementType>& include,
                                           const std::vector<ElementType>& exclude) const {
  const Structure* s = store_.find(id);
  if (!s) return {ErrorCode::StructureDoesNotExist, std::nullopt};
  const int n = static_cast<int>(s->size());
  auto listed = [](const std::vector<ElementType>& list, ElementType type) {
    return std::any_of(list.begin(), list.end(), [type](ElementType t) { return t == ElementType::All || t == type; });
  };
  const int step = direction == SearchDirection::Forward ? 1 : -1;
  for (int i = std::clamp(start, 0, n); i >= 0 && i <= n; i += step) {
    const ElementType type = i == 0 ? ElementType::Nil : typeOf(s->elements()[static_cast<std::size_t>(i - 1)]);
    if (listed(include, type) && !listed(exclude, type)) return {ErrorCode::None, i};
  }
  return {ErrorCode::None, std::nullopt};
}

// ---------------------------------------------------------------- workstations

void Phigs::registerWorkstationType(std::string type, WorkstationFactory factory, WorkstationDescription description) {
  // The state list's realized colours, views and patterns fall back on these entries.
  if (description.predefinedColours.size() < 2 || description.predefinedViews.empty() ||
      description.predefinedPatterns.empty())
    throw std::invalid_argument("workstation type " + type +
                                ": the description must predefine colours 0 and 1, view 0 and pattern 1");
  factories_[std::move(type)] =
      WorkstationType{std::move(factory), std::make_shared<const WorkstationDescription>(std::move(description))};
}

std::vector<std::string> Phigs::workstationTypes() const {
  std::vector<std::string> types;
  for (const auto& [name, f] : factories_) types.push_back(name);
  return types;
}

Workstation* Phigs::openWorkstationOrNull(WorkstationId id) const {
  const auto it = workstations_.find(id);
  return it == workstations_.end() ? nullptr : it->second.get();
}

Workstation* Phigs::workstation(WorkstationId id) const { return openWorkstationOrNull(id); }

ErrorCode Phigs::workstationStateError(WorkstationId id) const noexcept {
  // ISO: the operating state must be (PHOP, WSOP, *, *) — some workstation open (error 3) —
  // before the addressed one is looked for (error 54).
  if (workstations_.empty()) return ErrorCode::RequiresWorkstationOpen;
  return workstations_.contains(id) ? ErrorCode::None : ErrorCode::WorkstationNotOpen;
}

ErrorCode Phigs::requireOpenWorkstation(WorkstationId id, Workstation*& ws) const {
  const ErrorCode error = workstationStateError(id);
  ws = error == ErrorCode::None ? openWorkstationOrNull(id) : nullptr;
  return error;
}

ErrorCode Phigs::message(WorkstationId wsId, const std::string& text) {
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None) return report(e, "MESSAGE");
  ws->showMessage(text);
  return ErrorCode::None;
}

std::vector<WorkstationId> Phigs::inquireOpenWorkstations() const {
  std::vector<WorkstationId> ids;
  for (const auto& [id, ws] : workstations_) ids.push_back(id);
  return ids;
}

ErrorCode Phigs::openWorkstation(WorkstationId id, const std::string& type, const std::string& connection) {
  constexpr std::string_view fn = "OPEN WORKSTATION";
  if (toInt(id) < 0) return report(ErrorCode::WorkstationIdentifierInvalid, fn);
  if (workstations_.contains(id)) return report(ErrorCode::WorkstationIdentifierInUse, fn);
  const auto factory = factories_.find(type);
  if (factory == factories_.end()) return report(ErrorCode::WorkstationTypeInvalid, fn);
  if (static_cast<int>(workstations_.size()) >= maxOpenWorkstations) return report(ErrorCode::TooManyWorkstations, fn);
  std::unique_ptr<Workstation> ws;
  try {
    ws = factory->second.factory(id, connection);
  } catch (const std::exception&) {
    ws.reset();
  }
  if (!ws) return report(ErrorCode::WorkstationCannotOpen, fn);
  ws->describe(factory->second.description);
  workstations_.emplace(id, std::move(ws));
  return ErrorCode::None;
}

ErrorCode Phigs::closeWorkstation(WorkstationId id) {
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(id, ws); e != ErrorCode::None) return report(e, "CLOSE WORKSTATION");
  ws->close(*this);
  workstations_.erase(id);
  return ErrorCode::None;
}

ErrorCode Phigs::postStructure(WorkstationId wsId, StructureId id, double priority) {
  constexpr std::string_view fn = "POST STRUCTURE";
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None) return report(e, fn);
  if (!(priority >= 0.0 && priority <= 1.0)) return report(ErrorCode::DisplayPriorityOutOfRange, fn);
  store_.create(id);
  // Ascending priority; among equals the later posting goes last (is "higher").
  ws->posted_.post(id, priority);
  postingsChanged(*ws);
  return ErrorCode::None;
}

ErrorCode Phigs::unpostStructure(WorkstationId wsId, StructureId id) {
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None) return report(e, "UNPOST STRUCTURE");
  if (ws->posted_.unpost(id)) postingsChanged(*ws);
  return ErrorCode::None;
}

ErrorCode Phigs::unpostAllStructures(WorkstationId wsId) {
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None)
    return report(e, "UNPOST ALL STRUCTURES");
  if (ws->posted_.clear()) postingsChanged(*ws);
  return ErrorCode::None;
}

ErrorCode Phigs::updateWorkstation(WorkstationId wsId) {
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None)
    return report(e, "UPDATE WORKSTATION");
  makeRequestsCurrent(*ws);
  ws->update(*this);
  ws->pictureUpToDate();
  return ErrorCode::None;
}

ErrorCode Phigs::redrawAllStructures(WorkstationId wsId) {
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None)
    return report(e, "REDRAW ALL STRUCTURES");
  makeRequestsCurrent(*ws);
  ws->redraw(*this);
  ws->pictureUpToDate();
  return ErrorCode::None;
}

ErrorCode Phigs::setDisplayUpdateState(WorkstationId wsId, DeferralMode mode, ModificationMode modification) {
  constexpr std::string_view fn = "SET DISPLAY UPDATE STATE";
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None) return report(e, fn);
  const int v = static_cast<int>(mode), m = static_cast<int>(modification);
  if (v < 0 || v > 4 || m < 0 || m > 2) return report(ErrorCode::EnumerationOutOfRange, fn);
  ws->deferral_ = mode;
  ws->modification_ = modification;
  return ErrorCode::None;
}

Inquiry<DisplayUpdateState> Phigs::inquireDisplayUpdateState(WorkstationId wsId) const {
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None) return {e, {}};
  bool deferred = ws->heldBackChange_;
  if (!deferred && !ws->heldBackStructures_.empty()) {
    // An edit waits only if a posted network holds the edited structure.
    std::unordered_set<StructureId> seen;
    for (const PostedStructure& p : ws->posted_) {
      for (StructureId s : store_.network(p.structure)) seen.insert(s);
      if (std::any_of(ws->heldBackStructures_.begin(), ws->heldBackStructures_.end(),
                      [&](StructureId s) { return seen.contains(s); })) {
        deferred = true;
        break;
      }
    }
  }
  return {ErrorCode::None, DisplayUpdateState{ws->deferral_, ws->modification_, ws->displaySurfaceEmpty(),
                                              deferred ? VisualState::Deferred : VisualState::Correct}};
}

ErrorCode Phigs::setColourRepresentation(WorkstationId wsId, int index, const Colour& c) {
  constexpr std::string_view fn = "SET COLOUR REPRESENTATION";
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None) return report(e, fn);
  if (index < 0) return report(ErrorCode::ColourIndexInvalid, fn);
  if (!inRange(ws->colourModel_, c)) return report(ErrorCode::ColourOutOfRange, fn);
  if (!ws->colours_.contains(index) && static_cast<int>(ws->colours_.size()) >= ws->description().tableLengths.colours)
    return report(ErrorCode::TableFull, fn);
  ws->colours_[index] = toRgb(ws->colourModel_, c);
  representationChanged(*ws);
  return ErrorCode::None;
}

namespace {
bool hasOutput(const Workstation& ws) noexcept {
  const WorkstationCategory c = ws.description().category;
  return c == WorkstationCategory::Output || c == WorkstationCategory::Outin || c == WorkstationCategory::Mo;
}
}  // namespace

ErrorCode Phigs::setHlhsrMode(WorkstationId wsId, int mode) {
  constexpr std::string_view fn = "SET HLHSR MODE";
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None) return report(e, fn);
  if (!hasOutput(*ws)) return report(ErrorCode::WorkstationNoOutput, fn);
  const WorkstationDescription& d = ws->description();
  if (std::find(d.hlhsr.modes.begin(), d.hlhsr.modes.end(), mode) == d.hlhsr.modes.end())
    return report(ErrorCode::HlhsrModeNotAvailable, fn);
  ws->hlhsr_.requested = mode;
  ws->hlhsr_.pending = d.attributeDynamics.hlhsrMode != Dynamics::Imm && mode != ws->hlhsr_.current;
  if (!ws->hlhsr_.pending) ws->hlhsr_.current = mode;
  representationChanged(*ws);
  return ErrorCode::None;
}

ErrorCode Phigs::setColourModel(WorkstationId wsId, ColourModel model) {
  constexpr std::string_view fn = "SET COLOUR MODEL";
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None) return report(e, fn);
  if (!hasOutput(*ws)) return report(ErrorCode::WorkstationNoOutput, fn);
  const auto& models = ws->description().colourModels;
  if (std::find(models.begin(), models.end(), model) == models.end())
    return report(ErrorCode::ColourModelNotAvailable, fn);
  ws->colourModel_ = model;  // the table keeps its colours: nothing to redraw
  return ErrorCode::None;
}

Inquiry<ColourModel> Phigs::inquireColourModel(WorkstationId wsId) const {
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None) return {e, {}};
  if (!hasOutput(*ws)) return {ErrorCode::WorkstationNoOutput, {}};
  return {ErrorCode::None, ws->colourModel_};
}

Inquiry<HlhsrModeState> Phigs::inquireHlhsrMode(WorkstationId wsId) const {
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None) return {e, {}};
  if (!hasOutput(*ws)) return {ErrorCode::WorkstationNoOutput, {}};
  return {ErrorCode::None, ws->hlhsr_};
}

void Phigs::makeRequestsCurrent(Workstation& ws) {
  ws.hlhsr_.current = ws.hlhsr_.requested;
  ws.hlhsr_.pending = false;
}

namespace {
/// The first error of a bundle's values (after the index checks), or None.
bool listed(const std::vector<int>& types, int t) { return std::ranges::find(types, t) != types.end(); }
ErrorCode valuesError(const PolylineBundle& b, const WorkstationDescription& d) {
  if (!listed(d.polylineFacilities.types, b.linetype)) return ErrorCode::LinetypeNotAvailable;
  if (b.colourIndex < 0) return ErrorCode::ColourIndexInvalid;
  return argument::finiteOr(argument::finite(b.linewidthScaleFactor));
}
ErrorCode valuesError(const PolymarkerBundle& b, const WorkstationDescription& d) {
  if (!listed(d.polymarkerFacilities.types, b.markerType)) return ErrorCode::MarkerTypeNotAvailable;
  if (b.colourIndex < 0) return ErrorCode::ColourIndexInvalid;
  return argument::finiteOr(argument::finite(b.markerSizeScaleFactor));
}
ErrorCode valuesError(const TextBundle& b, const WorkstationDescription& d) {
  if (!isValid(b.precision)) return ErrorCode::EnumerationOutOfRange;
  if (std::ranges::find(d.textFacilities.fontPrecisions, TextFontPrecision{b.font, b.precision}) ==
      d.textFacilities.fontPrecisions.end())
    return ErrorCode::FontNotAvailable;
  if (b.colourIndex < 0) return ErrorCode::ColourIndexInvalid;
  return argument::finiteOr(argument::finite(b.characterExpansionFactor) && argument::finite(b.characterSpacing));
}
ErrorCode valuesError(const InteriorBundle& b, const WorkstationDescription&) {
  if (!isValid(b.style)) return ErrorCode::EnumerationOutOfRange;
  if (b.style == InteriorStyle::Pattern && b.styleIndex < 1) return ErrorCode::PatternIndexInvalid;
  if (b.colourIndex < 0) return ErrorCode::ColourIndexInvalid;
  return ErrorCode::None;
}
ErrorCode valuesError(const EdgeBundle& b, const WorkstationDescription& d) {
  if (!isValid(b.flag)) return ErrorCode::EnumerationOutOfRange;
  if (!listed(d.edgeFacilities.types, b.edgetype)) return ErrorCode::EdgetypeNotAvailable;
  if (b.colourIndex < 0) return ErrorCode::ColourIndexInvalid;
  return argument::finiteOr(argument::finite(b.edgewidthScaleFactor));
}
}  // namespace

template <class Bundle>
ErrorCode Phigs::setBundle(WorkstationId wsId, int index, const Bundle& bundle,
                           std::map<int, Bundle> BundleTables::*table, std::string_view fn) {
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None) return report(e, fn);
  if (index < 1) return report(ErrorCode::BundleIndexInvalid, fn);
  std::map<int, Bundle>& entries = ws->bundles_.*table;
  const StateTableLengths& lengths = ws->description().tableLengths;
  int length = 0;
  if constexpr (std::is_same_v<Bundle, PolylineBundle>)
    length = lengths.polylineBundles;
  else if constexpr (std::is_same_v<Bundle, PolymarkerBundle>)
    length = lengths.polymarkerBundles;
  else if constexpr (std::is_same_v<Bundle, TextBundle>)
    length = lengths.textBundles;
  else if constexpr (std::is_same_v<Bundle, InteriorBundle>)
    length = lengths.interiorBundles;
  else
    length = lengths.edgeBundles;
  if (!entries.contains(index) && static_cast<int>(entries.size()) >= length) return report(ErrorCode::TableFull, fn);
  if (const ErrorCode e = valuesError(bundle, ws->description()); e != ErrorCode::None) return report(e, fn);
  entries[index] = bundle;
  ws->representationChanged();
  return ErrorCode::None;
}

ErrorCode Phigs::setPolylineRepresentation(WorkstationId ws, int index, const PolylineBundle& b) {
  return setBundle(ws, index, b, &BundleTables::polyline, "SET POLYLINE REPRESENTATION");
}
ErrorCode Phigs::setPolymarkerRepresentation(WorkstationId ws, int index, const PolymarkerBundle& b) {
  return setBundle(ws, index, b, &BundleTables::polymarker, "SET POLYMARKER REPRESENTATION");
}
ErrorCode Phigs::setTextRepresentation(WorkstationId ws, int index, const TextBundle& b) {
  return setBundle(ws, index, b, &BundleTables::text, "SET TEXT REPRESENTATION");
}
ErrorCode Phigs::setInteriorRepresentation(WorkstationId ws, int index, const InteriorBundle& b) {
  return setBundle(ws, index, b, &BundleTables::interior, "SET INTERIOR REPRESENTATION");
}
ErrorCode Phigs::setEdgeRepresentation(WorkstationId ws, int index, const EdgeBundle& b) {
  return setBundle(ws, index, b, &BundleTables::edge, "SET EDGE REPRESENTATION");
}

template <class Bundle>
Inquiry<Bundle> Phigs::inquireBundle(WorkstationId wsId, int index, ReturnedValues type,
                                     std::map<int, Bundle> BundleTables::*table) const {
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None) return {e, {}};
  if (index < 1) return {ErrorCode::BundleIndexInvalid, {}};
  if (type != ReturnedValues::Set && type != ReturnedValues::Realized) return {ErrorCode::EnumerationOutOfRange, {}};
  const std::map<int, Bundle>& entries = ws->bundles_.*table;
  auto it = entries.find(index);
  if (it == entries.end()) {
    if (type == ReturnedValues::Set) return {ErrorCode::RepresentationNotDefined, {}};
    it = entries.find(1);  // every table holds bundle 1: it is predefined and cannot be removed
  }
  return {ErrorCode::None, it->second};
}

Inquiry<PolylineBundle> Phigs::inquirePolylineRepresentation(WorkstationId ws, int index, ReturnedValues t) const {
  return inquireBundle(ws, index, t, &BundleTables::polyline);
}
Inquiry<PolymarkerBundle> Phigs::inquirePolymarkerRepresentation(WorkstationId ws, int index, ReturnedValues t) const {
  return inquireBundle(ws, index, t, &BundleTables::polymarker);
}
Inquiry<TextBundle> Phigs::inquireTextRepresentation(WorkstationId ws, int index, ReturnedValues t) const {
  return inquireBundle(ws, index, t, &BundleTables::text);
}
Inquiry<InteriorBundle> Phigs::inquireInteriorRepresentation(WorkstationId ws, int index, ReturnedValues t) const {
  return inquireBundle(ws, index, t, &BundleTables::interior);
}
Inquiry<EdgeBundle> Phigs::inquireEdgeRepresentation(WorkstationId ws, int index, ReturnedValues t) const {
  return inquireBundle(ws, index, t, &BundleTables::edge);
}

ErrorCode Phigs::setPatternRepresentation(WorkstationId wsId, int index, const PatternRepresentation& p) {
  constexpr std::string_view fn = "SET PATTERN REPRESENTATION";
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None) return report(e, fn);
  if (index < 1) return report(ErrorCode::PatternIndexInvalid, fn);
  if (p.dx < 1 || p.dy < 1 || p.colours.size() != static_cast<std::size_t>(p.dx) * static_cast<std::size_t>(p.dy))
    return report(ErrorCode::PatternDimensionsInvalid, fn);
  for (int c : p.colours)
    if (c < 0) return report(ErrorCode::ColourIndexInvalid, fn);
  if (!ws->patterns_.contains(index) &&
      static_cast<int>(ws->patterns_.size()) >= ws->description().tableLengths.patterns)
    return report(ErrorCode::TableFull, fn);
  ws->patterns_[index] = p;
  representationChanged(*ws);
  return ErrorCode::None;
}

namespace {
bool validLimits(const Limit3& l) { return l.xmin < l.xmax && l.ymin < l.ymax && l.zmin <= l.zmax; }
bool withinUnitCube(const Limit3& l) {
  return l.xmin >= 0 && l.xmax <= 1 && l.ymin >= 0 && l.ymax <= 1 && l.zmin >= 0 && l.zmax <= 1;
}
}  // namespace

ErrorCode Phigs::setViewRepresentation3(WorkstationId wsId, int index, const ViewRepresentation3& v) {
  return setView(wsId, index, v, "SET VIEW REPRESENTATION 3");
}

ErrorCode Phigs::setViewRepresentation(WorkstationId wsId, int index, const ViewRepresentation& v) {
  return setView(wsId, index, expand2D(v), "SET VIEW REPRESENTATION");
}

ErrorCode Phigs::setView(WorkstationId wsId, int index, const ViewRepresentation3& v, std::string_view fn) {
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None) return report(e, fn);
  if (index < 1) return report(ErrorCode::ViewIndexNotSettable, fn);
  if (!ws->views_.contains(index) && static_cast<int>(ws->views_.size()) >= ws->description().tableLengths.views)
    return report(ErrorCode::ViewTableFull, fn);
  if (!validLimits(v.clipLimits)) return report(ErrorCode::ViewClippingLimitsInvalid, fn);
  if (!withinUnitCube(v.clipLimits)) return report(ErrorCode::ViewClippingLimitsOutsideNpc, fn);
  if (!isFinite(v.orientation) || !isFinite(v.mapping)) return report(ErrorCode::ValueNotFinite, fn);
  ws->views_[index] = v;
  representationChanged(*ws);
  return ErrorCode::None;
}

ErrorCode Phigs::setWorkstationWindow3(WorkstationId wsId, const Limit3& window) {
  return setWindow(wsId, window, "SET WORKSTATION WINDOW 3");
}

namespace {
/// A 2D window or viewport with the z range of the current 3D one.
Limit3 withZ(const Limit2& l, const Limit3& current) {
  return {l.xmin, l.xmax, l.ymin, l.ymax, current.zmin, current.zmax};
}
}  // namespace

ErrorCode Phigs::setWorkstationWindow(WorkstationId wsId, const Limit2& w) {
  const Workstation* ws = openWorkstationOrNull(wsId);
  return setWindow(wsId, withZ(w, ws ? ws->window() : Limit3{}), "SET WORKSTATION WINDOW");
}

ErrorCode Phigs::setWindow(WorkstationId wsId, const Limit3& window, std::string_view fn) {
  return setLimits(wsId, window, &Workstation::window_, ErrorCode::WindowInvalid,
                   ErrorCode::WorkstationWindowOutsideNpc, fn);
}

ErrorCode Phigs::setWorkstationViewport3(WorkstationId wsId, const Limit3& viewport) {
  return setViewport(wsId, viewport, "SET WORKSTATION VIEWPORT 3");
}

ErrorCode Phigs::setWorkstationViewport(WorkstationId wsId, const Limit2& v) {
  const Workstation* ws = openWorkstationOrNull(wsId);
  return setViewport(wsId, withZ(v, ws ? ws->viewport() : Limit3{}), "SET WORKSTATION VIEWPORT");
}

ErrorCode Phigs::setViewport(WorkstationId wsId, const Limit3& viewport, std::string_view fn) {
  // Device coordinates are normalised to the display surface: [0,1] in x, y and z.
  return setLimits(wsId, viewport, &Workstation::viewport_, ErrorCode::ViewportInvalid,
                   ErrorCode::WorkstationViewportOutsideDisplay, fn);
}

ErrorCode Phigs::setLimits(WorkstationId wsId, const Limit3& limits, Limit3 Workstation::*member, ErrorCode invalid,
                           ErrorCode outside, std::string_view fn) {
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None) return report(e, fn);
  if (!validLimits(limits)) return report(invalid, fn);
  if (!withinUnitCube(limits)) return report(outside, fn);
  ws->*member = limits;
  representationChanged(*ws);
  return ErrorCode::None;
}

ErrorCode Phigs::setInvisibilityFilter(WorkstationId wsId, const Filter& f) {
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None)
    return report(e, "SET INVISIBILITY FILTER");
  ws->invisibility_ = f;
  representationChanged(*ws);
  return ErrorCode::None;
}

ErrorCode Phigs::setHighlightingFilter(WorkstationId wsId, const Filter& f) {
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None)
    return report(e, "SET HIGHLIGHTING FILTER");
  ws->highlighting_ = f;
  representationChanged(*ws);
  return ErrorCode::None;
}

ErrorCode Phigs::setPickFilter(WorkstationId wsId, const Filter& f) {
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None) return report(e, "SET PICK FILTER");
  ws->pick_ = f;
  return ErrorCode::None;
}

Inquiry<std::vector<PostedStructure>> Phigs::inquirePostedStructures(WorkstationId wsId) const {
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None) return {e, {}};
  return {ErrorCode::None, ws->posted_.toVector()};
}

Inquiry<std::vector<WorkstationId>> Phigs::inquireSetOfWorkstationsToWhichPosted(StructureId id) const {
  if (!store_.exists(id)) return {ErrorCode::StructureDoesNotExist, {}};
  std::vector<WorkstationId> out;
  for (const auto& [wsId, ws] : workstations_)
    if (ws->isPosted(id)) out.push_back(wsId);
  return {ErrorCode::None, out};
}

Inquiry<std::optional<PickPath>> Phigs::pick(WorkstationId wsId, double x, double y) const {
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None) return {e, std::nullopt};
  if (!ws->hasPickDevice()) return {ErrorCode::WorkstationNotOutin, std::nullopt};
  return {ErrorCode::None, ws->pick(*this, x, y)};
}

Inquiry<Colour> Phigs::inquireColourRepresentation(WorkstationId wsId, int index) const {
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None) return {e, {}};
  if (index < 0) return {ErrorCode::ColourIndexInvalid, {}};
  return {ErrorCode::None, fromRgb(ws->colourModel_, ws->realizedColour(index))};
}

Inquiry<PatternRepresentation> Phigs::inquirePatternRepresentation(WorkstationId wsId, int index) const {
  Workstation* ws = nullptr;
  if (const ErrorCode e = requireOpenWorkstation(wsId, ws); e != ErrorCode::None) return {e, {}};
  if (index < 1) return {ErrorCode::PatternIndexInvalid, {}};
  return {ErrorCode::None, ws->realizedPattern(index)};
}

}  // namespace phigs
