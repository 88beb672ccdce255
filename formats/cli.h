// One base for every tool's main(): runs the body, turns every exception into
//   tmq-<tool>: error: <file>:<line>: <message>
// on stderr and the documented exit code (formats/errors.h, FORMATS.md).
// CLI11 is included only by the tools' main.cpp files, not here.
#pragma once
#include <functional>
#include <string>

namespace tmq {

// `body` returns the exit code on success. Exceptions: tmq::Error -> its code;
// std::bad_alloc -> internal (out of memory); anything else -> internal.
int run_tool(const std::string& tool_name, const std::function<int()>& body);

// Prints "tmq-<tool>: warning: <message>" on stderr.
void warn(const std::string& tool_name, const std::string& message);

// The version string printed by every tool's --version.
const char* version_string();

}  // namespace tmq
