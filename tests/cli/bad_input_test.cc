// The `wsd` binary on bad input: exit code 2, one line on stderr naming the file or flag, the key
// and the value, and no output file left behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "cli_harness.h"

namespace {

using wsd::cli_test::CliFixture;
using wsd::cli_test::Outcome;
using wsd::cli_test::RunWsd;

class CliTest : public CliFixture {
 protected:
  CliTest() : CliFixture("wsd_cli_") {}
};

const char* kGoodRobot = "name: arm\nconvention: planar\njoints:\n  - {length: 0.5, limits: [-90, 90]}\n";

TEST_F(CliTest, MissingRobotFile) {
  ExpectBadInput("moments --robot /nonexistent/arm.yaml --order 2", {"--robot", "/nonexistent/arm.yaml"});
}

TEST_F(CliTest, YamlSyntaxError) {
  const std::string path = Write("broken.yaml", "name: arm\njoints: [\n  - {length: 1\n");
  ExpectBadInput("moments --robot " + path + " --order 2", {path, "YAML syntax error"});
}

TEST_F(CliTest, UnknownConvention) {
  const std::string path = Write("arm.yaml", "name: arm\nconvention: spherical\njoints:\n  - {length: 1}\n");
  ExpectBadInput("moments --robot " + path + " --order 2", {path, "convention", "spherical", "dh, planar"});
}

TEST_F(CliTest, InvertedJointLimits) {
  const std::string path = Write("arm.yaml", "name: arm\nconvention: dh\njoints:\n  - {d: 0.1, limits: [90, -90]}\n");
  ExpectBadInput("moments --robot " + path + " --order 2", {path, "joints[0].limits", "90, -90", "lower limit"});
}

TEST_F(CliTest, OrderOutOfRange) {
  ExpectBadInput("moments --robot ur10e --order 0", {"--order", "= 0", "between 1 and 12"});
  ExpectBadInput("moments --robot ur10e --order -3", {"--order", "-3"});
  ExpectBadInput("moments --robot ur10e --order 13", {"--order", "13", "supported maximum"});
  ExpectBadInput("moments --robot ur10e --order two", {"--order", "two", "integer"});
}

TEST_F(CliTest, UnknownBackendListsValidNames) {
  ExpectBadInput("moments --robot ur10e --order 2 --backend magic", {"--backend", "magic", "exact", "monte-carlo"});
}

TEST_F(CliTest, ZeroSamples) {
  ExpectBadInput("moments --robot ur10e --order 2 --backend monte-carlo --samples 0", {"--samples", "0"});
}

TEST_F(CliTest, UnknownOptionAndCommand) {
  ExpectBadInput("moments --robot ur10e --order 2 --ordr 3", {"--ordr", "unknown option"});
  ExpectBadInput("momnets", {"momnets", "unknown command"});
}

TEST_F(CliTest, FailedWriteLeavesNoFile) {
  const std::string out = (dir_ / "missing_folder" / "m.csv").string();
  ExpectBadInput("moments --robot ur10e --order 2 --out " + out, {out});
  EXPECT_FALSE(std::filesystem::exists(dir_ / "missing_folder"));
}

TEST_F(CliTest, WritesMomentsCsv) {
  const std::string robot = Write("arm.yaml", kGoodRobot);
  const std::string out = (dir_ / "m.csv").string();
  const Outcome outcome = RunWsd("moments --robot " + robot + " --order 3 --out " + out);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  std::ifstream in(out);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "kx,ky,value,stderr");
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 10);  // C(3 + 2, 2)
  // The single link x = 0.5(−sin θ, cos θ), θ ~ U(±90°): E[y] = 0.5 · 2/π.
  const Outcome direct = RunWsd("moments --robot " + robot + " --order 1");
  EXPECT_NE(direct.output.find("0,1,0.3183098861837"), std::string::npos) << direct.output;
}

TEST_F(CliTest, HelpExitsZero) {
  for (const char* command : {"--help", "moments --help", "run --help"}) {
    const Outcome outcome = RunWsd(command);
    EXPECT_EQ(outcome.exit_code, 0) << command;
    EXPECT_NE(outcome.output.find("usage"), std::string::npos) << command;
  }
}

