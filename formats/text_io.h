// Text input/output shared by every tool: whole-file reads ("-" = stdin),
// the output writer (formats/output.h: atomic, all-or-none, devices and links
// written through), a line tokenizer that
// keeps line numbers for messages, and shortest round-trip number printing.
#pragma once
#include <functional>
#include <initializer_list>
#include <optional>
#include <iosfwd>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "formats/output.h"  // write_text_atomically, OutputSet

namespace tmq {

// Reads the whole file (or stdin for "-"). Throws IoError naming the file.
std::string read_text_file(const std::string& path);

// Shortest decimal text that reads back to exactly the same double.
std::string format_double(double x);
// x rounded to one decimal, then as format_double ("209.9", "90"): angles in messages.
inline std::string format_tenths(double x) { return format_double(std::round(x * 10) / 10); }
// An angle given in radians, in degrees with two decimals ("36.50"): feature-graph messages.
std::string format_degrees_2(double radians);

// Parses a whole token as a finite or non-finite double / integer.
// Returns false if the token is not a complete number.
bool parse_double(std::string_view token, double& out);
bool parse_int(std::string_view token, long long& out);

// `s` without leading and trailing blanks (space, tab, carriage return).
std::string_view trim_blanks(std::string_view s);
// The maximal runs of characters of `s` that are not in `blanks`, in order;
// the second form reuses `out` (cleared first).
std::vector<std::string_view> split_fields(std::string_view s, std::string_view blanks = " \t\r");
void split_fields(std::string_view s, std::string_view blanks, std::vector<std::string_view>& out);

// A line-oriented tokenizer: splits on blanks, strips '#' comments,
// remembers the 1-based line number of the current line.
class LineReader {
 public:
  LineReader(std::string text, std::string file_name);
  // Advances to the next line that has at least one token. False at the end.
  bool next();
  const std::vector<std::string_view>& tokens() const { return tokens_; }
  long line_number() const { return line_no_; }
  const std::string& file_name() const { return file_; }
  std::string_view line_text() const { return line_; }
  // Throws ParseError "<file>:<line>: <message>".
  [[noreturn]] void fail(const std::string& message) const;
  // Token helpers that fail with a message naming the token on error.
  double real(size_t i) const;
  long long integer(size_t i) const;
  long long index(size_t i, long long count, const char* what) const;  // 0 <= v < count
  void expect_count(size_t n) const;          // exactly n tokens
  void expect_at_least(size_t n) const;       // at least n tokens
  void expect_keyword(size_t i, std::string_view kw) const;
  // Bytes after the current line.
  size_t bytes_left() const { return pos_ < text_.size() ? text_.size() - pos_ : 0; }
  // Fails unless `count` records of at least `min_bytes` bytes each fit in the
  // rest of the file: a header count no file could back is refused before
  // anything is allocated for it.
  void expect_room_for(long long count, size_t min_bytes, std::string_view what) const;

 private:
  std::string text_, file_;
  size_t pos_ = 0;
  long line_no_ = 0;
  std::string_view line_;
  std::vector<std::string_view> tokens_;
};

// Helpers shared by the sectioned formats (T-mesh, layout):
// reads the first line "<keyword> 1" of a file of kind `what` (e.g. "tmesh",
// "T-mesh"): fails on an empty file, another keyword or another version;
void read_magic_line(LineReader& r, std::string_view keyword, std::string_view what);
// advances to the line "<keyword> ..." of exactly n_tokens fields; at the end
// of the file fails with eof_message (empty: "unexpected end of file, expected
// '<keyword>'");
void next_keyword_line(LineReader& r, std::string_view keyword, size_t n_tokens, std::string_view eof_message = {});
// reads the line "<keyword> <count>" and returns the count (>= 0);
long read_section_count(LineReader& r, std::string_view keyword);
// advances to the next record of `section` and checks that it starts with `index`;
void next_record(LineReader& r, long index, std::string_view section);
// reads the last line "end" and checks that nothing follows it;
void read_end_line(LineReader& r);
// the enumerator of `all` whose to_string() is `s`, if any;
template <class T>
std::optional<T> parse_kind(std::string_view s, std::initializer_list<T> all) {
  for (T k : all)
    if (s == to_string(k)) return k;
  return std::nullopt;
}
// the enumerator of `all` named by field i, else fails with "unknown <what>
// '<field>' (<the names of all>)".
template <class T>
T read_kind(const LineReader& r, size_t i, std::initializer_list<T> all, std::string_view what) {
  if (i >= r.tokens().size()) r.fail("expected a " + std::string(what) + " in field " + std::to_string(i + 1));
  if (auto k = parse_kind(r.tokens()[i], all)) return *k;
  std::string names;
  for (T k : all) names += (names.empty() ? "" : ", ") + std::string(to_string(k));
  r.fail("unknown " + std::string(what) + " '" + std::string(r.tokens()[i]) + "' (" + names + ")");
}

}  // namespace tmq
