// Text helpers of formats/text_io: blanks, fields, and the line helpers the
// sectioned formats (T-mesh, layout) read their headers, kinds and end with.
#include <gtest/gtest.h>

#include <sstream>

#include "formats/errors.h"
#include "formats/tmesh.h"
#include "formats/text_io.h"
#include "tests/unit/quantize_configs.h"
#include "tests/unit/test_util.h"

namespace tmq {
namespace {

using test::catch_error;

TEST(TextIo, TrimBlanks) {
  EXPECT_EQ(trim_blanks(" \t a b \r"), "a b");
  EXPECT_EQ(trim_blanks("x"), "x");
  EXPECT_EQ(trim_blanks(" \r\t "), "");
  EXPECT_EQ(trim_blanks(""), "");
}

TEST(TextIo, SplitFields) {
  EXPECT_EQ(split_fields("  a\tbb \r c\r"), (std::vector<std::string_view>{"a", "bb", "c"}));
  EXPECT_EQ(split_fields("a\rb", " \t"), (std::vector<std::string_view>{"a\rb"}));
  EXPECT_TRUE(split_fields(" \t ").empty());
  std::vector<std::string_view> out{"stale"};
  split_fields("x y", " ", out);
  EXPECT_EQ(out, (std::vector<std::string_view>{"x", "y"}));
}

TEST(TextIo, LineReaderSplitsOnSpaceAndTabOnly) {
  LineReader r("  a\tb # c d\n\n e\r\n", "f");
  ASSERT_TRUE(r.next());
  EXPECT_EQ(r.tokens(), (std::vector<std::string_view>{"a", "b"}));
  EXPECT_EQ(r.line_number(), 1);
  ASSERT_TRUE(r.next());
  EXPECT_EQ(r.tokens(), (std::vector<std::string_view>{"e"}));
  EXPECT_EQ(r.line_number(), 3);
  EXPECT_FALSE(r.next());
}

std::string message_of(const std::string& text, void (*read)(LineReader&)) {
  LineReader r(text, "x.txt");
  Error e = catch_error([&] { read(r); });
  EXPECT_EQ(e.code(), ExitCode::parse) << e.what();
  return e.what();
}

TEST(TextIo, MagicLine) {
  auto read = [](LineReader& r) { read_magic_line(r, "tmesh", "T-mesh"); };
  LineReader ok("# c\ntmesh 1\n", "x.txt");
  read(ok);
  EXPECT_EQ(ok.line_number(), 2);
  EXPECT_EQ(message_of("", read), "empty file: not a T-mesh");
  EXPECT_EQ(message_of("layout 1\n", read), "not a T-mesh file (first line must be 'tmesh 1')");
  EXPECT_EQ(message_of("tmesh 2\n", read), "unsupported T-mesh version 2 (this tmq reads version 1)");
  EXPECT_EQ(message_of("tmesh 1 x\n", read), "expected 2 fields, found 3");
}

TEST(TextIo, KeywordLineAndEnd) {
  auto input = [](LineReader& r) { next_keyword_line(r, "input", 2); };
  auto input_short = [](LineReader& r) { next_keyword_line(r, "input", 2, "unexpected end of file"); };
  auto end = [](LineReader& r) { read_end_line(r); };
  EXPECT_EQ(message_of("", input), "unexpected end of file, expected 'input'");
  EXPECT_EQ(message_of("", input_short), "unexpected end of file");
  EXPECT_EQ(message_of("mesh 1 2\n", input), "expected 'input', found 'mesh'");
  EXPECT_EQ(message_of("input a b\n", input), "expected 2 fields, found 3");
  EXPECT_EQ(message_of("", end), "missing 'end' line");
  EXPECT_EQ(message_of("end\nx\n", end), "content after 'end'");
  LineReader ok("end\n# trailing comment\n", "x.txt");
  read_end_line(ok);
}

TEST(TextIo, ReadKindNamesTheChoices) {
  LineReader r("0 tjunction\n0 star\n", "x.txt");
  ASSERT_TRUE(r.next());
  const std::initializer_list<NodeKind> all{NodeKind::cone, NodeKind::corner, NodeKind::crossing, NodeKind::tjunction};
  EXPECT_EQ(read_kind(r, 1, all, "node kind"), NodeKind::tjunction);
  ASSERT_TRUE(r.next());
  Error e = catch_error([&] { read_kind(r, 1, all, "node kind"); });
  EXPECT_EQ(std::string(e.what()), "unknown node kind 'star' (cone, corner, crossing, tjunction)");
  EXPECT_EQ(e.file(), "x.txt");
  EXPECT_EQ(e.line(), 2);
}

// The T-mesh reader's messages for a broken header, kind and end.
TEST(TextIo, TMeshReaderMessages) {
  std::ostringstream o;
  write_tmesh(o, test::strip_2x1());
  const std::string text = o.str();
  EXPECT_NO_THROW(read_tmesh(text, "t.tmesh"));
  auto message = [](const std::string& t) { return std::string(catch_error([&] { read_tmesh(t, "t.tmesh"); }).what()); };
  EXPECT_EQ(message("tmesh 3" + text.substr(7)), "unsupported T-mesh version 3 (this tmq reads version 1)");
  EXPECT_EQ(message(text.substr(0, text.find("\nmesh ") + 1)), "unexpected end of file");
  // the kind of trace 0: the word after "0 " on the line after "traces N" and its comment
  std::string t = text;
  const size_t rec = t.find("\n0 ", t.find("\ntraces ")) + 3;
  t.replace(rec, t.find(' ', rec) - rec, "rocket");
  EXPECT_EQ(message(t), "unknown trace kind 'rocket' (motorcycle, boundary, feature)");
  EXPECT_EQ(message(text + "x\n"), "content after 'end'");
}

}  // namespace
}  // namespace tmq
