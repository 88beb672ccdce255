#include "formats/output.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>

#include "formats/errors.h"
#include "formats/text_io.h"

namespace tmq {

namespace {

// ---- temporary files removed on a fatal signal (async-signal-safe) ----------

constexpr int kSlots = 64;
struct TmpSlot {
  volatile sig_atomic_t used = 0;
  char path[4096] = {};
};
TmpSlot g_slots[kSlots];
std::mutex g_slots_mutex;

void remove_tmp_files_and_die(int sig) {
  for (TmpSlot& s : g_slots)
    if (s.used) ::unlink(s.path);
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

void install_signal_cleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) != 0) continue;
      // an ignored signal (nohup) or a handler of someone else's stays as it is
      if ((old.sa_flags & SA_SIGINFO) || old.sa_handler != SIG_DFL) continue;
      struct sigaction sa {};
      sa.sa_handler = remove_tmp_files_and_die;
      sigemptyset(&sa.sa_mask);
      ::sigaction(sig, &sa, nullptr);
    }
  });
}

// The slot of `path`, or -1 when the path is too long or all slots are taken
// (the file is then still removed on every ordinary exit path).
int register_tmp(const std::string& path) {
  install_signal_cleanup();
  if (path.size() >= sizeof(TmpSlot::path)) return -1;
  std::lock_guard<std::mutex> lock(g_slots_mutex);
  for (int i = 0; i < kSlots; ++i) {
    if (g_slots[i].used) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].used = 1;
    return i;
  }
  return -1;
}

void unregister_tmp(int slot) {
  if (slot < 0) return;
  std::lock_guard<std::mutex> lock(g_slots_mutex);
  g_slots[slot].used = 0;
}

// ---- what a path names ------------------------------------------------------

// The file descriptor that "-", /dev/stdout, /dev/stderr, /dev/fd/N or
// /proc/self/fd/N stands for.
std::optional<int> descriptor_path(const std::string& p) {
  if (p == "-" || p == "/dev/stdout") return 1;
  if (p == "/dev/stderr") return 2;
  for (const char* prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    const size_t n = std::strlen(prefix);
    if (p.size() > n && p.compare(0, n, prefix) == 0) {
      long long fd = -1;
      if (parse_int(std::string_view(p).substr(n), fd) && fd >= 0 && fd < (1 << 20)) return static_cast<int>(fd);
    }
  }
  return std::nullopt;
}

// `path` with every symbolic link of its last component followed (a dangling
// link gives the path it points to, which is then created).
std::string follow_links(const std::string& path) {
  std::string p = path;
  for (int depth = 0; depth < 40; ++depth) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    std::vector<char> buf(4096);
    const ssize_t n = ::readlink(p.c_str(), buf.data(), buf.size() - 1);
    if (n < 0) throw IoError(std::string("cannot read the symbolic link: ") + std::strerror(errno), path);
    std::string target(buf.data(), static_cast<size_t>(n));
    if (target.empty()) throw IoError("the symbolic link is empty", path);
    if (target[0] != '/') {
      const size_t slash = p.rfind('/');
      if (slash != std::string::npos) target = p.substr(0, slash + 1) + target;
    }
    p = target;
  }
  throw IoError("too many levels of symbolic links", path);
}

mode_t process_umask() {
  static const mode_t m = [] {
    const mode_t u = ::umask(0);
    ::umask(u);
    return u;
  }();
  return m;
}

bool may_write(const struct stat& st, const std::string& path) {
  if (::geteuid() == 0) return (st.st_mode & 0222) != 0;  // root: the file says it is read-only
  return ::access(path.c_str(), W_OK) == 0;
}

void write_all(int fd, const std::string& bytes, const std::string& name) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw IoError(std::string("write failed: ") + std::strerror(errno), name);
    }
    done += static_cast<size_t>(n);
  }
}

}  // namespace

