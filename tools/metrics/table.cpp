#include "tools/metrics/table.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>

#include "formats/errors.h"
#include "formats/text_io.h"
#include "tools/metrics/json_text.h"

namespace tmq {

TableFormat parse_table_format(const std::string& n) {
  if (n == "text") return TableFormat::text;
  if (n == "markdown" || n == "md") return TableFormat::markdown;
  if (n == "csv") return TableFormat::csv;
  if (n == "json") return TableFormat::json;
  throw UsageError("unknown table format '" + n + "' (text, markdown, csv, json)");
}

namespace {

const JsonValue& member(const JsonValue& o, const std::string& k, const std::string& src) {
  const JsonValue* v = o.find(k);
  if (!v) throw ParseError("report has no \"" + k + "\" (is it from tmq-metrics layout --json?)", src);
  return *v;
}
double number(const JsonValue& o, const std::string& k, const std::string& src) {
  const JsonValue& v = member(o, k, src);
  if (v.type != JsonValue::Type::number) throw ParseError("\"" + k + "\" must be a number", src);
  return v.number;
}
std::optional<double> opt_number(const JsonValue& o, const std::string& k, const std::string& src) {
  const JsonValue* v = o.find(k);
  if (!v || v->is_null()) return std::nullopt;
  if (v->type != JsonValue::Type::number) throw ParseError("\"" + k + "\" must be a number or null", src);
  return v->number;
}
std::optional<long> opt_long(const JsonValue& o, const std::string& k, const std::string& src) {
  auto v = opt_number(o, k, src);
  if (!v) return std::nullopt;
  return static_cast<long>(std::llround(*v));
}

std::string fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}


std::string checks_text(const TableRow& r) {
  if (r.checks_failed) return "FAIL " + std::to_string(r.checks_failed);
  return "pass " + std::to_string(r.checks_passed) + (r.checks_skipped ? "/" + std::to_string(r.checks_passed + r.checks_skipped) : "");
}

}  // namespace

TableRow table_row_from_json(const JsonValue& j, const std::string& src) {
  if (j.type != JsonValue::Type::object) throw ParseError("a run report must be a JSON object", src);
  TableRow r;
  r.source = src;
  const JsonValue& model = member(j, "model", src);
  if (model.type != JsonValue::Type::string) throw ParseError("\"model\" must be a string", src);
  r.model = model.string;
  r.faces = static_cast<long>(number(j, "faces", src));
  r.cones = static_cast<long>(number(j, "cones", src));
  r.alpha = number(j, "alpha", src);
  r.traces = opt_long(j, "traces", src);
  r.arcs = opt_long(j, "arcs", src);
  r.variables = opt_long(j, "variables", src);
  r.patches = static_cast<long>(number(j, "patches", src));
  r.d_mean = number(j, "d_mean", src);
  r.d_max = number(j, "d_max", src);
  r.msj_avg = opt_number(j, "msj_avg", src);
  r.t_mcg_ms = opt_number(j, "t_mcg_ms", src);
  r.t_ilp_ms = opt_number(j, "t_ilp_ms", src);
  r.quads = opt_long(j, "quads", src);
  if (const JsonValue* c = j.find("checks"); c && c->type == JsonValue::Type::array)
    for (const JsonValue& x : c->array) {
      const JsonValue* s = x.find("status");
      if (!s || s->type != JsonValue::Type::string) continue;
      if (s->string == "pass") ++r.checks_passed;
      else if (s->string == "fail") ++r.checks_failed;
      else ++r.checks_skipped;
    }
  return r;
}

TableRow read_table_row(const std::string& run) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::string file = run;
  if (fs::is_directory(run, ec)) {
    file = (fs::path(run) / "metrics.json").string();
    if (!fs::is_regular_file(file, ec))
      throw IoError("run directory has no metrics.json (made by tmq-metrics layout --json; see scripts/tmq-run)", run);
  }
  return table_row_from_json(parse_json(read_text_file(file), file), file);
}

