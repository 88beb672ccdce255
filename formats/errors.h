// Error taxonomy of tmq. Library code throws; each tool's main() maps the
// exception to a documented exit code and a message
//   tmq-<tool>: error: <file>:<line>: <what>
// (see formats/FORMATS.md, "Exit codes"). Nothing in library code calls exit().
#pragma once
#include <stdexcept>
#include <string>

namespace tmq {

// The exit codes of every tool. Keep in sync with formats/FORMATS.md.
enum class ExitCode : int {
  ok = 0,
  internal = 1,        // a bug in tmq: please report
  usage = 2,           // bad command line
  io = 3,              // a file cannot be opened, read or written
  parse = 4,           // a file is malformed (syntax, index out of range, NaN, ...)
  topology = 5,        // mesh not manifold / not orientable / not triangles
  parametrization = 6, // UV defects: missing, not seamless, folds, unaligned boundary
  algorithm = 7,       // an invariant check of an algorithm failed (names the element)
  flawed_output = 8,   // output written, but with a reported defect (e.g. flips left)
  suboptimal = 9,      // solver time limit hit, best incumbent written
  infeasible = 10,     // ILP infeasible
  unbounded = 11,      // ILP unbounded
  no_solution = 12,    // solver stopped (time limit) without any feasible solution
  numerical = 13,      // solver numerical failure
};

class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& what, std::string file = {}, long line = 0)
      : std::runtime_error(what), code_(code), file_(std::move(file)), line_(line) {}
  ExitCode code() const { return code_; }
  const std::string& file() const { return file_; }
  long line() const { return line_; }  // 0: no line
 private:
  ExitCode code_;
  std::string file_;
  long line_;
};

struct UsageError : Error {
  explicit UsageError(const std::string& w) : Error(ExitCode::usage, w) {}
};
struct IoError : Error {
  IoError(const std::string& w, std::string file) : Error(ExitCode::io, w, std::move(file)) {}
};
struct ParseError : Error {
  ParseError(const std::string& w, std::string file, long line = 0)
      : Error(ExitCode::parse, w, std::move(file), line) {}
};
struct TopologyError : Error {
  TopologyError(const std::string& w, std::string file = {}, long line = 0)
      : Error(ExitCode::topology, w, std::move(file), line) {}
};
struct ParametrizationError : Error {
  ParametrizationError(const std::string& w, std::string file = {}, long line = 0)
      : Error(ExitCode::parametrization, w, std::move(file), line) {}
};
struct AlgorithmError : Error {
  AlgorithmError(const std::string& w, std::string file = {})
      : Error(ExitCode::algorithm, w, std::move(file)) {}
};

}  // namespace tmq
