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

/// The symbolic matrix of a factor: its element's name, or one made of where it is.
SymbolicMatrix factorMatrix(const ModellingFactor& f) {
  const std::string& name = std::visit(
      [](const auto& e) -> const std::string& {
        using T = std::decay_t<decltype(e)>;
        if constexpr (T::kind == ElementKind::LocalTransformation || T::kind == ElementKind::GlobalTransformation) {
          return e.name;
        } else {
          static const std::string none;
          return none;  // factors are transformation elements
        }
      },
      *f.source);
  return SymbolicMatrix(matrixName(name, TraversalContext{f.structure, f.element, 0, {}}));
}

ComposeType composeOf(const ModellingFactor& f) {
  return std::visit(
      [](const auto& e) {
        using T = std::decay_t<decltype(e)>;
        if constexpr (T::kind == ElementKind::LocalTransformation)
          return e.compose;
        else
          return ComposeType::Replace;  // local factors are local transformations
      },
      *f.source);
}

}  // namespace

const TraceRecorder::Symbolic& TraceRecorder::symbolic(const TraversalState& s) {
  static const Symbolic identities;
  const ModellingFactors* factors = s.modellingFactors();
  if (!factors || factors->levels.empty()) return identities;  // a state not from a traversal
  const std::size_t depth = factors->levels.size();
  if (levels_.size() < depth) levels_.resize(depth);
  for (std::size_t d = 0; d < depth; ++d) {
    const ModellingLevel& level = factors->levels[d];
    const std::size_t end = d + 1 < depth ? factors->levels[d + 1].firstLocal : factors->local.size();
    const std::span<const ModellingFactor> local(factors->local.data() + level.firstLocal, end - level.firstLocal);
    const int firstLocal = local.empty() ? 0 : local.front().element;
    LevelMatrices& m = levels_[d];
    Symbolic& c = m.matrices;
    bool changed = false;
    if (m.instance != level.instance) {
      // A level entered since: what EXECUTE gave it (G ← the parent's C, L ← I), or the root's I.
      const Symbolic& parent = d > 0 ? levels_[d - 1].matrices : identities;
      enterStructure(c.local, c.global, parent.composite, SymbolicMatrix{});
      c.composite = parent.composite;
      m.instance = level.instance;
      m.globalElement = m.firstLocalElement = 0;
      m.localFactors = 0;
    }
    if (level.global.source && m.globalElement != level.global.element) {
      c.global = factorMatrix(level.global);
      m.globalElement = level.global.element;
      changed = true;
    }
    if (m.firstLocalElement != firstLocal || m.localFactors > local.size()) {  // a REPLACE since
      c.local = SymbolicMatrix{};
      m.firstLocalElement = firstLocal;
      m.localFactors = 0;
      changed = true;
    }
    for (; m.localFactors < local.size(); ++m.localFactors) {
      const ModellingFactor& f = local[m.localFactors];
      c.local = composeLocalTransformation(c.local, factorMatrix(f), composeOf(f));
      changed = true;
    }
    if (changed) c.composite = c.global * c.local;
  }
  return levels_[depth - 1].matrices;
}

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
  const Symbolic& m = symbolic(s);
  rows_.push_back(TraceRow{std::move(op), std::move(label), at.structure, at.element, at.depth, s.local(), s.global(),
                           s.composite(), m.local, m.global, m.composite, false});
}

void TraceRecorder::beginPosted(StructureId root, const TraversalState& state) {
  levels_.clear();  // a new traversal numbers its levels anew
  const TraversalContext at{root, 0, 0, {}};
  add("post", "post(" + std::to_string(toInt(root)) + ")", at, state);
}

void TraceRecorder::element(const TraversalContext& at, const Element& element, const TraversalState& state) {
  std::visit(
      [&](const auto& e) {
        using T = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<T, SetLocalTransformation3> || std::is_same_v<T, SetLocalTransformation>) {
          const SymbolicMatrix factor(matrixName(e.name, at));  // a long name is shortened
          add("local", "local(" + factor.toString() + "," + std::string(toString(e.compose)) + ")", at, state);
        } else if constexpr (std::is_same_v<T, SetGlobalTransformation3> ||
                             std::is_same_v<T, SetGlobalTransformation>) {
          add("global", "global(" + SymbolicMatrix(matrixName(e.name, at)).toString() + ")", at, state);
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
  add("execute", "execute(" + std::to_string(toInt(child)) + ")", at, state);
}

void TraceRecorder::returned(const TraversalContext& at, StructureId child, const TraversalState& state) {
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
