// Timings and counts that the tools print with --stats, read back from the
// files a run captured them in (the tools' stderr): the sidecars that carry
// t_MCG and t_ILP into `tmq-metrics layout` (the T-mesh and layout files hold
// no times, so that they stay byte-identical for the same input).
//
// Recognized lines (anything else is ignored):
//   tmq-<tool>: stats: <key> <value>          -> "<tool>.<key>" = value
//     (tmq-quantize --stats: solve_ms, variables, alpha, status, ...)
//   tmq-trace: time trace <X> ms, build <Y> ms -> "trace.trace_ms" = X, "trace.build_ms" = Y
//     (tmq-trace --stats)
#pragma once
#include <map>
#include <optional>
#include <string>

namespace tmq {

struct RunStats {
  std::map<std::string, std::string> values;  // "<tool>.<key>" -> value text
  std::optional<double> number(const std::string& key) const;  // if present and numeric

  // t_MCG: tracing + T-mesh assembly inside tmq-trace (trace_ms + build_ms).
  std::optional<double> t_mcg_ms() const;
  // t_ILP: the solver's time inside tmq-quantize solve (solve_ms).
  std::optional<double> t_ilp_ms() const;
};

// Adds what `text` (a captured stderr) holds to `stats`; a later value of
// the same key replaces an earlier one.
void parse_run_stats(const std::string& text, RunStats& stats);

}  // namespace tmq
