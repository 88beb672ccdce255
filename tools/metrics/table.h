// `tmq-metrics table RUN...`: many runs in one table in the style of the
// paper's Table 1 (text, Markdown, CSV or JSON). A RUN is the JSON report of
// `tmq-metrics layout --json`, or a directory holding one as metrics.json
// (what scripts/tmq-run leaves). Formats: formats/FORMATS.md, "Run table".
#pragma once
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "tools/metrics/json.h"

namespace tmq {

struct TableRow {
  std::string source;   // the report file
  std::string model;
  long faces = 0, cones = 0;
  double alpha = 0;
  std::optional<long> traces, arcs, variables;
  long patches = 0;
  double d_mean = 0, d_max = 0;
  std::optional<double> msj_avg, t_mcg_ms, t_ilp_ms;
  std::optional<long> quads;
  int checks_failed = 0, checks_passed = 0, checks_skipped = 0;
};

enum class TableFormat { text, markdown, csv, json };
TableFormat parse_table_format(const std::string& name);  // throws UsageError

// Reads RUN (a report file, or a directory with metrics.json). Throws IoError /
// ParseError naming the file and the missing or mistyped key.
TableRow read_table_row(const std::string& run);
TableRow table_row_from_json(const JsonValue& report, const std::string& source);

void write_table(std::ostream& out, const std::vector<TableRow>& rows, TableFormat format);

}  // namespace tmq
