#include <phigs/script/source.hpp>

namespace phigs::script {

ScriptError::ScriptError(const SourceLocation& where, std::string message)
    : std::runtime_error(message),
      fileName_(where.file ? where.file->name : std::string("<input>")),
      line_(where.line),
      column_(where.column),
      message_(std::move(message)),
      rendered_(formatDiagnostic(where, "error", message_)) {}

ScriptError::ScriptError(ErrorKind kind, std::string fileName, int line, int column, std::string message,
                         std::string rendered)
    : std::runtime_error(message),
      kind_(kind),
      fileName_(std::move(fileName)),
      line_(line),
      column_(column),
      message_(std::move(message)),
      rendered_(std::move(rendered)) {}

namespace {

bool isContinuation(unsigned char c) { return (c & 0xC0) == 0x80; }

/// The source line containing `offset`, cut to a readable window, and the caret column in it.
std::pair<std::string, std::size_t> quotedLine(const std::string& text, std::size_t offset) {
  if (offset > text.size()) offset = text.size();
  std::size_t begin = 0;
  if (offset > 0) {
    const std::size_t newline = text.rfind('\n', offset - 1);
    if (newline != std::string::npos) begin = newline + 1;
  }
  if (begin == 0 && text.compare(0, 3, "\xEF\xBB\xBF") == 0 && offset >= 3) begin = 3;  // byte-order mark
  std::size_t end = text.find('\n', offset);
  if (end == std::string::npos) end = text.size();
  if (end > offset && text[end - 1] == '\r') --end;  // CRLF line ends
  constexpr std::size_t window = 120;                // bytes kept on each side of the column
  const bool cutLeft = offset - begin > window;
  const bool cutRight = end - offset > window;
  std::size_t from = cutLeft ? offset - window : begin;
  std::size_t to = cutRight ? offset + window : end;
  while (from > begin && from < text.size() && isContinuation(static_cast<unsigned char>(text[from]))) --from;
  while (to < end && isContinuation(static_cast<unsigned char>(text[to]))) ++to;
  std::string line = cutLeft ? "..." : "";
  std::size_t caret = line.size();
  for (std::size_t i = from; i < to; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    const bool control = c < 0x20 || c == 0x7F;
    line += control ? (c == '\t' ? ' ' : '?') : static_cast<char>(c);
    if (i < offset && !isContinuation(c)) ++caret;
  }
  if (cutRight) line += "...";
  return {line, caret};
}

}  // namespace

std::string formatLocation(const SourceLocation& where) {
  const std::string name = where.file ? where.file->name : std::string("<input>");
  return name + ":" + std::to_string(where.line) + ":" + std::to_string(where.column);
}

std::string formatDiagnostic(const SourceLocation& where, std::string_view severity, std::string_view message) {
  std::string out = formatLocation(where) + ": " + std::string(severity) + ": " + std::string(message) + "\n";
  if (where.file) {
    auto [line, caret] = quotedLine(where.file->text, where.offset);
    out += line + "\n" + std::string(caret, ' ') + "^\n";
  }
  return out;
}

}  // namespace phigs::script
