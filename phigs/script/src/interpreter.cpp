#include <phigs/script/interpreter.hpp>

#include <phigs/script/statements.hpp>

#include "case_folding.hpp"

#include <cmath>
#include <iostream>
#include <limits>
#include <new>
#include <numbers>

namespace phigs::script {

namespace {

using detail::upper;

std::string kindName(const Expr& e) {
  switch (e.kind) {
    case Expr::Kind::Number:
      return "a number";
    case Expr::Kind::Name:
      return "the name '" + e.text + "'";
    case Expr::Kind::String:
      return "a string";
    case Expr::Kind::Tuple:
      return "a list of " + std::to_string(e.items.size());
    case Expr::Kind::MatrixLiteral:
      return "a matrix";
    case Expr::Kind::Call:
      return "'" + e.text + " (...)'";
    case Expr::Kind::Binary:
      return "an expression";
    case Expr::Kind::Negate:
      return "an expression";
    case Expr::Kind::Unit:
      return "an angle";
  }
  return "a value";
}

std::string plural(std::size_t n, const char* word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); }

/// Levenshtein distance, for "did you mean" suggestions.
std::size_t distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

template <class Table>
std::string suggestion(const Table& table, const std::string& name) {
  if (name.size() > 80) return {};
  std::string best;
  std::size_t bestDistance = std::max<std::size_t>(3, name.size() / 4) + 1;
  for (const auto& [candidate, info] : table) {
    const std::size_t d = distance(name, candidate);
    if (d < bestDistance) {
      bestDistance = d;
      best = candidate;
    }
  }
  return best.empty() ? std::string() : " (did you mean '" + best + "'?)";
}

std::string shown(const std::string& name) { return name.size() > 60 ? name.substr(0, 60) + "..." : name; }

std::string arityMessage(const std::string& name, std::size_t min, std::size_t max, const std::string& parameters,
                         std::size_t given) {
  std::string expects;
  if (max == min)
    expects = plural(min, "argument");
  else if (max == SIZE_MAX)
    expects = "at least " + plural(min, "argument");
  else
    expects = std::to_string(min) + " to " + plural(max, "argument");
  return name + " takes " + expects + (parameters.empty() ? "" : " (" + parameters + ")") + ", " +
         std::to_string(given) + " given";
}

}  // namespace

Interpreter::Interpreter(Phigs& phigs, ScriptOptions options, ScriptHooks hooks, std::ostream& out,
                         std::ostream& diagnostics)
    : phigs_(phigs), options_(std::move(options)), hooks_(std::move(hooks)), out_(out), diagnostics_(diagnostics) {
  phigs_.setErrorHandler([this](ErrorCode code, std::string_view function) { reportPhigsError(code, function); });
  phigs_.setSilencedErrorHandler(
      [this](ErrorCode code, std::string_view function) { silencedPhigsError(code, function); });
}

Interpreter::~Interpreter() {
  // The session may outlive us (and report errors while closing): restore ERROR LOGGING.
  phigs_.setErrorHandler(phigs_.errorLoggingHandler());
  phigs_.setSilencedErrorHandler({});
}

void Interpreter::run(const Program& program) {
  check(program.statements);
  execute(program.statements);
}

// ------------------------------------------------------------------------------ checking

namespace {

void checkExpression(const Expr& e) {
  if (e.kind == Expr::Kind::Call) {
    const auto& table = matrixFunctionTable();
    const auto it = table.find(e.text);
    if (it == table.end())
      throw ScriptError(e.where, "unknown matrix function '" + shown(e.text) + "'" + suggestion(table, e.text));
    if (e.items.size() != it->second.argumentCount)
      throw ScriptError(e.where, arityMessage(e.text, it->second.argumentCount, it->second.argumentCount,
                                              it->second.parameters, e.items.size()));
  }
  for (const Expr& item : e.items) checkExpression(item);
}

}  // namespace

void Interpreter::check(const std::vector<Statement>& statements) const {
  const auto& table = statementTable();
  for (const Statement& s : statements) {
    for (const Expr& a : s.args) checkExpression(a);
    if (s.kind == Statement::Kind::For) {
      check(s.body);
      continue;
    }
    if (s.kind != Statement::Kind::Call) continue;
    const auto it = table.find(s.name);
    if (it == table.end())
      throw ScriptError(s.where, "unknown statement '" + shown(s.name) + "'" + suggestion(table, s.name));
    const StatementInfo& info = it->second;
    if (s.args.size() < info.minArgs || s.args.size() > info.maxArgs)
      throw ScriptError(s.where, arityMessage(s.name, info.minArgs, info.maxArgs, info.parameters, s.args.size()));
  }
}