TEST_F(CliTest, RunWritesRowsAndMeta) {
  const std::string config = Write("experiment.yaml", R"(kind: moments
name: cli_test
robots: [planar-2, {robot: ur10e, label: ur10e-narrow, limits_deg: [-30, 30]}]
orders: [2, 3]
backends: [exact, {name: monte-carlo, samples: [1000, 2000]}]
)");
  const std::string out = (dir_ / "out").string();
  const Outcome outcome = RunWsd("run " + config + " --out " + out);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_TRUE(std::filesystem::exists(out + "/meta.json"));
  std::ifstream in(out + "/rows.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("run,run_key,experiment,robot,joints,order,backend", 0), 0u);
  int rows = 0;
  for (std::string line; std::getline(in, line);) {
    ++rows;
    EXPECT_NE(line.find(",ok,"), std::string::npos) << line;
  }
  EXPECT_EQ(rows, 2 * 2 * 3);
}

TEST_F(CliTest, RunRecordsUnsupportedChainsAndGoesOn) {
  // cut-joint:4 has no rule for 8 joints: that row is `unsupported`, the sweep goes on and succeeds.
  const std::string config = Write("experiment.yaml", R"(kind: moments
robots: [planar-8, planar-2]
orders: [2]
backends: [cut-joint:4, exact]
)");
  const std::string out = (dir_ / "out").string();
  const Outcome outcome = RunWsd("run " + config + " --out " + out);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  std::ifstream in(out + "/rows.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_NE(lines[1].find(",unsupported,"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("8 joints"), std::string::npos) << lines[1];
  for (int i = 2; i < 5; ++i) EXPECT_NE(lines[i].find(",ok,"), std::string::npos) << lines[i];
}

TEST_F(CliTest, RunFindsRobotFilesBesideTheConfig) {
  Write("arm.yaml", kGoodRobot);  // the test runs in another folder: only the config's folder has it
  const std::string config =
      Write("experiment.yaml", "kind: moments\nrobots: [arm.yaml]\norders: [1]\nbackends: [exact]\n");
  const std::string out = (dir_ / "out").string();
  const Outcome outcome = RunWsd("run " + config + " --out " + out);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  std::ifstream in(out + "/rows.csv");
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_NE(row.find(",arm,1,1,exact,"), std::string::npos) << row;
  ExpectBadInput("run " + Write("bad.yaml", "kind: moments\nrobots: [nothere.yaml]\norders: [1]\nbackends: [exact]\n"),
                 {"bad.yaml", "robots[0]", "nothere.yaml", "preset"});
}

TEST_F(CliTest, RunWithBadConfigLeavesNoFolder) {
  const std::string config =
      Write("experiment.yaml", "kind: moments\nrobots: [ur10e]\norders: [2]\nbackends: [exact, cut-magic]\n");
  const std::string out = (dir_ / "out").string();
  ExpectBadInput("run " + config + " --out " + out, {config, "backends[1]", "cut-magic", "exact"});
  EXPECT_FALSE(std::filesystem::exists(out));
  ExpectBadInput("run " + Write("k.yaml", "kind: nonsense\n"), {"kind", "nonsense", "moments"});
}

TEST_F(CliTest, NumbersAreReadByOneStrictParser) {
  ExpectBadInput("moments --robot planar-2 --order 2 --backend monte-carlo --samples 0x10",
                 {"--samples", "0x10", "hexadecimal"});
  ExpectBadInput("moments --robot planar-2 --order 2 --backend monte-carlo --samples ' 5'", {"--samples"});
  ExpectBadInput("moments --robot planar-2 --order 2 --backend monte-carlo --samples '5 '", {"--samples"});
  ExpectBadInput("moments --robot planar-2 --order 2 --backend monte-carlo --seed 99999999999999999999",
                 {"--seed", "out of range"});
  ExpectBadInput("moments --robot planar-2 --order 2 --backend monte-carlo --seed -1", {"--seed", "-1", "from 0"});
  ExpectBadInput("moments --robot planar-2 --order 2 --backend exact --samples 10",
                 {"--samples", "not an option of exact"});
}

TEST_F(CliTest, RepeatedFlagsAreErrors) {
  ExpectBadInput("moments --robot planar-2 --order 2 --order 3", {"--order", "given twice"});
  ExpectBadInput("moments --robot planar-2 --order 2 --backend monte-carlo --seed 1 --seed=2",
                 {"--seed", "given twice"});
}

TEST_F(CliTest, ValidYamlScalarsRunAndLandInMetaAsValues) {
  const std::string config =
      Write("experiment.yaml",
            "kind: moments\nname: scalars\ndescription: \"tab\\there, ü, \\\"quoted\\\"\"\n"
            "robots: [planar-2]\norders: [02, +3]\nbackends: [exact]\nseed: +1\nrepetitions: 1.\n");
  const std::string out = (dir_ / "out").string();
  const Outcome outcome = RunWsd("run " + config + " --out " + out);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  std::ifstream in(out + "/meta.json");
  const std::string meta((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(meta.find("\"seed\": 1"), std::string::npos) << meta;
  EXPECT_NE(meta.find("\"orders\": [\n      2,\n      3\n    ]"), std::string::npos) << meta;
  EXPECT_NE(meta.find("tab\\there, ü, \\\"quoted\\\""), std::string::npos) << meta;
}

TEST_F(CliTest, BadYamlStructureIsRefusedBeforeAnyFolder) {
  const std::string out = (dir_ / "out").string();
  std::string bomb = "a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (char level = 'b'; level <= 'i'; ++level) {
    bomb += std::string(1, level) + ": &" + level + " [";
    for (int i = 0; i < 10; ++i) bomb += std::string(i ? ", " : "") + "*" + static_cast<char>(level - 1);
    bomb += "]\n";
  }
  ExpectBadInput("run " + Write("bomb.yaml", "kind: moments\n" + bomb + "description: *i\n") + " --out " + out,
                 {"bomb.yaml", "expands to more than"});
  ExpectBadInput("run " + Write("dup.yaml", "kind: moments\nrobots: [ur10e]\nrobots: [planar-2]\n") + " --out " + out,
                 {"dup.yaml", "robots", "duplicate key"});
  ExpectBadInput("run " + Write("two.yaml", "kind: moments\n---\nkind: plan\n") + " --out " + out,
                 {"two.yaml", "second YAML document"});
  ExpectBadInput("run " +
                     Write("empty.yaml",
                           "kind: moments\nrobots: [ur10e]\norders: [2]\n"
                           "backends: [{name: monte-carlo, samples: []}]\n") +
                     " --out " + out,
                 {"empty.yaml", "backends[0].samples", "empty list"});
  ExpectBadInput("run " + Write("key.yaml", "kind: moments\n\"bad\\nkey\": 1\n") + " --out " + out,
                 {"key.yaml", "bad\\nkey"});
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
