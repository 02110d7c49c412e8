#pragma once
/// \file Traversal traces: one row per traversal step with L, G and C, numeric and symbolic;
/// the trace workstation; and the table / JSON / CSV formats.
#include <phigs/phigs.hpp>
#include <phigs/symbolic_matrix.hpp>
#include <phigs/traverser.hpp>

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace phigs {

/// One traversal step.
struct TraceRow {
  std::string op;           ///< post, local, global, execute, return, or the element's trace name
  std::string label;        ///< post(4), local(L41,REPLACE), global(G41), execute(6), return(6->4)
  StructureId structure{};  ///< the structure the step happened in (the parent, for return)
  int element = 0;          ///< element number (of the EXECUTE element, for return; 0 for post)
  int depth = 0;
  Matrix4 local{1.0}, global{1.0}, composite{1.0};
  SymbolicMatrix symbolicLocal, symbolicGlobal, symbolicComposite;
  bool primitive = false;  ///< the step drew an output primitive (a primitive event of the traversal)
};

/// Traces stop after this many rows unless told otherwise (a row takes 0.5–1 KB, so this bounds
/// a trace near 1 GB). A network's instance count can grow exponentially with its size.
inline constexpr std::size_t defaultTraceRowLimit = 1'000'000;

/// Observer that records a trace. Symbolic matrices are made of the factors the traverser reports
/// (TraversalState::modellingFactors) with compose.hpp's rules, the ones the numeric matrices
/// follow; an anonymous matrix is named after its element, e.g. `M4.2`. After `rowLimit` rows it
/// stops the traversal and appends one last row, op "truncated".
class TraceRecorder : public TraversalObserver {
 public:
  explicit TraceRecorder(std::size_t rowLimit = defaultTraceRowLimit) : rowLimit_(rowLimit) {}
  const std::vector<TraceRow>& rows() const noexcept { return rows_; }
  /// True when the row limit stopped the traversal.
  bool truncated() const noexcept { return truncated_; }
  std::vector<TraceRow> take() { return std::move(rows_); }
  void clear() { rows_.clear(); }

  /// Every event, and the state's modelling factors.
  TraversalEvents wantedEvents() const override { return TraversalEvents::All | TraversalEvents::ModellingFactors; }

  void beginPosted(StructureId root, const TraversalState& state) override;
  void element(const TraversalContext& at, const Element& e, const TraversalState& state) override;
  void primitive(const TraversalContext& at, const Element& e, const TraversalState& state) override;
  void execute(const TraversalContext& at, StructureId child, const TraversalState& state) override;
  void returned(const TraversalContext& at, StructureId child, const TraversalState& state) override;

 private:
  struct Symbolic {
    SymbolicMatrix local, global, composite;
  };
  /// The symbolic matrices of one path level, and the factors they were made of: a row extends
  /// them by the factors added since (a structure of n PRECONCATENATEs costs n products, not n²).
  struct LevelMatrices {
    std::uint64_t instance = ~std::uint64_t{0};  ///< ModellingLevel::instance; none yet
    int globalElement = 0;                       ///< the level's global factor (0: inherited)
    int firstLocalElement = 0;                   ///< its first local factor (0: none)
    std::size_t localFactors = 0;                ///< how many local factors L is made of
    Symbolic matrices;
  };
  /// L, G and C of the current level, from the state's modelling factors.
  const Symbolic& symbolic(const TraversalState& s);
  void add(std::string op, std::string label, const TraversalContext& at, const TraversalState& s);
  std::size_t rowLimit_;
  bool truncated_ = false;
  std::vector<TraceRow> rows_;
  std::vector<LevelMatrices> levels_;  ///< by depth; entries beyond the current depth are stale
};

/// Traces one posted structure.
std::vector<TraceRow> traceStructure(const StructureStore& store, StructureId root,
                                     std::size_t rowLimit = defaultTraceRowLimit);
/// Traces everything posted on a workstation, in priority order.
std::vector<TraceRow> traceWorkstation(const StructureStore& store, const Workstation& ws,
                                       std::size_t rowLimit = defaultTraceRowLimit);
/// True when a trace ends in the "truncated" row of a row limit.
bool isTruncated(const std::vector<TraceRow>& rows) noexcept;

/// The "trace" workstation type: UPDATE WORKSTATION (and CLOSE) traverses what is posted and
/// keeps the trace of that traversal.
class TraceWorkstation : public Workstation {
 public:
  explicit TraceWorkstation(WorkstationId id, std::size_t rowLimit = defaultTraceRowLimit)
      : Workstation(id, "trace"), rowLimit_(rowLimit) {}
  void update(const Phigs& phigs) override;
  /// CLOSE WORKSTATION's implicit update is skipped: its trace would be destroyed with the
  /// workstation unread, and tracing an exponential network to the row limit takes seconds.
  void close(const Phigs&) override {}
  /// MESSAGE: the next trace starts with a row "message" whose label is the text.
  void showMessage(const std::string& text) override;
  const std::vector<TraceRow>& lastTrace() const noexcept { return trace_; }
  int updates() const noexcept { return updates_; }

 private:
  std::size_t rowLimit_;
  std::vector<TraceRow> trace_;
  std::vector<std::string> unshownMessages_;
  int updates_ = 0;
};

/// Registers the "trace" workstation type with a PHIGS session.
void registerTraceWorkstation(Phigs& phigs, std::size_t rowLimit = defaultTraceRowLimit);

enum class MatrixMode { Numeric, Symbolic };

/// The textbook layout: Operation | Local | Global | Composite, one line per row.
void writeTable(std::ostream& out, const std::vector<TraceRow>& rows, MatrixMode mode);
/// {"rows": [{"op", "label", "structure", "element", "depth", "local", "global", "composite"}]}
/// with matrices as 16 numbers, row-major (numeric) or strings (symbolic).
/// With `time` (an animation's time in seconds), every row also carries "time".
void writeJson(std::ostream& out, const std::vector<TraceRow>& rows, MatrixMode mode,
               std::optional<double> time = std::nullopt);
/// One header line, then op,label,structure,element,depth,local,global,composite.
void writeCsv(std::ostream& out, const std::vector<TraceRow>& rows, MatrixMode mode);
/// A matrix printed row-major: "[1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 0 1]" (6 significant digits).
std::string formatMatrix(const Matrix4& m);

}  // namespace phigs