// ----------------------------------------------------------------------------- execution

void Interpreter::execute(const std::vector<Statement>& statements) {
  for (const Statement& s : statements) executeOne(s);
}

void Interpreter::executeOne(const Statement& s) {
  const Statement* outer = current_;
  current_ = &s;
  try {
    switch (s.kind) {
      case Statement::Kind::Call:
        call(s);
        break;
      case Statement::Kind::MatrixDefinition:
        matrices_[s.name] = matrix(s.args[0]);
        break;
      case Statement::Kind::For:
        loop(s);
        break;
    }
  } catch (const Abandon&) {
    // A utility failed: its PHIGS error was reported; the statement is ignored.
  } catch (const std::bad_alloc&) {
    // What failed was one large allocation; unwinding freed it, so reporting needs little.
    current_ = outer;
    throw ScriptError(s.where,
                      "out of memory while running this statement (the program builds more "
                      "than this machine can hold)");
  }
  current_ = outer;
  if (strictFailure_) {
    ScriptError failure = std::move(*strictFailure_);
    strictFailure_.reset();
    throw failure;
  }
}

void Interpreter::call(const Statement& s) {
  const StatementInfo& info = statementTable().at(s.name);
  info.run(*this, s.args);
}

void Interpreter::loop(const Statement& s) {
  const double from = number(s.args[0]);
  const double to = number(s.args[1]);
  const double step = s.args.size() > 2 ? number(s.args[2]) : 1.0;
  if (step == 0.0) throw ScriptError(s.args[2].where, "FOR loop STEP must not be 0");
  const auto saved = variables_.find(s.name);
  const std::optional<double> previous =
      saved == variables_.end() ? std::nullopt : std::optional<double>(saved->second);
  for (std::uint64_t k = 0;; ++k) {
    const double value = from + static_cast<double>(k) * step;
    if (step > 0 ? value > to : value < to) break;
    if (++iterations_ > options_.maxLoopIterations)
      throw ScriptError(s.where, "FOR loops ran more than " + std::to_string(options_.maxLoopIterations) +
                                     " iterations; stopping (is the range what you meant?)");
    variables_[s.name] = value;
    execute(s.body);
    current_ = &s;
  }
  if (previous)
    variables_[s.name] = *previous;
  else
    variables_.erase(s.name);
}

void Interpreter::reportPhigsError(ErrorCode code, std::string_view function, std::string_view detail) {
  const bool warning = isWarning(code);
  const std::string where = current_ ? formatLocation(current_->where) : std::string("<session>");
  std::string line = where + ": " + (warning ? "warning " : "error ") + std::to_string(static_cast<int>(code)) +
                     " in " + std::string(function) + ": " + std::string(errorText(code)) + "\n";
  if (!detail.empty()) line += std::string(detail) + (detail.back() == '\n' ? "" : "\n");
  if (warning) {
    diagnostics_ << line;
    return;
  }
  ++phigsErrors_;
  if (options_.strict && current_ && !strictFailure_) {
    // Thrown after the failing function returned (the handler runs inside Phigs, which must be
    // left consistent), so strict errors surface from the statement, not from the core. The
    // host prints the failure's diagnostic: printing the line here too would show it twice.
    strictFailure_ =
        ScriptError(ErrorKind::Phigs, current_->where.file ? current_->where.file->name : "<input>",
                    current_->where.line, current_->where.column,
                    "error " + std::to_string(static_cast<int>(code)) + " in " + std::string(function), line);
    return;
  }
  diagnostics_ << line;
}

void Interpreter::silencedPhigsError(ErrorCode code, std::string_view function) {
  if (options_.strict && !isWarning(code)) reportPhigsError(code, function);
}

SourceLocation Interpreter::statementLocation() const { return current_ ? current_->where : SourceLocation{}; }

void Interpreter::utilityFailed(ErrorCode code, const std::string& function) const {
  const_cast<Interpreter*>(this)->reportPhigsError(code, function);
  throw Abandon{};
}

// ---------------------------------------------------------------------------- evaluation

