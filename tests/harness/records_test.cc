// The CSV format of records.h: quoting against hand-written records, ParseCsvLine(CsvLine(x)) = x,
// and FormatNumber against strtod and printf — every double reads back as the same bits (subnormals,
// the extremes, signed zero, random bit patterns), and one digit fewer would not.
#include "wsd/harness/records.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "wsd/core/rng.h"

namespace wsd {
namespace {

std::uint64_t Bits(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

double FromBits(std::uint64_t bits) {
  double value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

TEST(RecordsTest, FieldsAreQuotedOnlyWhenNeeded) {
  EXPECT_EQ(CsvField("plain text"), "plain text");
  EXPECT_EQ(CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(CsvField("two\nlines\tand\rtabs"), "two lines and tabs");
  EXPECT_EQ(CsvField(""), "");
  EXPECT_EQ(CsvLine({"a", "b,c", "", "d\"e"}), "a,\"b,c\",,\"d\"\"e\"\n");
}

TEST(RecordsTest, ParseCsvLineUndoesCsvLine) {
  const std::vector<std::vector<std::string>> records = {
      {"a"}, {""}, {"", ""}, {"a", "b,c", "", "d\"e"}, {"\"", ",", "\"\"", ",\","}, {"x y", "1.5", "-2e-300"}};
  for (const std::vector<std::string>& fields : records) {
    std::string line = CsvLine(fields);
    ASSERT_EQ(line.back(), '\n');
    line.pop_back();
    EXPECT_EQ(line.find('\n'), std::string::npos);
    EXPECT_EQ(ParseCsvLine(line), fields) << line;
  }
  EXPECT_EQ(ParseCsvLine("1,\"two, three\",4"), (std::vector<std::string>{"1", "two, three", "4"}));
  // Control characters are written as spaces, so they come back as spaces.
  EXPECT_EQ(ParseCsvLine(CsvLine({"a\nb"}).substr(0, 3)), (std::vector<std::string>{"a b"}));
}

// strtod(FormatNumber(x)) has the bits of x; a text with a point or an exponent has at most 17
// significant digits, and one fewer would not read back.
void ExpectRoundTrip(double value) {
  const std::string text = FormatNumber(value);
  char* end = nullptr;
  const double back = std::strtod(text.c_str(), &end);
  EXPECT_EQ(*end, '\0') << text;
  EXPECT_EQ(Bits(back), Bits(value)) << text;
  // to_chars picks the form with the fewest characters: a large integer-valued double may be written
  // in full ("179925093977142944"), never longer than its scientific form.
  char scientific[32];
  std::snprintf(scientific, sizeof scientific, "%.16e", value);
  EXPECT_LE(text.size(), std::string(scientific).size()) << text;
  if (text.find_first_of(".e") == std::string::npos) return;
  std::string mantissa;  // the significant digits: no sign, point, exponent, leading or trailing zeros
  for (char c : text.substr(0, text.find('e')))
    if (c >= '0' && c <= '9') mantissa += c;
  mantissa.erase(0, mantissa.find_first_not_of('0'));
  mantissa.erase(mantissa.find_last_not_of('0') + 1);
  const int digits = static_cast<int>(mantissa.size());
  EXPECT_LE(digits, 17) << text;
  // Shortest: one significant digit fewer (printf's correctly rounded %.*g) reads back differently.
  if (digits > 1) {
    char shorter[400];
    std::snprintf(shorter, sizeof shorter, "%.*g", digits - 1, value);
    EXPECT_NE(Bits(std::strtod(shorter, nullptr)), Bits(value)) << text << " vs " << shorter;
  }
}

TEST(RecordsTest, FormatNumberRoundTripsEveryDouble) {
  using Limits = std::numeric_limits<double>;
  for (double value : {0.0,
                       -0.0,
                       1.0,
                       -1.0,
                       0.1,
                       1.0 / 3.0,
                       2.0 / 3.0,
                       M_PI,
                       1e23,
                       9007199254740993.0,
                       5e-324,
                       -5e-324,
                       2.2250738585072009e-308,
                       Limits::min(),
                       Limits::denorm_min(),
                       Limits::max(),
                       -Limits::max(),
                       Limits::epsilon(),
                       1.7976931348623155e308,
                       123456789012345678.0}) {
    ExpectRoundTrip(value);
  }
  EXPECT_EQ(std::strtod(FormatNumber(-0.0).c_str(), nullptr), 0.0);
  EXPECT_TRUE(std::signbit(std::strtod(FormatNumber(-0.0).c_str(), nullptr)));
  // Random bit patterns over the whole range (NaNs and infinities skipped), and random subnormals.
  Xoshiro256 random(17);
  for (int trial = 0; trial < 20000; ++trial) {
    const std::uint64_t bits = random();
    const double value = FromBits(trial % 4 == 0 ? bits & 0x800FFFFFFFFFFFFFULL : bits);
    if (std::isfinite(value)) ExpectRoundTrip(value);
  }
}

TEST(RecordsTest, FormatNumberIsTheShortestDecimal) {
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(1.5), "1.5");
  EXPECT_EQ(FormatNumber(100.0), "100");
  EXPECT_EQ(FormatNumber(5e-324), "5e-324");
  EXPECT_EQ(FormatNumber(0.30000000000000004), "0.30000000000000004");  // 0.1 + 0.2
  EXPECT_EQ(FormatNumber(1.0 / 3.0), "0.3333333333333333");
}

}  // namespace
}  // namespace wsd
