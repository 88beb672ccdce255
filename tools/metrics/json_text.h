// Small helpers for the hand-written JSON of tmq-metrics' reports.
#pragma once
#include <string>

namespace tmq {

// s as a JSON string literal, quotes included (", \ and control characters escaped).
std::string json_string(const std::string& s);

}  // namespace tmq
