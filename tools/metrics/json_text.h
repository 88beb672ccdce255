// Small helpers for the hand-written JSON of tmq-metrics' reports.
#pragma once
#include <map>
#include <string>
#include <type_traits>

namespace tmq {

// s as a JSON string literal, quotes included (", \ and control characters escaped).
std::string json_string(const std::string& s);

// A histogram as a JSON object {"key": count, ...} in key order; int keys
// become strings ("3": 8).
template <class K>
std::string json_histogram(const std::map<K, int>& h) {
  std::string s = "{";
  for (const auto& [k, n] : h) {
    if (s.size() > 1) s += ", ";
    if constexpr (std::is_same_v<K, int>) s += json_string(std::to_string(k));
    else s += json_string(k);
    s += ": " + std::to_string(n);
  }
  return s + "}";
}

}  // namespace tmq
