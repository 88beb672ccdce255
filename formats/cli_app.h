// The command line of every tool: one parse step and one check of numbers.
// Header-only, because it includes CLI11, and included only by the tools'
// main.cpp files (formats/cli.h is the part the libraries may use).
//
//   if (auto rc = tmq::parse_command_line(app, argc, argv)) return *rc;
//
// * Every numeric option (CLI11 type FLOAT, INT, UINT or NUMBER) of the app and
//   its subcommands takes only a plain decimal number: "15", "-2", "0.5",
//   "1e-3". Refused: nan, inf, hexadecimal ("0x10", which CLI11 itself would
//   read as 16), an empty word, trailing text.
// * --help and --version print and exit 0. A usage error prints
//   "tmq-<tool>: error: <what> (see tmq-<tool> --help)" on stderr, the same
//   form as every other error, and exits 2.
#pragma once
#include <CLI/CLI.hpp>

#include <iostream>
#include <optional>
#include <string>

namespace tmq {

namespace cli_detail {

// A plain decimal number: [+-] digits [. digits] [(e|E) [+-] digits], at least
// one digit before the exponent; `integer`: only [+-] digits.
inline bool is_plain_decimal(const std::string& s, bool integer) {
  size_t i = 0, n = s.size();
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  size_t digits = 0;
  while (i < n && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
  if (integer) return digits > 0 && i == n;
  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    size_t e = 0;
    while (i < n && s[i] >= '0' && s[i] <= '9') ++i, ++e;
    if (e == 0) return false;
  }
  return i == n;
}

inline void require_plain_numbers(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    const std::string type = opt->get_type_name();
    const bool integer = type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0;
    const bool real = type.rfind("FLOAT", 0) == 0 || type.rfind("NUMBER", 0) == 0;
    if (!integer && !real) continue;
    opt->check(CLI::Validator(
        [integer](std::string& v) -> std::string {
          if (is_plain_decimal(v, integer)) return {};
          return "'" + v + "' is not " + (integer ? "a whole decimal number" : "a finite decimal number");
        },
        ""));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) require_plain_numbers(*sub);
}

}  // namespace cli_detail

// Parses argv into `app` (see above). Returns the exit code when the tool must
// stop now (--help, --version: 0; a usage error: 2), nothing when it goes on.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  cli_detail::require_plain_numbers(app);
  const std::string tool = app.get_name();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::Success& e) {  // --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << tool << ": error: " << e.what() << " (see " << tool << " --help)\n";
    return 2;
  }
  return std::nullopt;
}

}  // namespace tmq
