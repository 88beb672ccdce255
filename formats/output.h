// The one output writer of every tool.
//
// What a path names decides how it is written:
//   "-", /dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N
//                      the bytes go to that file descriptor as it is (a
//                      redirection `>>` keeps appending, a pipe stays a pipe);
//   an existing character device, FIFO or socket (e.g. /dev/null)
//                      opened and written through, never replaced;
//   a symbolic link    followed to its final target, which is then treated as
//                      below (the link stays a link);
//   a regular file, or a path that does not exist yet
//                      written to "<target>.tmp.<random>" in the same folder and
//                      renamed onto the target only when everything was written
//                      (a failed or killed run leaves the old file untouched);
//                      an existing file keeps its permission bits, a new one gets
//                      0666 minus the umask;
//   an existing file without write permission (no write bit for the caller;
//   for root, no write bit at all), a directory, or ""
//                      refused with an IoError naming it.
// An OutputSet commits several outputs all or none: every output is rendered
// (regular files into their temporary files, streams into memory) before any of
// them is put in place, so a run that fails on its third output has not replaced
// the first two. Temporary files are removed when the set is destroyed
// uncommitted and when the process gets SIGINT, SIGTERM, SIGHUP or SIGPIPE.
#pragma once
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace tmq {

class OutputSet {
 public:
  OutputSet();
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // Renders `write` for `path` now (see above where the bytes go); nothing is
  // visible at `path` before commit(). Throws IoError naming the path, and
  // rethrows what `write` throws.
  void add(const std::string& path, const std::function<void(std::ostream&)>& write);
  // Puts every output in place: streams first (a closed pipe fails the whole
  // set before any file is replaced), then the renames. Throws IoError.
  void commit();

 private:
  struct Staged;
  std::vector<std::unique_ptr<Staged>> staged_;
  bool committed_ = false;
};

// One output, committed at once: OutputSet{}.add(path, write).commit().
void write_text_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);

}  // namespace tmq
