// run_isolated (tools/quantize/isolated_call.h): work in a forked child whose
// abort does not end the caller, and the CBC solve that uses it.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "tools/quantize/cbc_library.h"
#include "tools/quantize/isolated_call.h"
#include "tools/quantize/lp_solve_driver.h"

namespace tmq {
namespace {

TEST(QuantizeIsolated, ReturnsTheWorksBytes) {
  // More than a pipe holds (64 KiB), with zero bytes in it.
  std::string big(300000, 'x');
  big[17] = '\0';
  const IsolatedResult r = run_isolated([&](const IsolatedSend&) { return big; });
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.bytes, big);
}

TEST(QuantizeIsolated, AnAbortEndsTheChildOnly) {
  const IsolatedResult r = run_isolated([](const IsolatedSend&) -> std::string { std::abort(); });
  EXPECT_EQ(r.outcome, IsolatedResult::Outcome::killed);
  EXPECT_EQ(r.signal, SIGABRT);
  EXPECT_NE(r.message.find("SIGABRT"), std::string::npos) << r.message;
}

TEST(QuantizeIsolated, AnExitWithoutResultCountsAsKilled) {
  const IsolatedResult r = run_isolated([](const IsolatedSend&) -> std::string { std::_Exit(3); });
  EXPECT_EQ(r.outcome, IsolatedResult::Outcome::killed);
  EXPECT_NE(r.message.find("exit status 3"), std::string::npos) << r.message;
}

TEST(QuantizeIsolated, AnExceptionIsReportedWithItsMessage) {
  const IsolatedResult r = run_isolated([](const IsolatedSend&) -> std::string { throw std::runtime_error("no way"); });
  EXPECT_EQ(r.outcome, IsolatedResult::Outcome::threw);
  EXPECT_EQ(r.message, "no way");
}

TEST(QuantizeIsolated, MessagesArriveInOrderBeforeTheResult) {
  std::vector<std::string> got;
  const IsolatedResult r = run_isolated(
      [](const IsolatedSend& send) {
        for (int i = 0; i < 2000; ++i) send("m" + std::to_string(i) + std::string(i % 7 * 50, '.'));
        return std::string("done");
      },
      [&](const std::string& m) { got.push_back(m); });
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.bytes, "done");
  ASSERT_EQ(got.size(), 2000u);
  for (int i = 0; i < 2000; ++i) EXPECT_EQ(got[i], "m" + std::to_string(i) + std::string(i % 7 * 50, '.'));
}

TEST(QuantizeIsolated, CbcStrategiesStartWithTheDefault) {
  const auto& s = cbc_strategies();
  ASSERT_GE(s.size(), 2u);
  EXPECT_TRUE(s[0].empty());
  EXPECT_EQ(s[1], (std::vector<std::string>{"-preprocess", "off"}));
}

}  // namespace
}  // namespace tmq

namespace tmq {
namespace {

// A strategy that aborts (as Debian's CBC does on a failed assertion in Clp)
// is followed by the next, and the result says so.
TEST(QuantizeIsolated, AnAbortingCbcStrategyIsFollowedByTheNext) {
  const LinearProgram lp = read_lp_program("min: 2x + 3y;\nc1: x + y >= 3;\nc2: x <= 2;\nint x, y;\n", "t");
  std::vector<std::vector<std::string>> tried;
  const SolveResult r = solve_with_cbc_strategies(
      lp, {}, {{"-abort"}, {"-preprocess", "off"}},
      [&](const SolveOptions& o, const std::vector<std::string>& extra) {
        if (extra == std::vector<std::string>{"-abort"}) std::abort();
        return solve_cbc_in_process(lp, o, {}, extra);
      });
  ASSERT_EQ(r.status, SolveStatus::optimal) << r.lp_status_text;
  EXPECT_DOUBLE_EQ(r.objective, 7);
  ASSERT_EQ(r.values.size(), 2u);
  EXPECT_EQ(r.names, lp.col_names);
  EXPECT_NE(r.solver_note.find("CBC aborted with -abort (signal 6 (SIGABRT): an assertion inside CBC/Clp)"),
            std::string::npos)
      << r.solver_note;
  EXPECT_NE(r.solver_note.find("solved with -preprocess off instead"), std::string::npos) << r.solver_note;
}

TEST(QuantizeIsolated, EveryCbcStrategyAbortingIsANumericalFailure) {
  const LinearProgram lp = read_lp_program("min: x;\nc1: x >= 1;\nint x;\n", "t");
  const SolveResult r = solve_with_cbc_strategies(
      lp, {}, {{}, {"-x"}}, [](const SolveOptions&, const std::vector<std::string>&) -> SolveResult { std::abort(); });
  EXPECT_EQ(r.status, SolveStatus::numerical);
  EXPECT_FALSE(r.has_values());
  EXPECT_NE(r.lp_status_text.find("CBC aborted with its default strategy"), std::string::npos) << r.lp_status_text;
  EXPECT_NE(r.lp_status_text.find("CBC aborted with -x"), std::string::npos) << r.lp_status_text;
}

TEST(QuantizeIsolated, AFirstStrategyThatSolvesLeavesNoNote) {
  const LinearProgram lp = read_lp_program("min: x;\nc1: x >= 1;\nint x;\n", "t");
  const SolveResult r = solve_with_cbc_library(lp, {});
  ASSERT_EQ(r.status, SolveStatus::optimal);
  EXPECT_DOUBLE_EQ(r.objective, 1);
  EXPECT_TRUE(r.solver_note.empty()) << r.solver_note;
}

}  // namespace
}  // namespace tmq
