#include "tools/quantize/cbc_library.h"

#include <coin/CbcEventHandler.hpp>
#include <coin/CbcModel.hpp>
#include <coin/CbcSolver.hpp>
#include <coin/OsiClpSolverInterface.hpp>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <cstdint>
#include <cstring>
#include <csignal>
#include <memory>
#include <string>
#include <vector>

#include "formats/errors.h"
#include "formats/text_io.h"
#include "formats/timing.h"
#include "tools/quantize/isolated_call.h"

namespace tmq {

namespace {

// Progress lines. CBC calls the event handler after every branch-and-bound
// node (the handler is cloned into the model it solves after preprocessing;
// the clones share `state`), which records the incumbent and bound; a
// reporter thread prints them on schedule, also through phases without node
// events (root cuts, heuristics).
struct ProgressState {
  std::mutex mutex;
  std::condition_variable wake;
  bool done = false;
  SolveProgress last;
};

class ProgressHandler : public CbcEventHandler {
 public:
  explicit ProgressHandler(ProgressState* state) : state_(state) {}
  CbcEventHandler* clone() const override { return new ProgressHandler(*this); }
  CbcAction event(CbcEvent which) override {
    if (!model_ || (which != node && which != treeStatus && which != solution && which != heuristicSolution))
      return noAction;
    const double b = model_->getBestPossibleObjValue();
    std::lock_guard<std::mutex> lock(state_->mutex);
    state_->last.nodes = model_->getNodeCount();
    if (model_->bestSolution()) state_->last.incumbent = model_->getObjValue();
    if (std::fabs(b) < 1e50) state_->last.bound = b;
    return noAction;
  }

 private:
  ProgressState* state_;
};

// Calls options.progress from a thread of its own while alive.
class ProgressReporter {
 public:
  ProgressReporter(ProgressState& state, const SolveOptions& options) : state_(state) {
    if (!options.progress) return;
    thread_ = std::thread([this, &options] {
      const Clock::time_point start = Clock::now();
      Clock::time_point next = start + seconds(options.progress_after);
      std::unique_lock<std::mutex> lock(state_.mutex);
      while (!state_.wake.wait_until(lock, next, [this] { return state_.done; })) {
        SolveProgress p = state_.last;
        p.seconds = std::chrono::duration<double>(Clock::now() - start).count();
        lock.unlock();
        options.progress(p);
        lock.lock();
        next += seconds(options.progress_every);
      }
    });
  }
  ~ProgressReporter() {
    if (!thread_.joinable()) return;
    {
      std::lock_guard<std::mutex> lock(state_.mutex);
      state_.done = true;
    }
    state_.wake.notify_all();
    thread_.join();
  }
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

 private:
  static Clock::duration seconds(double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  }
  ProgressState& state_;
  std::thread thread_;
};

int no_callback(CbcModel*, int) { return 0; }

// Points file descriptor 1 at /dev/null while alive (CBC prints its log to
// stdout whatever its log level); restores it after.
class SilenceStdout {
 public:
  SilenceStdout() {
    std::cout.flush();
    std::fflush(stdout);
    saved_ = ::dup(1);
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) ::dup2(null, 1);
    if (null >= 0) ::close(null);
  }
  ~SilenceStdout() {
    std::fflush(stdout);
    if (saved_ >= 0) {
      ::dup2(saved_, 1);
      ::close(saved_);
    }
  }
  SilenceStdout(const SilenceStdout&) = delete;
  SilenceStdout& operator=(const SilenceStdout&) = delete;

 private:
  int saved_ = -1;
};

}  // namespace

