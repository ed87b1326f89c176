// ConfigNode (core/config_node.h), the one number parser (core/parse.h) and one-line messages
// (core/errors.h): values are checked against the YAML 1.2 core schema and the C++ value ranges,
// written out by hand here.
#include "wsd/core/config_node.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "wsd/core/errors.h"
#include "wsd/core/parse.h"

namespace wsd {
namespace {

// The problem text of the InputError `action` throws (a failure when it throws none).
template <typename Action>
std::string ProblemOf(Action action) {
  try {
    action();
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()).find('\n'), std::string::npos) << error.what();
    return error.problem();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST(ParseInteger, AcceptsDecimalAndExactExponentForms) {
  EXPECT_EQ(*ParseInteger("42").value, 42);
  EXPECT_EQ(*ParseInteger("+1").value, 1);
  EXPECT_EQ(*ParseInteger("-7").value, -7);
  EXPECT_EQ(*ParseInteger("02").value, 2);
  EXPECT_EQ(*ParseInteger("1e6").value, 1000000);
  EXPECT_EQ(*ParseInteger("1000.0").value, 1000);
  EXPECT_EQ(*ParseInteger("1.").value, 1);
  EXPECT_EQ(*ParseInteger("9223372036854775807").value, 9223372036854775807LL);
  EXPECT_EQ(*ParseInteger("-9223372036854775808").value, -9223372036854775807LL - 1);
}

TEST(ParseInteger, RejectsOverflowJunkHexAndFractions) {
  for (const char* text : {"9223372036854775808", "99999999999999999999", "1e19", "9.3e18", "-1e19"})
    EXPECT_NE(ParseInteger(text).problem.find("out of range"), std::string::npos) << text;
  for (const char* text : {"", " 5", "5 ", "5x", "0x10", "1.5", "1e-3", "nan", "inf", "--5", "+-5", "1e"})
    EXPECT_FALSE(ParseInteger(text).value) << text;
  EXPECT_NE(ParseInteger("0x10").problem.find("hexadecimal"), std::string::npos);
}

TEST(ParseNumber, AcceptsYamlFloatsAndRejectsTheRest) {
  EXPECT_EQ(*ParseNumber(".5").value, 0.5);
  EXPECT_EQ(*ParseNumber("+1.25").value, 1.25);
  EXPECT_EQ(*ParseNumber("-2e-3").value, -0.002);
  EXPECT_EQ(*ParseNumber("1.").value, 1.0);
  for (const char* text : {"", " 1", "1 ", "0x1p3", "inf", "-inf", "nan", ".inf", "1e400", "1,5", "e5"})
    EXPECT_FALSE(ParseNumber(text).value) << text;
}

TEST(ConfigNode, ScalarsBecomeJsonValuesOnce) {
  const ConfigNode config = ConfigNode::Parse(
      "beta: .5\nplus: +1\ndot: 1.\nzero: 02\nhex: 0x10\nquoted: \"12\"\nflag: true\nnothing: ~\n"
      "\"key \\\"q\\\"\": \"x\\ty\"\nname: wsd–ü\nbig: 1e6\n",
      "c.yaml");
  const nlohmann::json json = config.ToJson();
  EXPECT_EQ(json["beta"], 0.5);
  EXPECT_TRUE(json["beta"].is_number_float());
  EXPECT_EQ(json["plus"], 1);
  EXPECT_TRUE(json["plus"].is_number_integer());
  EXPECT_EQ(json["dot"], 1.0);
  EXPECT_EQ(json["zero"], 2);
  EXPECT_EQ(json["hex"], "0x10");  // text: the parser takes decimal only
  EXPECT_EQ(json["quoted"], "12");
  EXPECT_EQ(json["flag"], true);
  EXPECT_TRUE(json["nothing"].is_null());
  EXPECT_EQ(json["key \"q\""], "x\ty");
  EXPECT_EQ(json["name"], "wsd–ü");
  EXPECT_EQ(json["big"], 1e6);
  EXPECT_EQ(nlohmann::json::parse(json.dump()), json);  // written and read back as JSON
  EXPECT_EQ(config["beta"].AsDouble(), 0.5);
  EXPECT_EQ(config["big"].AsInt(), 1000000);
  EXPECT_NE(ProblemOf([&] { config["hex"].AsInt(); }).find("hexadecimal"), std::string::npos);
}

TEST(ConfigNode, AnAliasBombIsRefusedQuickly) {
  // Nine levels of ten aliases each stand for 10⁹ strings in 412 bytes.
  std::string text = "a: &a [\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\"]\n";
  char previous = 'a';
  for (char level = 'b'; level <= 'i'; ++level, ++previous) {
    text += std::string(1, level) + ": &" + level + " [";
    for (int i = 0; i < 10; ++i) text += std::string(i ? "," : "") + "*" + previous;
    text += "]\n";
  }
  text += "description: *i\n";
  EXPECT_NE(ProblemOf([&] { ConfigNode::Parse(text, "bomb.yaml"); }).find("expands to more than"), std::string::npos);
  // A few aliases within the bound are fine and expand to their values.
  const ConfigNode fine = ConfigNode::Parse("a: &x [1, 2]\nb: *x\n", "ok.yaml");
  EXPECT_EQ(fine.ToJson()["b"], nlohmann::json({1, 2}));
}

TEST(ConfigNode, DeepNestingIsNamedAsSuch) {
  const std::string deep = std::string(5000, '[') + std::string(5000, ']');
  EXPECT_NE(ProblemOf([&] { ConfigNode::Parse(deep, "deep.yaml"); }).find("nested too deeply"), std::string::npos);
  const std::string shallow = std::string(50, '[') + std::string(50, ']');
  EXPECT_TRUE(ConfigNode::Parse(shallow, "shallow.yaml").IsSequence());
}

TEST(ConfigNode, ATopLevelCommaIsASyntaxErrorNotAnEndlessStreamOfDocuments) {
  // yaml-cpp's LoadAll never returns on these (fuzz/regressions/robot_file/).
  EXPECT_NE(ProblemOf([] { ConfigNode::Parse(",", "comma.yaml"); }).find("','"), std::string::npos);
  EXPECT_NE(ProblemOf([] { ConfigNode::Parse(", \n", "comma.yaml"); }).find("','"), std::string::npos);
  EXPECT_TRUE(ConfigNode::Parse("", "empty.yaml").IsNull());
}

TEST(ConfigNode, DuplicateKeysAndSecondDocumentsAreErrors) {
  EXPECT_NE(ProblemOf([] { ConfigNode::Parse("seed: 1\nseed: 2\n", "d.yaml"); }).find("duplicate key 'seed'"),
            std::string::npos);
  EXPECT_NE(ProblemOf([] { ConfigNode::Parse("a: {b: 1, b: 1}\n", "d.yaml"); }).find("duplicate"), std::string::npos);
  EXPECT_NE(ProblemOf([] { ConfigNode::Parse("kind: moments\n---\nkind: plan\n", "d.yaml"); }).find("second YAML"),
            std::string::npos);
  EXPECT_NO_THROW(ConfigNode::Parse("---\nkind: moments\n", "d.yaml"));
}

TEST(ConfigNode, ListsMustBeListsAndNotEmpty) {
  const ConfigNode config = ConfigNode::Parse("orders: 4\nsamples: []\nrobots: [ur10e]\n", "l.yaml");
  EXPECT_NE(ProblemOf([&] { config["orders"].size(); }).find("expected a list"), std::string::npos);
  EXPECT_NE(ProblemOf([&] { config["orders"].Items(); }).find("expected a list"), std::string::npos);
  EXPECT_NE(ProblemOf([&] { config["samples"].Items(); }).find("empty list"), std::string::npos);
  EXPECT_NE(ProblemOf([&] { config["missing"].Items(); }).find("missing"), std::string::npos);
  ASSERT_EQ(config["robots"].Items().size(), 1u);
  EXPECT_EQ(config["robots"].Items()[0].AsString(), "ur10e");
}

TEST(ConfigNode, IntegersAreRangeCheckedNotClamped) {
  const ConfigNode config = ConfigNode::Parse("a: 9223372036854775808\nb: -1\nc: 5x\nd: 3000000000\n", "i.yaml");
  EXPECT_NE(ProblemOf([&] { config["a"].AsInt(); }).find("out of range"), std::string::npos);
  EXPECT_EQ(config["b"].AsInt(), -1);
  EXPECT_THROW(config["c"].AsInt(), InputError);
  EXPECT_THROW(config["d"].AsInt32(), InputError);
}

TEST(InputError, MessagesAreOneLineOfBoundedLength) {
  const InputError error("f.yaml", "a\nb", std::string(5000, 'v') + "\n", "bad\tvalue\x01");
  const std::string what = error.what();
  EXPECT_EQ(what.find('\n'), std::string::npos);
  EXPECT_EQ(what.find('\t'), std::string::npos);
  EXPECT_NE(what.find("a\\nb"), std::string::npos);
  EXPECT_NE(what.find("bad\\tvalue\\x01"), std::string::npos);
  // A value from a file is a short token; from the command line it is shown up to kMaxMessageField.
  EXPECT_NE(what.find("(" + std::to_string(5001 - kMaxFileValueShown) + " more bytes)"), std::string::npos) << what;
  EXPECT_LT(what.size(), 2 * kMaxMessageField + 100);
  const std::string flag = InputError("command line", "--out", std::string(5000, 'v'), "bad").what();
  EXPECT_NE(flag.find("(4800 more bytes)"), std::string::npos) << flag;
  // A cut never splits a UTF-8 character: 199 ASCII bytes then a two-byte 'ü'.
  const std::string cut = OneLine(std::string(199, 'x') + "\xC3\xBC" + "tail", kMaxMessageField);
  EXPECT_EQ(cut.substr(0, 200), std::string(199, 'x') + "\xE2");  // then the ellipsis, not half a 'ü'
}

}  // namespace
}  // namespace wsd
