#include <phigs/trace.hpp>

#include <phigs/trace_arguments.hpp>

#include <phigs/compose.hpp>

#include <cctype>
#include <sstream>
#include <type_traits>

namespace phigs {

namespace {

std::string matrixName(const std::string& name, const TraversalContext& at) {
  if (!name.empty()) return name;
  return "M" + std::to_string(toInt(at.structure)) + "." + std::to_string(at.element);
}

/// The text inside a row label's parentheses for elements other than transformations.
std::string arguments(const Element& element) {
  return std::visit(
      [](const auto& e) -> std::string {
        using T = std::decay_t<decltype(e)>;
        if constexpr (T::kind == ElementKind::LocalTransformation || T::kind == ElementKind::GlobalTransformation)
          return {};  // transformations have rows of their own (TraceRecorder::element)
        else
          return traceArguments(e);
      },
      element);
}

/// The current WC modelling clipping volume, as rows of the clipping elements show it:
/// "wc all" or "wc (x,y,z)/(nx,ny,nz) ..." (point/normal per half-space).
std::string worldVolume(const TraversalState& state) {
  const auto volume = state.modellingClippingVolume();
  if (volume.empty()) return "wc all";
  std::string out = "wc";
  for (const HalfSpace3& h : volume)
    out += " (" + argument::traceCoordinates(h.point) + ")/(" + argument::traceCoordinates(h.normal) + ")";
  return out;
}

}  // namespace

void TraceRecorder::add(std::string op, std::string label, const TraversalContext& at, const TraversalState& s) {
  if (truncated_) return;
  if (rows_.size() == rowLimit_) {
    truncated_ = true;
    TraceRow last;
    last.op = "truncated";
    last.label = "truncated(after " + std::to_string(rowLimit_) + " rows)";
    rows_.push_back(std::move(last));
    stopTraversal();
    return;
  }
  rows_.push_back(TraceRow{std::move(op), std::move(label), at.structure, at.element, at.depth, s.local(), s.global(),
                           s.composite(), current_.local, current_.global, current_.composite, false});
}

void TraceRecorder::beginPosted(StructureId root, const TraversalState& state) {
  current_ = Symbolic{};
  saved_.clear();
  const TraversalContext at{root, 0, 0, {}};
  add("post", "post(" + std::to_string(toInt(root)) + ")", at, state);
}

void TraceRecorder::element(const TraversalContext& at, const Element& element, const TraversalState& state) {
  Symbolic& c = current_;
  std::visit(
      [&](const auto& e) {
        using T = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<T, SetLocalTransformation3> || std::is_same_v<T, SetLocalTransformation>) {
          const SymbolicMatrix factor(matrixName(e.name, at));  // a long name is shortened
          c.local = composeLocalTransformation(c.local, factor, e.compose);
          c.composite = c.global * c.local;
          add("local", "local(" + factor.toString() + "," + std::string(toString(e.compose)) + ")", at, state);
        } else if constexpr (std::is_same_v<T, SetGlobalTransformation3> ||
                             std::is_same_v<T, SetGlobalTransformation>) {
          c.global = SymbolicMatrix(matrixName(e.name, at));
          c.composite = c.global * c.local;
          add("global", "global(" + c.global.toString() + ")", at, state);
        } else if constexpr (T::kind == ElementKind::ModellingClipping) {
          const std::string op = traceName(typeOf(element));
          const std::string args = arguments(element);
          add(op, op + "(" + args + (args.empty() ? "" : ";") + worldVolume(state) + ")", at, state);
        } else {
          const std::string op = traceName(typeOf(element));
          add(op, op + "(" + arguments(element) + ")", at, state);
        }
      },
      element);
}

void TraceRecorder::primitive(const TraversalContext& at, const Element& element, const TraversalState& state) {
  const std::string op = traceName(typeOf(element));
  const std::size_t before = rows_.size();
  add(op, op + "(" + arguments(element) + ")", at, state);
  if (rows_.size() > before && !truncated_) rows_.back().primitive = true;
}

void TraceRecorder::execute(const TraversalContext& at, StructureId child, const TraversalState& state) {
  saved_.push_back(current_);
  enterStructure(current_.local, current_.global, current_.composite, SymbolicMatrix{});
  add("execute", "execute(" + std::to_string(toInt(child)) + ")", at, state);
}

void TraceRecorder::returned(const TraversalContext& at, StructureId child, const TraversalState& state) {
  current_ = saved_.back();
  saved_.pop_back();
  add("return", "return(" + std::to_string(toInt(child)) + "->" + std::to_string(toInt(at.structure)) + ")", at, state);
}

std::vector<TraceRow> traceStructure(const StructureStore& store, StructureId root, std::size_t rowLimit) {
  TraceRecorder recorder(rowLimit);
  Traverser(store).traverse(root, recorder);
  return recorder.take();
}

std::vector<TraceRow> traceWorkstation(const StructureStore& store, const Workstation& ws, std::size_t rowLimit) {
  TraceRecorder recorder(rowLimit);
  Traverser(store).traversePosted(ws, recorder);
  return recorder.take();
}

bool isTruncated(const std::vector<TraceRow>& rows) noexcept { return !rows.empty() && rows.back().op == "truncated"; }

void TraceWorkstation::update(const Phigs& phigs) {
  std::vector<TraceRow> rows;
  for (std::string& text : unshownMessages_) {
    TraceRow row;
    row.op = "message";
    row.label = std::move(text);
    rows.push_back(std::move(row));
  }
  unshownMessages_.clear();
  std::vector<TraceRow> traversal = traceWorkstation(phigs.store(), *this, rowLimit_);
  rows.insert(rows.end(), std::make_move_iterator(traversal.begin()), std::make_move_iterator(traversal.end()));
  trace_ = std::move(rows);
  ++updates_;
}

void TraceWorkstation::showMessage(const std::string& text) {
  Workstation::showMessage(text);
  unshownMessages_.push_back(text);
}

void registerTraceWorkstation(Phigs& phigs, std::size_t rowLimit) {
  phigs.registerWorkstationType("trace", [rowLimit](WorkstationId id, const std::string&) {
    return std::make_unique<TraceWorkstation>(id, rowLimit);
  });
}

}  // namespace phigs
