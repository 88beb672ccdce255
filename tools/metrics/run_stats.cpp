#include "tools/metrics/run_stats.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "formats/text_io.h"

namespace tmq {

std::optional<double> RunStats::number(const std::string& key) const {
  auto it = values.find(key);
  if (it == values.end()) return std::nullopt;
  double v;
  if (!parse_double(it->second, v) || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<double> RunStats::t_mcg_ms() const {
  auto a = number("trace.trace_ms"), b = number("trace.build_ms");
  if (!a || !b) return std::nullopt;
  return *a + *b;
}

std::optional<double> RunStats::t_ilp_ms() const { return number("quantize.solve_ms"); }

void parse_run_stats(const std::string& text, RunStats& st) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("tmq-", 0) != 0) continue;
    const size_t colon = line.find(": ");
    if (colon == std::string::npos) continue;
    const std::string tool = line.substr(4, colon - 4);
    std::string rest = line.substr(colon + 2);
    std::vector<std::string> tok;
    {
      std::istringstream ts(rest);
      std::string t;
      while (ts >> t) tok.push_back(t);
    }
    if (tok.size() >= 3 && tok[0] == "stats:") {
      std::string value = tok[2];
      for (size_t i = 3; i < tok.size(); ++i) value += " " + tok[i];
      st.values[tool + "." + tok[1]] = value;
    } else if (tool == "trace" && tok.size() >= 7 && tok[0] == "time" && tok[1] == "trace" && tok[4] == "build") {
      std::string x = tok[2], y = tok[5];
      st.values["trace.trace_ms"] = x;
      st.values["trace.build_ms"] = y;
    }
  }
}

}  // namespace tmq
