#include "tools/quantize/isolated_call.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>

namespace tmq {

namespace {

bool write_all(int fd, const char* p, size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

// The child's result: one tag byte ('o' ok, 't' threw) and the payload;
// its messages: a 4-byte length and the bytes, each.
[[noreturn]] void child(int result_fd, int message_fd, const std::function<std::string(const IsolatedSend&)>& work) {
  const IsolatedSend send = [message_fd](const std::string& m) {
    const uint32_t n = static_cast<uint32_t>(m.size());
    write_all(message_fd, reinterpret_cast<const char*>(&n), sizeof n);
    write_all(message_fd, m.data(), m.size());
  };
  std::string out;
  try {
    out = "o" + work(send);
  } catch (const std::exception& e) {
    out = std::string("t") + e.what();
  } catch (...) {
    out = "tan exception that is no std::exception";
  }
  ::close(message_fd);
  const bool written = write_all(result_fd, out.data(), out.size());
  ::close(result_fd);
  ::_exit(written ? 0 : 1);
}

}  // namespace

IsolatedResult run_isolated(const std::function<std::string(const IsolatedSend&)>& work,
                            const std::function<void(const std::string&)>& on_message) {
  IsolatedResult r;
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  int result_pipe[2], message_pipe[2];
  if (::pipe(result_pipe) != 0) {
    r.message = std::string("cannot create a pipe: ") + std::strerror(errno);
    return r;
  }
  if (::pipe(message_pipe) != 0) {
    r.message = std::string("cannot create a pipe: ") + std::strerror(errno);
    ::close(result_pipe[0]);
    ::close(result_pipe[1]);
    return r;
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    r.message = std::string("cannot fork: ") + std::strerror(errno);
    for (int fd : {result_pipe[0], result_pipe[1], message_pipe[0], message_pipe[1]}) ::close(fd);
    return r;
  }
  if (pid == 0) {
    ::close(result_pipe[0]);
    ::close(message_pipe[0]);
    child(result_pipe[1], message_pipe[1], work);
  }
  ::close(result_pipe[1]);
  ::close(message_pipe[1]);
  // Both pipes are read as data comes (a child blocked on a full pipe would
  // never finish), until both are closed.
  std::string got, messages;
  pollfd fds[2] = {{result_pipe[0], POLLIN, 0}, {message_pipe[0], POLLIN, 0}};
  int open_fds = 2;
  char buf[1 << 16];
  while (open_fds > 0) {
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = ::read(fds[i].fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        ::close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
        continue;
      }
      (i == 0 ? got : messages).append(buf, static_cast<size_t>(n));
    }
    // Hand over every complete message.
    size_t at = 0;
    while (messages.size() - at >= sizeof(uint32_t)) {
      uint32_t len;
      std::memcpy(&len, messages.data() + at, sizeof len);
      if (messages.size() - at - sizeof len < len) break;
      if (on_message) on_message(messages.substr(at + sizeof len, len));
      at += sizeof len + len;
    }
    messages.erase(0, at);
  }
  for (const pollfd& p : fds)
    if (p.fd >= 0) ::close(p.fd);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      r.message = std::string("cannot wait for the child process: ") + std::strerror(errno);
      return r;
    }
  }
  if (WIFSIGNALED(status)) {
    r.outcome = IsolatedResult::Outcome::killed;
    r.signal = WTERMSIG(status);
    const char* name = ::sigabbrev_np(r.signal);
    r.message = "signal " + std::to_string(r.signal) + (name ? std::string(" (SIG") + name + ")" : std::string());
    return r;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || got.empty()) {
    r.outcome = IsolatedResult::Outcome::killed;
    r.message = "exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + " without a result";
    return r;
  }
  r.outcome = got[0] == 'o' ? IsolatedResult::Outcome::ok : IsolatedResult::Outcome::threw;
  (r.ok() ? r.bytes : r.message) = got.substr(1);
  return r;
}

}  // namespace tmq