double Interpreter::variable(const Expr& e) const {
  const auto it = variables_.find(e.text);
  if (it != variables_.end()) return it->second;
  if (upper(e.text) == "PI") return std::numbers::pi;
  if (matrices_.contains(e.text)) throw ScriptError(e.where, "'" + e.text + "' is a matrix; a number is expected here");
  throw ScriptError(e.where,
                    "unknown variable '" + shown(e.text) + "' (numbers are literals, PI, or FOR loop variables)");
}

double Interpreter::number(const Expr& e) const {
  double v = 0;
  switch (e.kind) {
    case Expr::Kind::Number:
      v = e.number;
      break;
    case Expr::Kind::Name:
      v = variable(e);
      break;
    case Expr::Kind::Negate:
      v = -number(e.items[0]);
      break;
    case Expr::Kind::Binary: {
      const double a = number(e.items[0]);
      const double b = number(e.items[1]);
      switch (e.op) {
        case '+':
          v = a + b;
          break;
        case '-':
          v = a - b;
          break;
        case '*':
          v = a * b;
          break;
        default:
          if (b == 0.0) throw ScriptError(e.where, "division by zero");
          v = a / b;
      }
      break;
    }
    case Expr::Kind::Unit:
      throw ScriptError(e.where, std::string("the unit '") + (e.op == 'r' ? "rad" : "deg") +
                                     "' is only allowed where an angle is expected");
    default:
      throw ScriptError(e.where, "expected a number, found " + kindName(e));
  }
  if (!std::isfinite(v)) throw ScriptError(e.where, "the value is not a finite number");
  return v;
}

double Interpreter::angle(const Expr& e) const {
  // `-30 deg` parses as -(30 deg): the grammar allows a sign before a number with a unit.
  if (e.kind == Expr::Kind::Negate) return -angle(e.items[0]);
  if (e.kind == Expr::Kind::Unit) {
    const double v = number(e.items[0]);
    return e.op == 'r' ? v : v * std::numbers::pi / 180.0;
  }
  return number(e) * std::numbers::pi / 180.0;
}

int Interpreter::integer(const Expr& e) const {
  const double v = number(e);
  if (v != std::floor(v) || v < static_cast<double>(std::numeric_limits<int>::min()) ||
      v > static_cast<double>(std::numeric_limits<int>::max()))
    throw ScriptError(e.where, "expected an integer in [-2147483648, 2147483647]");
  return static_cast<int>(v);
}

std::vector<double> Interpreter::tuple(const Expr& e, std::size_t n) const {
  if (e.kind != Expr::Kind::Tuple || e.items.size() != n)
    throw ScriptError(e.where, "expected a list of " + std::to_string(n) + " numbers, found " + kindName(e));
  std::vector<double> out;
  out.reserve(n);
  for (const Expr& item : e.items) out.push_back(number(item));
  return out;
}

Point3 Interpreter::point3(const Expr& e) const {
  const auto v = tuple(e, 3);
  return {v[0], v[1], v[2]};
}

Point2 Interpreter::point2(const Expr& e) const {
  const auto v = tuple(e, 2);
  return {v[0], v[1]};
}

namespace {
bool isListOfLists(const Expr& e) {
  return e.kind == Expr::Kind::Tuple && !e.items.empty() && e.items[0].kind == Expr::Kind::Tuple;
}
}  // namespace

std::vector<Point3> Interpreter::points3(const Expr& e) const {
  std::vector<Point3> out;
  if (e.kind == Expr::Kind::Tuple && e.items.empty()) return out;
  if (!isListOfLists(e)) {
    out.push_back(point3(e));
    return out;
  }
  out.reserve(e.items.size());
  for (const Expr& p : e.items) out.push_back(point3(p));
  return out;
}

std::vector<Point2> Interpreter::points2(const Expr& e) const {
  std::vector<Point2> out;
  if (e.kind == Expr::Kind::Tuple && e.items.empty()) return out;
  if (!isListOfLists(e)) {
    out.push_back(point2(e));
    return out;
  }
  out.reserve(e.items.size());
  for (const Expr& p : e.items) out.push_back(point2(p));
  return out;
}

std::vector<int> Interpreter::integers(const Expr& e) const {
  std::vector<int> out;
  if (e.kind != Expr::Kind::Tuple) {
    out.push_back(integer(e));
    return out;
  }
  for (const Expr& item : e.items) out.push_back(integer(item));
  return out;
}

