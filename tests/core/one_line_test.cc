// OneLine, the formatter of every error message: one line, bounded length, nothing a terminal
// would interpret — checked against the properties themselves, byte by byte.
#include <gtest/gtest.h>

#include <string>

#include "wsd/core/errors.h"

namespace wsd {
namespace {

// True when every byte is printable ASCII or part of a well-formed 2-byte UTF-8 sequence (é, ×).
bool PrintableUtf8(const std::string& text) {
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7F) continue;
    if (c >= 0xC2 && c < 0xE0 && i + 1 < text.size() && (static_cast<unsigned char>(text[i + 1]) & 0xC0) == 0x80) {
      ++i;
      continue;
    }
    if (c == 0xE2 && text.compare(i, 3, "…") == 0) {  // the cut marker
      i += 2;
      continue;
    }
    return false;
  }
  return true;
}

TEST(OneLine, EscapesControlCharactersAndBytesThatAreNotUtf8) {
  EXPECT_EQ(OneLine("a\nb\tc\rd\x01", 100), "a\\nb\\tc\\rd\\x01");
  EXPECT_EQ(OneLine("caf\xC3\xA9", 100), "caf\xC3\xA9");  // é stays
  EXPECT_EQ(OneLine("x\x9E\xD7y", 100), "x\\x9E\\xD7y");  // a stray continuation, a lead byte without one
  EXPECT_EQ(OneLine("\x7F", 100), "\\x7F");
}

TEST(OneLine, BoundsTheOutputNotOnlyTheInput) {
  // 1000 control bytes become 4000 bytes of escapes: the output is still cut at the bound.
  const std::string text(1000, '\x0F');
  const std::string line = OneLine(text, 200);
  const size_t cut = line.find("…");
  ASSERT_NE(cut, std::string::npos);
  EXPECT_LE(cut, 200u);
  EXPECT_EQ(cut % 4, 0u);  // whole escapes only
  EXPECT_NE(line.find("(950 more bytes)"), std::string::npos) << line;
  EXPECT_TRUE(PrintableUtf8(line));
}

TEST(OneLine, NeverCutsInsideAUtf8Character) {
  std::string text;
  for (int i = 0; i < 300; ++i) text += "\xC3\xA9";  // é × 300 = 600 bytes
  for (size_t bound : {1u, 2u, 3u, 199u, 200u}) {
    const std::string line = OneLine(text, bound);
    EXPECT_TRUE(PrintableUtf8(line)) << bound;
    EXPECT_EQ(line.substr(0, line.find("…")).size(), bound / 2 * 2) << bound;
  }
}

TEST(OneLine, InputErrorsAreOneBoundedLine) {
  const InputError error(std::string(5000, '\n'), std::string(5000, '\x01'), std::string(5000, 'v'), "bad");
  const std::string message = error.what();
  EXPECT_EQ(message.find('\n'), std::string::npos);
  EXPECT_LT(message.size(), 2048u);
  EXPECT_TRUE(PrintableUtf8(message));
}

}  // namespace
}  // namespace wsd
