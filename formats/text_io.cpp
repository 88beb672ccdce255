#include "formats/text_io.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "formats/errors.h"

namespace tmq {

std::string read_text_file(const std::string& path) {
  if (path == "-") {
    std::ostringstream ss;
    ss << std::cin.rdbuf();
    if (std::cin.bad()) throw IoError("cannot read standard input", "-");
    return ss.str();
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) throw IoError("is a directory, not a file", path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(std::string("cannot open for reading (") + std::strerror(errno) + ")", path);
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw IoError("read failed", path);
  return s;
}

std::string format_degrees_2(double radians) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", radians * 180.0 / M_PI);
  return buf;
}

std::string format_double(double x) {
  if (x == 0) return "0";  // also folds -0 to 0: same bytes for the same value
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

bool parse_double(std::string_view t, double& out) {
  if (t.empty()) return false;
  const char* b = t.data();
  const char* e = t.data() + t.size();
  if (*b == '+') ++b;
  auto r = std::from_chars(b, e, out);
  return r.ec == std::errc() && r.ptr == e;
}

bool parse_int(std::string_view t, long long& out) {
  if (t.empty()) return false;
  const char* b = t.data();
  const char* e = t.data() + t.size();
  if (*b == '+') ++b;
  auto r = std::from_chars(b, e, out);
  return r.ec == std::errc() && r.ptr == e;
}

std::string_view trim_blanks(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

void split_fields(std::string_view s, std::string_view blanks, std::vector<std::string_view>& out) {
  // a plain loop, not blanks.find: this is the inner loop of every reader
  auto is_blank = [blanks](char c) {
    for (char b : blanks)
      if (c == b) return true;
    return false;
  };
  out.clear();
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_blank(s[i])) ++i;
    size_t j = i;
    while (j < s.size() && !is_blank(s[j])) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
}

std::vector<std::string_view> split_fields(std::string_view s, std::string_view blanks) {
  std::vector<std::string_view> out;
  split_fields(s, blanks, out);
  return out;
}

LineReader::LineReader(std::string text, std::string file_name)
    : text_(std::move(text)), file_(std::move(file_name)) {
  if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;  // a UTF-8 byte order mark
}

bool LineReader::next() {
  while (pos_ < text_.size()) {
    // a line ends at "\n", "\r\n" or a lone "\r" (old Mac files)
    size_t end = text_.find_first_of("\r\n", pos_);
    if (end == std::string::npos) end = text_.size();
    ++line_no_;
    line_ = std::string_view(text_).substr(pos_, end - pos_);
    pos_ = end + (end + 1 < text_.size() && text_[end] == '\r' && text_[end + 1] == '\n' ? 2 : 1);
    std::string_view body = line_;
    if (size_t h = body.find('#'); h != std::string_view::npos) body = body.substr(0, h);
    split_fields(body, " \t", tokens_);
    if (!tokens_.empty()) return true;
  }
  tokens_.clear();
  return false;
}

void LineReader::expect_room_for(long long count, size_t min_bytes, std::string_view what) const {
  if (count < 0) fail("negative count of " + std::string(what));
  // the last record may lack its line end
  if (static_cast<unsigned long long>(count) > (bytes_left() + 1) / min_bytes)
    fail("the header says " + std::to_string(count) + " " + std::string(what) + ", but the rest of the file (" +
         std::to_string(bytes_left()) + " bytes) cannot hold them");
}

void LineReader::fail(const std::string& message) const {
  throw ParseError(message, file_, line_no_);
}

double LineReader::real(size_t i) const {
  if (i >= tokens_.size()) fail("expected a number in field " + std::to_string(i + 1));
  double v;
  if (!parse_double(tokens_[i], v)) fail("'" + std::string(tokens_[i]) + "' is not a number");
  if (!std::isfinite(v)) fail("'" + std::string(tokens_[i]) + "' is not a finite number");
  return v;
}

long long LineReader::integer(size_t i) const {
  if (i >= tokens_.size()) fail("expected an integer in field " + std::to_string(i + 1));
  long long v;
  if (!parse_int(tokens_[i], v)) fail("'" + std::string(tokens_[i]) + "' is not an integer");
  return v;
}

long long LineReader::index(size_t i, long long count, const char* what) const {
  long long v = integer(i);
  if (v < 0 || v >= count)
    fail(std::string(what) + " index " + std::to_string(v) + " out of range [0, " +
         std::to_string(count) + ")");
  return v;
}

void LineReader::expect_count(size_t n) const {
  if (tokens_.size() != n)
    fail("expected " + std::to_string(n) + " fields, found " + std::to_string(tokens_.size()));
}

void LineReader::expect_at_least(size_t n) const {
  if (tokens_.size() < n)
    fail("expected at least " + std::to_string(n) + " fields, found " +
         std::to_string(tokens_.size()));
}

void LineReader::expect_keyword(size_t i, std::string_view kw) const {
  if (i >= tokens_.size() || tokens_[i] != kw)
    fail("expected '" + std::string(kw) + "'" +
         (i < tokens_.size() ? ", found '" + std::string(tokens_[i]) + "'" : std::string()));
}

void read_magic_line(LineReader& r, std::string_view keyword, std::string_view what) {
  const std::string kw(keyword), name(what);
  if (!r.next()) r.fail("empty file: not a " + name);
  if (r.tokens()[0] != keyword) r.fail("not a " + name + " file (first line must be '" + kw + " 1')");
  r.expect_count(2);
  if (r.integer(1) != 1)
    r.fail("unsupported " + name + " version " + std::string(r.tokens()[1]) + " (this tmq reads version 1)");
}

void next_keyword_line(LineReader& r, std::string_view keyword, size_t n_tokens, std::string_view eof_message) {
  if (!r.next())
    r.fail(eof_message.empty() ? "unexpected end of file, expected '" + std::string(keyword) + "'"
                               : std::string(eof_message));
  r.expect_keyword(0, keyword);
  r.expect_count(n_tokens);
}

long read_section_count(LineReader& r, std::string_view keyword) {
  next_keyword_line(r, keyword, 2, "unexpected end of file, expected '" + std::string(keyword) + " <count>'");
  long long n = r.integer(1);
  if (n < 0) r.fail("negative count");
  r.expect_room_for(n, 2, "records in section '" + std::string(keyword) + "'");  // "0\n" at least
  return static_cast<long>(n);
}

void next_record(LineReader& r, long index, std::string_view section) {
  if (!r.next()) r.fail("unexpected end of file in section '" + std::string(section) + "'");
  long long id = r.integer(0);
  if (id != index)
    r.fail("record index " + std::to_string(id) + " where " + std::to_string(index) + " was expected in section '" +
           std::string(section) + "'");
}

void read_end_line(LineReader& r) {
  if (!r.next()) r.fail("missing 'end' line");
  r.expect_keyword(0, "end");
  if (r.next()) r.fail("content after 'end'");
}

}  // namespace tmq
