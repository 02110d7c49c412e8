#pragma once
/// \file The structure program interpreter: runs a Program against a PHIGS session.
///
/// The host (a `phigs` subcommand, a test, the VTK viewer) owns the `Phigs` session, registers
/// the workstation types it offers, and chooses how the program talks to it: the workstation
/// type `POST STRUCTURE (id)` opens implicitly, whether undefined matrices are symbols, and
/// hooks for SLEEP and UPDATE WORKSTATION (an animation loop redraws there).
#include <phigs/animation/animation.hpp>
#include <phigs/files/file_lock.hpp>
#include <phigs/phigs.hpp>
#include <phigs/script/archive_file.hpp>
#include <phigs/script/ast.hpp>

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace phigs::script {

/// How the interpreter treats the program.
struct ScriptOptions {
  /// Undefined matrix names are symbols (identity value + the name) instead of errors.
  bool symbolic = false;
  /// A PHIGS error raised by a statement stops the run (ScriptError of kind Phigs).
  bool strict = false;
  /// The type of workstation 1 when `POST STRUCTURE (id)` finds it closed, and of
  /// `OPEN WORKSTATION (id)` without a type.
  std::string defaultWorkstationType = "trace";
  /// Upper bound on FOR loop iterations in one run, so that no program runs forever.
  std::uint64_t maxLoopIterations = 10'000'000;
  /// Programs may read and write files: OPEN ARCHIVE FILE, and OPEN WORKSTATION with a
  /// connection that names a file (a PNG). A host running untrusted text (the fuzzer, --no-files)
  /// turns this off: OPEN ARCHIVE FILE then fails with error 400, such an OPEN WORKSTATION with 55.
  bool allowArchiveFiles = true;
};

/// Callbacks into the host; empty functions are no-ops.
struct ScriptHooks {
  /// SLEEP (ms): an animating host waits and processes its events here.
  std::function<void(double milliseconds)> sleep;
  /// Called after UPDATE WORKSTATION (ws) succeeded.
  std::function<void(WorkstationId)> workstationUpdated;
};

/// A matrix value: 4×4 (3D) or 3×3 (2D); a symbol is an undefined name (identity, any size).
struct MatrixValue {
  bool twoD = false;
  bool symbol = false;
  Matrix4 matrix3D{1.0};
  Matrix3 matrix2D{1.0};
};

/// Executes programs statement by statement. PHIGS errors raised by a statement are printed
/// as "file:line:col: error N in FUNCTION: ISO text" to the diagnostics stream and the run
/// continues (or stops, with `strict`). Inquiries print their results to the output stream.
class Interpreter {
 public:
  /// Installs an error handler on `phigs` for the interpreter's lifetime.
  Interpreter(Phigs& phigs, ScriptOptions options, ScriptHooks hooks, std::ostream& out, std::ostream& diagnostics);
  ~Interpreter();
  Interpreter(const Interpreter&) = delete;
  Interpreter& operator=(const Interpreter&) = delete;

  /// Checks every statement name and argument count, then runs the program. Throws
  /// ScriptError on a semantic error or (strict) a PHIGS error. Matrices and variables persist
  /// across calls, so several files can run in one session.
  void run(const Program& program);

  /// PHIGS errors (not warnings) reported so far.
  int phigsErrorCount() const noexcept { return phigsErrors_; }
  /// The named matrices defined so far.
  const std::map<std::string, MatrixValue>& matrices() const noexcept { return matrices_; }
  /// The session the program drives.
  Phigs& phigs() noexcept { return phigs_; }
  /// The options given by the host.
  const ScriptOptions& options() const noexcept { return options_; }
  /// Where inquiries print.
  std::ostream& out() noexcept { return out_; }

  // ---- Argument evaluation, used by the statement table (statements.cpp)
  /// Evaluates a numeric expression (loop variables, + - * /, PI); must be finite.
  double number(const Expr& e) const;
  /// An angle in radians: degrees unless written with `rad`.
  double angle(const Expr& e) const;
  /// An integer argument in the int range.
  int integer(const Expr& e) const;
  /// A point/vector: a tuple of `n` numbers.
  std::vector<double> tuple(const Expr& e, std::size_t n) const;
  /// A 3D point (x, y, z).
  Point3 point3(const Expr& e) const;
  /// A 2D point (x, y).
  Point2 point2(const Expr& e) const;
  /// A list of points: a tuple of point tuples, or a single point tuple.
  std::vector<Point3> points3(const Expr& e) const;
  /// The 2D form of points3.
  std::vector<Point2> points2(const Expr& e) const;
  /// A list of integers: a tuple of integers, the empty tuple, or one integer.
  std::vector<int> integers(const Expr& e) const;
  /// A list of numbers: a tuple of numbers, the empty tuple, or one number.
  std::vector<double> numbers(const Expr& e) const;
  /// A string argument.
  const std::string& string(const Expr& e) const;
  /// A keyword argument: upper-case name, checked against `allowed`; returns its index.
  int keyword(const Expr& e, const std::vector<std::vector<std::string>>& allowed, const std::string& what) const;
  /// Evaluates a matrix expression.
  MatrixValue matrix(const Expr& e) const;
  /// A 4×4 matrix argument (a symbol gives the identity).
  Matrix4 matrix3D(const Expr& e) const;
  /// A 3×3 matrix argument (a symbol gives the identity).
  Matrix3 matrix2D(const Expr& e) const;
  /// The name an element created from `e` carries: the matrix name if `e` is a bare name.
  std::string matrixName(const Expr& e) const;

  /// Raises a PHIGS error for the current statement from a utility that failed (e.g. a view
  /// matrix evaluation); the statement is abandoned.
  [[noreturn]] void utilityFailed(ErrorCode code, const std::string& function) const;
  /// Where the statement being run starts (for errors a statement raises about itself).
  SourceLocation statementLocation() const;
  /// Reports a PHIGS error of the current statement (as the session's error handler does);
  /// `detail`, if given, is printed on the next line (e.g. where an archive file is damaged).
  void reportPhigsError(ErrorCode code, std::string_view function, std::string_view detail = {});
  /// An error raised while ERROR HANDLING MODE is OFF: not printed, but with `strict` it still
  /// stops the run (the host asked to stop at the first error, whatever the program says).
  void silencedPhigsError(ErrorCode code, std::string_view function);

  /// An archive file opened by OPEN ARCHIVE FILE: where it is and the structures it holds
  /// (read when opened; written back, atomically, by every function that changes it), locked
  /// against other sessions until CLOSE ARCHIVE FILE or the end of the session.
  using OpenArchive = ArchiveFile;
  /// Open archive files by archive identifier.
  std::map<int, OpenArchive>& archives() noexcept { return archives_; }
  /// The hooks given by the host.
  const ScriptHooks& hooks() const noexcept { return hooks_; }
  /// The animation the program's TIME SENSOR, … INTERPOLATOR, … TARGET and ROUTE statements
  /// built (docs/animation.md); the host applies it at the times it shows.
  animation::Animation& animation() noexcept { return animation_; }
  const animation::Animation& animation() const noexcept { return animation_; }

 private:
  struct Abandon {};  ///< thrown by utilityFailed: the statement is ignored, as PHIGS does
  void check(const std::vector<Statement>& statements) const;
  void execute(const std::vector<Statement>& statements);
  void executeOne(const Statement& s);
  void loop(const Statement& s);
  void call(const Statement& s);
  double variable(const Expr& e) const;

  Phigs& phigs_;
  ScriptOptions options_;
  ScriptHooks hooks_;
  std::ostream& out_;
  std::ostream& diagnostics_;
  std::map<std::string, MatrixValue> matrices_;
  std::map<std::string, double> variables_;
  std::map<int, OpenArchive> archives_;
  animation::Animation animation_;
  const Statement* current_ = nullptr;
  std::uint64_t iterations_ = 0;
  int phigsErrors_ = 0;
  std::optional<ScriptError> strictFailure_;  ///< raised after the failing statement returns
};

}  // namespace phigs::script
