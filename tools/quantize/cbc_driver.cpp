#include "tools/quantize/cbc_driver.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "formats/errors.h"
#include "formats/text_io.h"
#include "formats/timing.h"
#include "tools/quantize/solution_reader.h"

extern char** environ;

namespace tmq {

namespace {

// A private temporary directory, removed with everything in it.
struct TempDir {
  std::string path;
  TempDir() {
    const char* base = std::getenv("TMPDIR");
    std::string tmpl = std::string(base && *base ? base : "/tmp") + "/tmq-quantize-cbc.XXXXXX";
    std::vector<char> buf(tmpl.begin(), tmpl.end());
    buf.push_back('\0');
    if (!::mkdtemp(buf.data())) throw IoError("cannot create a temporary directory for CBC", tmpl);
    path = buf.data();
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

// Runs argv with stdin from /dev/null and stdout+stderr into `log`; returns
// the exit status, or -1 if the program could not be started.
int run_program(const std::vector<std::string>& args, const std::string& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid;
  const int rc = posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string tail_of(const std::string& file, size_t n) {
  std::ifstream in(file);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return all.size() > n ? "..." + all.substr(all.size() - n) : all;
}

}  // namespace

SolveResult solve_mps_with_cbc(const std::string& mps_text, const std::vector<std::string>& columns,
                               const SolveOptions& options, const std::string& cbc) {
  SolveResult r;
  TempDir dir;
  const std::string mps = dir.path + "/model.mps", sol = dir.path + "/model.sol", log = dir.path + "/cbc.log";
  write_text_atomically(mps, [&](std::ostream& o) { o << mps_text; });
  std::vector<std::string> args{cbc, mps};
  if (options.time_limit > 0) {
    // Wall-clock seconds (CBC's default "sec" is CPU time).
    args.push_back("timeMode");
    args.push_back("elapsed");
    args.push_back("sec");
    args.push_back(format_double(options.time_limit));
  }
  for (const char* a : {"solve", "solu"}) args.push_back(a);
  args.push_back(sol);
  auto t0 = Clock::now();
  const int rc = run_program(args, log);
  r.solve_ms = ms_since(t0);
  if (rc < 0)
    throw IoError("cannot run the CBC solver '" + cbc + "' (install Debian's coinor-cbc, or use --solver lp_solve)", cbc);
  if (rc != 0 || !std::filesystem::exists(sol))
    throw IoError("CBC failed (exit " + std::to_string(rc) + ") without a solution; its output ends with: " +
                      tail_of(log, 600),
                  cbc);
  const std::string text = read_text_file(sol);
  r.lp_status = 0;
  {
    std::istringstream in(text);
    std::getline(in, r.lp_status_text);
  }
  r.names = columns;
  r.values.assign(columns.size(), 0.0);
  SolutionFile s;
  try {
    s = read_solution(text, "CBC solution");
  } catch (const Error& e) {
    switch (e.code()) {
      case ExitCode::infeasible: r.status = SolveStatus::infeasible; break;
      case ExitCode::unbounded: r.status = SolveStatus::unbounded; break;
      case ExitCode::no_solution: r.status = SolveStatus::no_solution; break;
      case ExitCode::numerical: r.status = SolveStatus::numerical; break;
      default: throw;
    }
    r.values.clear();
    return r;
  }
  r.status = s.suboptimal ? SolveStatus::suboptimal : SolveStatus::optimal;
  // "Stopped on time - objective value 1e+50": stopped without a solution.
  if (s.suboptimal && r.lp_status_text.find("1e+50") != std::string::npos) {
    r.status = SolveStatus::no_solution;
    r.values.clear();
    return r;
  }
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < columns.size(); ++i) index[columns[i]] = i;
  for (const NamedValue& v : s.values) {
    auto it = index.find(v.name);
    if (it != index.end()) r.values[it->second] = v.value;
  }
  if (size_t p = r.lp_status_text.find("objective value"); p != std::string::npos)
    r.objective = std::strtod(r.lp_status_text.c_str() + p + 15, nullptr);
  return r;
}

}  // namespace tmq
