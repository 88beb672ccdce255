// A minimal JSON reader (RFC 8259 values: objects, arrays, strings, numbers,
// true, false, null) for the reports `tmq-metrics table` gathers. Object
// members keep their order. Errors throw ParseError with file:line.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace tmq {

struct JsonValue {
  enum class Type { null, boolean, number, string, array, object } type = Type::null;
  bool boolean = false;
  double number = 0;
  std::string string;
  std::vector<JsonValue> array;
  std::vector<std::pair<std::string, JsonValue>> object;

  const JsonValue* find(const std::string& key) const;  // object member or nullptr
  bool is_null() const { return type == Type::null; }
};

JsonValue parse_json(const std::string& text, const std::string& file_name);

}  // namespace tmq