std::vector<double> Interpreter::numbers(const Expr& e) const {
  std::vector<double> out;
  if (e.kind != Expr::Kind::Tuple) {
    out.push_back(number(e));
    return out;
  }
  for (const Expr& item : e.items) out.push_back(number(item));
  return out;
}

const std::string& Interpreter::string(const Expr& e) const {
  if (e.kind != Expr::Kind::String)
    throw ScriptError(e.where, "expected a string in double quotes, found " + kindName(e));
  return e.text;
}

int Interpreter::keyword(const Expr& e, const std::vector<std::vector<std::string>>& allowed,
                         const std::string& what) const {
  std::string list;
  for (const auto& spellings : allowed) list += (list.empty() ? "" : ", ") + spellings.front();
  if (e.kind != Expr::Kind::Name)
    throw ScriptError(e.where, "expected " + what + " (" + list + "), found " + kindName(e));
  const std::string word = upper(e.text);
  for (std::size_t i = 0; i < allowed.size(); ++i)
    for (const std::string& spelling : allowed[i])
      if (word == spelling) return static_cast<int>(i);
  throw ScriptError(e.where, "unknown " + what + " '" + shown(e.text) + "' (expected " + list + ")");
}

MatrixValue Interpreter::matrix(const Expr& e) const {
  switch (e.kind) {
    case Expr::Kind::Name: {
      const auto it = matrices_.find(e.text);
      if (it != matrices_.end()) return it->second;
      if (options_.symbolic) {
        MatrixValue symbol;
        symbol.symbol = true;
        return symbol;
      }
      throw ScriptError(e.where, "matrix '" + shown(e.text) + "' is not defined (define it with MATRIX " +
                                     shown(e.text) + " = ..., or trace with --symbolic to use it as a symbol)");
    }
    case Expr::Kind::MatrixLiteral: {
      MatrixValue m;
      if (e.items.size() == 16) {
        RowMajor4 v{};
        for (std::size_t i = 0; i < 16; ++i) v[i] = number(e.items[i]);
        m.matrix3D = fromRowMajor(v);
      } else if (e.items.size() == 9) {
        RowMajor3 v{};
        for (std::size_t i = 0; i < 9; ++i) v[i] = number(e.items[i]);
        m.twoD = true;
        m.matrix2D = fromRowMajor(v);
      } else {
        throw ScriptError(
            e.where, "a matrix needs 16 numbers (4x4, row-major) or 9 (3x3), found " + std::to_string(e.items.size()));
      }
      return m;
    }
    case Expr::Kind::Call:
      return matrixFunctionTable().at(e.text).evaluate(*this, e.items);
    case Expr::Kind::Binary: {
      if (e.op != '*')
        throw ScriptError(e.where, std::string("matrices can only be multiplied, not combined with '") + e.op + "'");
      const MatrixValue a = matrix(e.items[0]);
      const MatrixValue b = matrix(e.items[1]);
      if (a.symbol) return b;
      if (b.symbol) return a;
      if (a.twoD != b.twoD)
        throw ScriptError(e.where, std::string("cannot multiply a ") + (a.twoD ? "3x3" : "4x4") + " matrix by a " +
                                       (b.twoD ? "3x3" : "4x4") + " matrix");
      MatrixValue m;
      m.twoD = a.twoD;
      m.matrix3D = a.matrix3D * b.matrix3D;
      m.matrix2D = a.matrix2D * b.matrix2D;
      return m;
    }
    default:
      throw ScriptError(e.where,
                        "expected a matrix (a name, [16 numbers], or TRANSLATE 3 (...) etc.), found " + kindName(e));
  }
}

Matrix4 Interpreter::matrix3D(const Expr& e) const {
  const MatrixValue m = matrix(e);
  if (m.twoD && !m.symbol) throw ScriptError(e.where, "expected a 4x4 matrix, found a 3x3 one");
  return m.symbol ? Matrix4(1.0) : m.matrix3D;
}

Matrix3 Interpreter::matrix2D(const Expr& e) const {
  const MatrixValue m = matrix(e);
  if (!m.twoD && !m.symbol) throw ScriptError(e.where, "expected a 3x3 matrix, found a 4x4 one");
  return m.symbol ? Matrix3(1.0) : m.matrix2D;
}

std::string Interpreter::matrixName(const Expr& e) const { return e.kind == Expr::Kind::Name ? e.text : std::string(); }

}  // namespace phigs::script