SolveResult solve_cbc_in_process(const LinearProgram& lp, const SolveOptions& options, const std::vector<double>& start,
                             const std::vector<std::string>& extra) {
  SolveResult r;
  const int ncols = lp.num_cols(), nrows = lp.num_rows();
  r.n_rows = nrows;
  r.names = lp.col_names;
  if (ncols == 0) {
    // CBC cannot take a model without columns (status -1): every row is 0.
    bool feasible = true;
    for (int i = 0; i < nrows; ++i) feasible = feasible && lp.row_lower[i] <= 0 && 0 <= lp.row_upper[i];
    r.status = feasible ? SolveStatus::optimal : SolveStatus::infeasible;
    r.lp_status_text = feasible ? "optimal (no columns)" : "infeasible (a row without columns)";
    return r;
  }
  // CBC takes DBL_MAX as infinity.
  auto fin = [](const std::vector<double>& v) {
    std::vector<double> out(v);
    for (double& x : out)
      if (std::isinf(x)) x = x > 0 ? DBL_MAX : -DBL_MAX;
    return out;
  };
  const std::vector<double> cl = fin(lp.col_lower), cu = fin(lp.col_upper), rl = fin(lp.row_lower),
                            ru = fin(lp.row_upper);
  OsiClpSolverInterface solver;
  solver.messageHandler()->setLogLevel(0);
  solver.loadProblem(ncols, nrows, lp.col_start.data(), lp.row_index.data(), lp.value.data(), cl.data(), cu.data(),
                     lp.cost.data(), rl.data(), ru.data());
  solver.setObjSense(lp.maximize ? -1 : 1);
  for (int j = 0; j < ncols; ++j)
    if (lp.integer[j]) solver.setInteger(j);
  CbcModel model(solver);
  model.messageHandler()->setLogLevel(0);
  ProgressState state;
  ProgressHandler handler(&state);
  if (options.progress) model.passInEventHandler(&handler);
  if (!start.empty()) {
    std::vector<std::pair<std::string, double>> values;
    for (int j = 0; j < ncols && j < static_cast<int>(start.size()); ++j) values.push_back({lp.col_names[j], start[j]});
    model.setMIPStart(values);
  }
  // CBC's standard solve (presolve, cuts, heuristics) on one thread: no
  // threads means the same model gives the same solution every time.
  std::vector<std::string> args{"tmq-quantize", "-threads", "0", "-log", "0"};
  args.insert(args.end(), extra.begin(), extra.end());
  if (options.time_limit > 0) {
    for (const char* a : {"-timeMode", "elapsed", "-sec"}) args.push_back(a);
    args.push_back(format_double(options.time_limit));
  }
  args.push_back("-solve");
  args.push_back("-quit");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  auto t0 = Clock::now();
  {
    SilenceStdout quiet;
    ProgressReporter reporter(state, options);
    CbcSolverUsefulData data;
    CbcMain0(model, data);
    model.messageHandler()->setLogLevel(0);
    CbcMain1(static_cast<int>(argv.size()), argv.data(), model, no_callback, data);
  }
  r.solve_ms = ms_since(t0);
  r.nodes = model.getNodeCount();
  r.lp_status = model.status();
  const int secondary = model.secondaryStatus();
  const bool has_solution = model.bestSolution() != nullptr;
  if (model.isProvenOptimal() && has_solution) {
    r.status = SolveStatus::optimal;
    r.lp_status_text = "optimal";
  } else if (model.isProvenInfeasible()) {
    r.status = SolveStatus::infeasible;
    r.lp_status_text = "infeasible";
  } else if (model.isContinuousUnbounded() || secondary == 7) {
    r.status = SolveStatus::unbounded;
    r.lp_status_text = "unbounded (linear relaxation)";
  } else if (model.isSecondsLimitReached() || secondary == 4) {
    r.status = has_solution ? SolveStatus::suboptimal : SolveStatus::no_solution;
    r.lp_status_text = "stopped on time";
  } else if (model.isAbandoned()) {
    r.status = SolveStatus::numerical;
    r.lp_status_text = "abandoned (numerical difficulties)";
  } else {
    r.status = SolveStatus::numerical;
    r.lp_status_text = "status " + std::to_string(r.lp_status) + ", secondary status " + std::to_string(secondary);
  }
  if (r.status == SolveStatus::infeasible && options.probe) r.probe_violations = probe_violations(lp, options.probe());
  if (r.has_values()) {
    const double* x = model.bestSolution();
    r.values.assign(x, x + ncols);
    r.objective = model.getObjValue();
    if (r.status == SolveStatus::suboptimal) {
      const double b = model.getBestPossibleObjValue();
      if (std::fabs(b) < 1e50) r.bound = b;
    }
  }
  return r;
}

namespace {

// SolveResult through the child's pipe (run_isolated): the fields a solve
// sets, doubles bit for bit.
class Bytes {
 public:
  void put(const void* p, size_t n) { s_.append(static_cast<const char*>(p), n); }
  template <class T> void put(T v) { put(&v, sizeof v); }
  void put_string(const std::string& v) {
    put<uint64_t>(v.size());
    put(v.data(), v.size());
  }
  std::string str() const { return s_; }
  explicit Bytes(std::string s = {}) : s_(std::move(s)) {}
  void get(void* p, size_t n) {
    if (at_ + n > s_.size()) throw Error(ExitCode::internal, "the CBC child process sent a truncated result: a bug, please report");
    std::memcpy(p, s_.data() + at_, n);
    at_ += n;
  }
  template <class T> T get() {
    T v;
    get(&v, sizeof v);
    return v;
  }
  std::string get_string() {
    std::string v(get<uint64_t>(), '\0');
    get(v.data(), v.size());
    return v;
  }

