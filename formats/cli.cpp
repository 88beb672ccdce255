#include "formats/cli.h"

#include <iostream>
#include <new>

#include "formats/errors.h"

namespace tmq {

const char* version_string() { return "tmq 0.1.0"; }

void warn(const std::string& tool_name, const std::string& message) {
  std::cerr << tool_name << ": warning: " << message << "\n";
}

int run_tool(const std::string& tool_name, const std::function<int()>& body) {
  try {
    return body();
  } catch (const Error& e) {
    std::cerr << tool_name << ": error: ";
    if (!e.file().empty()) {
      std::cerr << e.file();
      if (e.line() > 0) std::cerr << ":" << e.line();
      std::cerr << ": ";
    }
    std::cerr << e.what() << "\n";
    return static_cast<int>(e.code());
  } catch (const std::bad_alloc&) {
    std::cerr << tool_name << ": error: out of memory\n";
    return static_cast<int>(ExitCode::internal);
  } catch (const std::exception& e) {
    std::cerr << tool_name << ": error: internal: " << e.what() << " (please report)\n";
    return static_cast<int>(ExitCode::internal);
  }
}

}  // namespace tmq