void write_table(std::ostream& o, const std::vector<TableRow>& rows, TableFormat format) {
  const std::string deg = "\xC2\xB0";
  auto opt = [](const std::optional<long>& v) { return v ? std::to_string(*v) : std::string("-"); };
  auto optd = [](const std::optional<double>& v, int digits, const std::string& unit) {
    return v ? fixed(*v, digits) + unit : std::string("-");
  };
  if (format == TableFormat::csv) {
    o << "model,faces,cones,alpha,traces,arcs,variables,patches,d_mean,d_max,msj_avg,t_mcg_ms,t_ilp_ms,quads,checks_failed,source\n";
    auto cl = [](const std::optional<long>& v) { return v ? std::to_string(*v) : std::string(); };
    auto cd = [](const std::optional<double>& v) { return v ? format_double(*v) : std::string(); };
    for (const TableRow& r : rows)
      o << csv_field(r.model) << "," << r.faces << "," << r.cones << "," << format_double(r.alpha) << "," << cl(r.traces)
        << "," << cl(r.arcs) << "," << cl(r.variables) << "," << r.patches << "," << format_double(r.d_mean) << ","
        << format_double(r.d_max) << "," << cd(r.msj_avg) << "," << cd(r.t_mcg_ms) << "," << cd(r.t_ilp_ms) << ","
        << cl(r.quads) << "," << r.checks_failed << "," << csv_field(r.source) << "\n";
    return;
  }
  if (format == TableFormat::json) {
    auto jl = [](const std::optional<long>& v) { return v ? std::to_string(*v) : std::string("null"); };
    auto jd = [](const std::optional<double>& v) { return v ? format_double(*v) : std::string("null"); };
    o << "[";
    for (size_t i = 0; i < rows.size(); ++i) {
      const TableRow& r = rows[i];
      o << (i ? "," : "") << "\n  {\"model\": " << json_string(r.model) << ", \"faces\": " << r.faces
        << ", \"cones\": " << r.cones << ", \"alpha\": " << format_double(r.alpha) << ", \"traces\": " << jl(r.traces)
        << ", \"arcs\": " << jl(r.arcs) << ", \"variables\": " << jl(r.variables) << ", \"patches\": " << r.patches
        << ", \"d_mean\": " << format_double(r.d_mean) << ", \"d_max\": " << format_double(r.d_max)
        << ", \"msj_avg\": " << jd(r.msj_avg) << ", \"t_mcg_ms\": " << jd(r.t_mcg_ms) << ", \"t_ilp_ms\": "
        << jd(r.t_ilp_ms) << ", \"quads\": " << jl(r.quads) << ", \"checks_failed\": " << r.checks_failed
        << ", \"source\": " << json_string(r.source) << "}";
    }
    o << (rows.empty() ? "]\n" : "\n]\n");
    return;
  }
  // Text and Markdown: the paper's columns with units.
  const std::vector<std::string> head = {"Model", "#Faces", "#Cones", "alpha", "#Traces", "#Arcs", "#Vars", "#P",
                                         "d_mean", "d_max", "MSJ_avg", "t_MCG", "t_ILP", "#Quads", "checks"};
  std::vector<std::vector<std::string>> cells;
  for (const TableRow& r : rows)
    cells.push_back({r.model, std::to_string(r.faces), std::to_string(r.cones), format_double(r.alpha) + deg,
                     opt(r.traces), opt(r.arcs), opt(r.variables), std::to_string(r.patches),
                     fixed(r.d_mean, 1) + deg, fixed(r.d_max, 1) + deg, optd(r.msj_avg, 3, ""),
                     optd(r.t_mcg_ms, r.t_mcg_ms && *r.t_mcg_ms < 10 ? 1 : 0, " ms"),
                     optd(r.t_ilp_ms, r.t_ilp_ms && *r.t_ilp_ms < 10 ? 1 : 0, " ms"), opt(r.quads), checks_text(r)});
  // Display width counts UTF-8 code points (the degree sign is two bytes).
  auto width = [](const std::string& s) {
    size_t n = 0;
    for (unsigned char c : s) n += (c & 0xC0) != 0x80;
    return n;
  };
  std::vector<size_t> w(head.size());
  for (size_t c = 0; c < head.size(); ++c) {
    w[c] = width(head[c]);
    for (const auto& row : cells) w[c] = std::max(w[c], width(row[c]));
  }
  auto pad = [&](const std::string& s, size_t c) {
    const std::string fill(w[c] - width(s), ' ');
    return c == 0 ? s + fill : fill + s;  // model left, numbers right
  };
  if (format == TableFormat::markdown) {
    o << "|";
    for (size_t c = 0; c < head.size(); ++c) o << " " << pad(head[c], c) << " |";
    o << "\n|";
    for (size_t c = 0; c < head.size(); ++c) o << (c == 0 ? ":" : "-") << std::string(w[c], '-') << (c == 0 ? "-" : ":") << "|";
    o << "\n";
    for (const auto& row : cells) {
      o << "|";
      for (size_t c = 0; c < head.size(); ++c) o << " " << pad(row[c], c) << " |";
      o << "\n";
    }
    return;
  }
  for (size_t c = 0; c < head.size(); ++c) o << (c ? "  " : "") << pad(head[c], c);
  o << "\n";
  for (const auto& row : cells) {
    for (size_t c = 0; c < head.size(); ++c) o << (c ? "  " : "") << pad(row[c], c);
    o << "\n";
  }
}

}  // namespace tmq