 private:
  std::string s_;
  size_t at_ = 0;
};

std::string encode(const SolveResult& r) {
  Bytes b;
  b.put<int>(static_cast<int>(r.status));
  b.put<int>(r.lp_status);
  b.put_string(r.lp_status_text);
  b.put<double>(r.objective);
  b.put<double>(r.bound);
  b.put<long>(r.nodes);
  b.put<double>(r.solve_ms);
  b.put<uint64_t>(r.values.size());
  b.put(r.values.data(), r.values.size() * sizeof(double));
  b.put<uint64_t>(r.probe_violations.size());
  for (const std::string& v : r.probe_violations) b.put_string(v);
  return b.str();
}

SolveResult decode(const std::string& bytes) {
  Bytes b(bytes);
  SolveResult r;
  r.status = static_cast<SolveStatus>(b.get<int>());
  r.lp_status = b.get<int>();
  r.lp_status_text = b.get_string();
  r.objective = b.get<double>();
  r.bound = b.get<double>();
  r.nodes = b.get<long>();
  r.solve_ms = b.get<double>();
  r.values.resize(b.get<uint64_t>());
  b.get(r.values.data(), r.values.size() * sizeof(double));
  r.probe_violations.resize(b.get<uint64_t>());
  for (std::string& v : r.probe_violations) v = b.get_string();
  return r;
}

std::string strategy_name(const std::vector<std::string>& extra) {
  if (extra.empty()) return "with its default strategy";
  std::string s = "with";
  for (const std::string& a : extra) s += " " + a;
  return s;
}

}  // namespace

const std::vector<std::vector<std::string>>& cbc_strategies() {
  static const std::vector<std::vector<std::string>> s{
      {}, {"-preprocess", "off"}, {"-preprocess", "off", "-presolve", "off", "-cuts", "off"}};
  return s;
}

SolveResult solve_with_cbc_library(const LinearProgram& lp, const SolveOptions& options,
                                   const std::vector<double>& start) {
  return solve_with_cbc_strategies(lp, options, cbc_strategies(),
                                   [&](const SolveOptions& o, const std::vector<std::string>& extra) {
                                     return solve_cbc_in_process(lp, o, start, extra);
                                   });
}

SolveResult solve_with_cbc_strategies(const LinearProgram& lp, const SolveOptions& options,
                                      const std::vector<std::vector<std::string>>& strategies,
                                      const CbcAttempt& attempt) {
  std::string aborts;
  double spent_ms = 0;
  for (const std::vector<std::string>& extra : strategies) {
    SolveOptions o = options;
    if (options.time_limit > 0) {
      o.time_limit = options.time_limit - spent_ms / 1000;
      if (o.time_limit <= 0) break;
    }
    const auto t0 = Clock::now();
    // Progress comes from the child as messages and is reported here.
    const IsolatedResult child = run_isolated(
        [&](const IsolatedSend& send) {
          SolveOptions in_child = o;
          if (options.progress)
            in_child.progress = [&send](const SolveProgress& p) {
              Bytes b;
              b.put(p);
              send(b.str());
            };
          return encode(attempt(in_child, extra));
        },
        [&](const std::string& m) {
          if (options.progress) options.progress(Bytes(m).get<SolveProgress>());
        });
    spent_ms += ms_since(t0);
    if (child.outcome == IsolatedResult::Outcome::failed) {
      // No child process (fork or pipe failed): solve here, unprotected.
      SolveResult r = attempt(o, extra);
      r.solver_note = aborts;
      return r;
    }
    if (child.outcome == IsolatedResult::Outcome::threw)
      throw Error(ExitCode::internal, "the CBC library failed: " + child.message);
    if (child.ok()) {
      SolveResult r = decode(child.bytes);
      const int ncols = lp.num_cols();
      if (r.has_values() && static_cast<int>(r.values.size()) != ncols)
        throw Error(ExitCode::internal, "the CBC child process sent " + std::to_string(r.values.size()) +
                                            " values for " + std::to_string(ncols) + " columns: a bug, please report");
      r.n_rows = lp.num_rows();
      r.names = lp.col_names;
      r.solve_ms = spent_ms;
      r.solver_note = aborts;
      if (!aborts.empty()) r.solver_note += "; solved " + strategy_name(extra) + " instead";
      return r;
    }
    aborts += (aborts.empty() ? "" : "; ") + std::string("CBC aborted ") + strategy_name(extra) + " (" + child.message +
              (child.signal == SIGABRT ? ": an assertion inside CBC/Clp" : "") + ")";
  }
  SolveResult r;
  r.n_rows = lp.num_rows();
  r.names = lp.col_names;
  r.solve_ms = spent_ms;
  // Every strategy aborted, or the time limit ran out before the next one.
  const bool out_of_time = options.time_limit > 0 && spent_ms / 1000 >= options.time_limit;
  r.status = aborts.empty() ? SolveStatus::no_solution : SolveStatus::numerical;
  r.lp_status_text = aborts.empty() ? "stopped on time" : aborts + (out_of_time ? "; no time left to try another strategy" : "");
  r.solver_note = aborts;
  return r;
}

}  // namespace tmq
