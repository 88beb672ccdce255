// The output writer (formats/output.h): devices and descriptors written
// through, links followed, read-only files refused, several outputs all or
// none, temporary files removed on errors and on SIGTERM.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "formats/errors.h"
#include "formats/output.h"
#include "tests/unit/test_util.h"

namespace fs = std::filesystem;

namespace {

struct TempFolder {
  fs::path dir;
  TempFolder() {
    std::string tmpl = (fs::temp_directory_path() / "tmq-output-test.XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp");
    dir = tmpl;
  }
  ~TempFolder() { fs::remove_all(dir); }
  std::string operator/(const std::string& name) const { return (dir / name).string(); }
  // Names of the files in the folder, sorted.
  std::vector<std::string> files() const {
    std::vector<std::string> v;
    for (const auto& e : fs::directory_iterator(dir)) v.push_back(e.path().filename().string());
    std::sort(v.begin(), v.end());
    return v;
  }
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void put(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

auto text(const std::string& s) {
  return [s](std::ostream& o) { o << s; };
}

}  // namespace

TEST(Output, NewFileGetsTheBytesAndUmaskMode) {
  TempFolder t;
  tmq::write_text_atomically(t / "a.txt", text("hello\n"));
  EXPECT_EQ(slurp(t / "a.txt"), "hello\n");
  const mode_t u = ::umask(0);
  ::umask(u);
  struct stat st {};
  ASSERT_EQ(::stat((t / "a.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0666 & ~u);
  EXPECT_EQ(t.files(), std::vector<std::string>{"a.txt"});  // no temporary file left
}

TEST(Output, ReplacingKeepsThePermissionBits) {
  TempFolder t;
  put(t / "a.txt", "old");
  ASSERT_EQ(::chmod((t / "a.txt").c_str(), 0640), 0);
  tmq::write_text_atomically(t / "a.txt", text("new"));
  EXPECT_EQ(slurp(t / "a.txt"), "new");
  struct stat st {};
  ASSERT_EQ(::stat((t / "a.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
}

TEST(Output, CharacterDeviceIsWrittenThroughNotReplaced) {
  tmq::write_text_atomically("/dev/null", text("discarded\n"));
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null is no longer a character device";
}

TEST(Output, FifoIsWrittenThrough) {
  TempFolder t;
  const std::string fifo = t / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] { got = slurp(fifo); });
  tmq::write_text_atomically(fifo, text("through the pipe\n"));
  reader.join();
  EXPECT_EQ(got, "through the pipe\n");
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_EQ(t.files(), std::vector<std::string>{"pipe"});
}

TEST(Output, SymlinkIsFollowedAndStaysALink) {
  TempFolder t;
  fs::create_directory(t.dir / "sub");
  put(t / "sub/target.txt", "old");
  ASSERT_EQ(::symlink("sub/target.txt", (t / "link").c_str()), 0);
  tmq::write_text_atomically(t / "link", text("new"));
  struct stat st {};
  ASSERT_EQ(::lstat((t / "link").c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
  EXPECT_EQ(slurp(t / "sub/target.txt"), "new");
  EXPECT_EQ(t.files(), (std::vector<std::string>{"link", "sub"}));
  // a dangling link creates its target
  ASSERT_EQ(::symlink("sub/fresh.txt", (t / "dangling").c_str()), 0);
  tmq::write_text_atomically(t / "dangling", text("x"));
  EXPECT_EQ(slurp(t / "sub/fresh.txt"), "x");
}

TEST(Output, ReadOnlyFileIsRefusedAndUnchanged) {
  TempFolder t;
  put(t / "ro.txt", "keep");
  ASSERT_EQ(::chmod((t / "ro.txt").c_str(), 0444), 0);
  const tmq::Error e = tmq::test::catch_error([&] { tmq::write_text_atomically(t / "ro.txt", text("lost")); });
  EXPECT_EQ(e.code(), tmq::ExitCode::io);
  EXPECT_EQ(e.file(), t / "ro.txt");
  EXPECT_NE(std::string(e.what()).find("read-only"), std::string::npos) << e.what();
  EXPECT_EQ(slurp(t / "ro.txt"), "keep");
  EXPECT_EQ(t.files(), std::vector<std::string>{"ro.txt"});
}

TEST(Output, DirectoryEmptyPathAndMissingFolderAreRefused) {
  TempFolder t;
  EXPECT_EQ(tmq::test::catch_error([&] { tmq::write_text_atomically(t.dir.string(), text("x")); }).code(),
            tmq::ExitCode::io);
  const tmq::Error empty = tmq::test::catch_error([&] { tmq::write_text_atomically("", text("x")); });
  EXPECT_EQ(empty.code(), tmq::ExitCode::io);
  EXPECT_EQ(empty.file(), "''");
  const tmq::Error missing = tmq::test::catch_error([&] { tmq::write_text_atomically(t / "no/such/x.txt", text("x")); });
  EXPECT_EQ(missing.code(), tmq::ExitCode::io);
  EXPECT_EQ(missing.file(), t / "no/such/x.txt");
}

TEST(Output, SeveralOutputsAllOrNone) {
  TempFolder t;
  put(t / "a.txt", "old a");
  {
    tmq::OutputSet out;
    out.add(t / "a.txt", text("new a"));
    EXPECT_EQ(tmq::test::catch_error([&] { out.add(t / "missing/b.txt", text("b")); }).code(), tmq::ExitCode::io);
    // the set is dropped uncommitted: a is untouched, nothing left behind
  }
  EXPECT_EQ(slurp(t / "a.txt"), "old a");
  EXPECT_EQ(t.files(), std::vector<std::string>{"a.txt"});
  {
    tmq::OutputSet out;
    out.add(t / "a.txt", text("new a"));
    EXPECT_THROW(out.add(t / "b.txt", [](std::ostream&) { throw std::runtime_error("writer failed"); }),
                 std::runtime_error);
  }
  EXPECT_EQ(slurp(t / "a.txt"), "old a");
  EXPECT_EQ(t.files(), std::vector<std::string>{"a.txt"});
  {
    tmq::OutputSet out;
    out.add(t / "a.txt", text("new a"));
    out.add(t / "b.txt", text("new b"));
    EXPECT_EQ(slurp(t / "a.txt"), "old a");  // nothing visible before commit
    out.commit();
  }
  EXPECT_EQ(slurp(t / "a.txt"), "new a");
  EXPECT_EQ(slurp(t / "b.txt"), "new b");
}

TEST(Output, DescriptorPathsWriteToTheDescriptor) {
  TempFolder t;
  const int fd = ::open((t / "log").c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::write(fd, "first\n", 6), 6);
  tmq::write_text_atomically("/dev/fd/" + std::to_string(fd), text("second\n"));
  ::close(fd);
  EXPECT_EQ(slurp(t / "log"), "first\nsecond\n");  // appended, not truncated or replaced
}

TEST(Output, TemporaryFileIsRemovedOnSigterm) {
  TempFolder t;
  const std::string path = t / "big.txt";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    tmq::OutputSet out;
    out.add(path, [](std::ostream& o) {
      o << "partial";
      o.flush();
      ::raise(SIGTERM);  // killed in the middle of writing
    });
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_TRUE(t.files().empty()) << "left behind: " << (t.files().empty() ? "" : t.files()[0]);
}
