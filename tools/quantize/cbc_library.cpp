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
#include <memory>

#include "formats/errors.h"
#include "formats/text_io.h"
#include "formats/timing.h"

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

SolveResult solve_with_cbc_library(const LinearProgram& lp, const SolveOptions& options,
                                   const std::vector<double>& start) {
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

}  // namespace tmq
