// Runs a piece of work in a forked child process, so that an abort inside a
// third-party library (an assertion in CBC/Clp, which Debian builds with
// assertions on) ends the child and not tmq-quantize. The work returns its
// result as bytes; the child writes them into a pipe and leaves with _exit,
// the parent reads them and reaps the child. While it runs, the work can send
// messages (e.g. progress), which the parent hands to `on_message` as they
// come. Work that throws is reported with the exception's message. The
// parent's stdio buffers are flushed before the fork, so nothing it had
// buffered is written twice.
#pragma once
#include <functional>
#include <string>

namespace tmq {

struct IsolatedResult {
  enum class Outcome { ok, threw, killed, failed } outcome = Outcome::failed;
  std::string bytes;    // ok: what the work returned
  std::string message;  // threw: the exception's what(); killed: the signal; failed: why it could not run
  int signal = 0;       // killed: the signal number
  bool ok() const { return outcome == Outcome::ok; }
};

using IsolatedSend = std::function<void(const std::string&)>;

IsolatedResult run_isolated(const std::function<std::string(const IsolatedSend& send)>& work,
                            const std::function<void(const std::string&)>& on_message = {});

}  // namespace tmq
