#include <phigs/trace.hpp>

#include <phigs/number_text.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <ostream>

namespace phigs {

namespace {

std::string formatNumber(double v) {
  if (v == 0.0) v = 0.0;  // print -0 as 0
  return significantText(v, 6);
}

std::string cell(const Matrix4& numeric, const SymbolicMatrix& symbolic, MatrixMode mode) {
  return mode == MatrixMode::Symbolic ? symbolic.toString() : formatMatrix(numeric);
}

std::string csvQuote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string formatMatrix(const Matrix4& m) {
  std::string out = "[";
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      out += formatNumber(entry(m, r, c));
      if (c < 3) out += ' ';
    }
    if (r < 3) out += "; ";
  }
  return out + "]";
}

void writeTable(std::ostream& out, const std::vector<TraceRow>& rows, MatrixMode mode) {
  const char* headers[4] = {"Operation", "Local", "Global", "Composite"};
  std::vector<std::array<std::string, 4>> cells;
  cells.reserve(rows.size());
  std::array<std::size_t, 4> width{};
  for (int i = 0; i < 4; ++i) width[static_cast<std::size_t>(i)] = std::string(headers[i]).size();
  for (const TraceRow& r : rows) {
    cells.push_back({r.label, cell(r.local, r.symbolicLocal, mode), cell(r.global, r.symbolicGlobal, mode),
                     cell(r.composite, r.symbolicComposite, mode)});
    for (std::size_t i = 0; i < 4; ++i) width[i] = std::max(width[i], cells.back()[i].size());
  }
  auto line = [&](const std::array<std::string, 4>& c) {
    std::string text;
    for (std::size_t i = 0; i < 4; ++i) {
      text += c[i];
      if (i < 3) text += std::string(width[i] - c[i].size(), ' ') + " | ";
    }
    out << text << '\n';
  };
  line({headers[0], headers[1], headers[2], headers[3]});
  std::string rule;
  for (std::size_t i = 0; i < 4; ++i) rule += std::string(width[i], '-') + (i < 3 ? "-+-" : "");
  out << rule << '\n';
  for (const auto& c : cells) line(c);
}

void writeJson(std::ostream& out, const std::vector<TraceRow>& rows, MatrixMode mode, std::optional<double> time) {
  nlohmann::ordered_json json;
  json["rows"] = nlohmann::ordered_json::array();
  auto matrix = [mode](const Matrix4& m, const SymbolicMatrix& s) -> nlohmann::ordered_json {
    if (mode == MatrixMode::Symbolic) return s.toString();
    const RowMajor4 v = toRowMajor(m);
    return nlohmann::ordered_json(std::vector<double>(v.begin(), v.end()));
  };
  for (const TraceRow& r : rows) {
    nlohmann::ordered_json row;
    if (time) row["time"] = *time;
    row["op"] = r.op;
    row["label"] = r.label;
    row["structure"] = toInt(r.structure);
    row["element"] = r.element;
    row["depth"] = r.depth;
    row["local"] = matrix(r.local, r.symbolicLocal);
    row["global"] = matrix(r.global, r.symbolicGlobal);
    row["composite"] = matrix(r.composite, r.symbolicComposite);
    json["rows"].push_back(std::move(row));
  }
  out << json.dump(2) << '\n';
}

void writeCsv(std::ostream& out, const std::vector<TraceRow>& rows, MatrixMode mode) {
  out << "op,label,structure,element,depth,local,global,composite\n";
  auto matrix = [mode](const Matrix4& m, const SymbolicMatrix& s) {
    if (mode == MatrixMode::Symbolic) return s.toString();
    std::string text;
    for (double v : toRowMajor(m)) text += (text.empty() ? "" : " ") + formatNumber(v);
    return text;
  };
  for (const TraceRow& r : rows) {
    out << csvQuote(r.op) << ',' << csvQuote(r.label) << ',' << toInt(r.structure) << ',' << r.element << ',' << r.depth
        << ',' << csvQuote(matrix(r.local, r.symbolicLocal)) << ',' << csvQuote(matrix(r.global, r.symbolicGlobal))
        << ',' << csvQuote(matrix(r.composite, r.symbolicComposite)) << '\n';
  }
}

}  // namespace phigs