// One staged output: either bytes for a stream (descriptor or device), or a
// temporary file next to its target.
struct OutputSet::Staged {
  std::string name;    // as the user gave it, for messages
  std::string target;  // the file that is replaced, or the device opened
  std::optional<int> fd;
  bool device = false;
  std::string bytes;   // stream outputs
  std::string tmp;     // file outputs
  int slot = -1;

  ~Staged() {
    if (!tmp.empty()) ::unlink(tmp.c_str());
    unregister_tmp(slot);
  }
};

OutputSet::OutputSet() = default;
OutputSet::~OutputSet() = default;

void OutputSet::add(const std::string& path, const std::function<void(std::ostream&)>& write) {
  if (committed_) throw std::logic_error("OutputSet::add after commit");
  if (path.empty()) throw IoError("the output path is empty", "''");
  auto s = std::make_unique<Staged>();
  s->name = path;
  s->fd = descriptor_path(path);
  if (!s->fd) {
    s->target = follow_links(path);
    struct stat st {};
    const bool exists = ::stat(s->target.c_str(), &st) == 0;
    if (exists && S_ISDIR(st.st_mode)) throw IoError("is a directory, not a file to write", path);
    s->device = exists && !S_ISREG(st.st_mode);
    if (exists && !s->device && !may_write(st, s->target))
      throw IoError("the file is read-only; refusing to replace it (change its mode or remove it first)", path);
    if (!s->device) {
      const mode_t mode = exists ? (st.st_mode & 07777) : (0666 & ~process_umask());
      std::string tmpl = s->target + ".tmp.XXXXXX";
      std::vector<char> buf(tmpl.begin(), tmpl.end());
      buf.push_back('\0');
      const int fd = ::mkstemp(buf.data());
      if (fd < 0)
        throw IoError(std::string("cannot create the output next to it (") + std::strerror(errno) +
                          "; does its folder exist and is it writable?)",
                      path);
      s->tmp = buf.data();
      s->slot = register_tmp(s->tmp);
      const int rc = ::fchmod(fd, mode);
      ::close(fd);
      if (rc != 0) throw IoError(std::string("cannot set the mode of the output: ") + std::strerror(errno), path);
      std::ofstream out(s->tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw IoError("cannot open for writing", path);
      write(out);  // an exception here: ~Staged removes the temporary file
      out.flush();
      if (!out) throw IoError("write failed (disk full?)", path);
      out.close();
      if (!out) throw IoError("write failed (disk full?)", path);
      staged_.push_back(std::move(s));
      return;
    }
  }
  std::ostringstream ss;
  write(ss);
  s->bytes = std::move(ss).str();
  staged_.push_back(std::move(s));
}

void OutputSet::commit() {
  if (committed_) return;
  std::cout.flush();
  std::cerr.flush();
  for (auto& s : staged_) {
    if (s->fd) {
      write_all(*s->fd, s->bytes, *s->fd == 1 ? "-" : s->name);
    } else if (s->device) {
      int fd;
      do fd = ::open(s->target.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
      while (fd < 0 && errno == EINTR);
      if (fd < 0) throw IoError(std::string("cannot open for writing: ") + std::strerror(errno), s->name);
      try {
        write_all(fd, s->bytes, s->name);
      } catch (...) {
        ::close(fd);
        throw;
      }
      if (::close(fd) != 0 && errno != EINTR)
        throw IoError(std::string("write failed: ") + std::strerror(errno), s->name);
    }
  }
  for (auto& s : staged_) {
    if (s->tmp.empty()) continue;
    if (std::rename(s->tmp.c_str(), s->target.c_str()) != 0)
      throw IoError(std::string("cannot move the finished output into place: ") + std::strerror(errno), s->name);
    s->tmp.clear();
    unregister_tmp(s->slot);
    s->slot = -1;
  }
  committed_ = true;
}

void write_text_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  OutputSet out;
  out.add(path, write);
  out.commit();
}

}  // namespace tmq
