// Same config and seed, same rows bit for bit whatever the thread count: a moments experiment over
// every moment back end and a density experiment over every density method (with its Monte Carlo
// reference and grid metrics), run by the real binary with WSD_THREADS = 1 and 2; rows.csv must
// agree in every column but the timings (*time_s).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "cli_harness.h"
#include "wsd/harness/records.h"

namespace wsd::cli_test {
namespace {

class ThreadCountCliTest : public CliFixture {
 protected:
  ThreadCountCliTest() : CliFixture("wsd_threads_") {}

  // rows.csv of `wsd run config` under WSD_THREADS = threads, timing fields blanked.
  std::vector<std::vector<std::string>> Rows(const std::string& config, int threads) {
    const std::string out = (dir_ / ("out" + std::to_string(threads))).string();
    setenv("WSD_THREADS", std::to_string(threads).c_str(), 1);
    const Outcome outcome = RunWsd("run " + config + " --out " + out);
    unsetenv("WSD_THREADS");
    EXPECT_EQ(outcome.exit_code, 0) << outcome.output;
    std::ifstream in(out + "/rows.csv");
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(in, line);) rows.push_back(ParseCsvLine(line));
    for (size_t row = 1; row < rows.size(); ++row)
      for (size_t column = 0; column < rows[0].size() && column < rows[row].size(); ++column) {
        const std::string& name = rows[0][column];
        if (name.size() >= 6 && name.compare(name.size() - 6, 6, "time_s") == 0) rows[row][column] = "T";
      }
    return rows;
  }

  void ExpectSameRows(const std::string& config, size_t runs) {
    const std::vector<std::vector<std::string>> one = Rows(config, 1), two = Rows(config, 2);
    ASSERT_EQ(one.size(), runs + 1);
    for (size_t row = 1; row < one.size(); ++row) {
      const std::vector<std::string>& fields = one[row];
      EXPECT_EQ(fields[fields.size() - 2], "ok") << CsvLine(fields);
    }
    EXPECT_EQ(one, two);
  }
};

TEST_F(ThreadCountCliTest, MomentRowsDoNotDependOnTheThreadCount) {
  ExpectSameRows(Write("moments.yaml",
                       "kind: moments\nname: threads\nrobots: [ur10e, planar-3]\norders: [3]\nseed: 5\n"
                       "backends: [exact, gauss-legendre:4, cut:4, cut-joint:4, {name: monte-carlo, samples: 150000},"
                       " {name: convolution, cells: 16}]\n"),
                 12);
}

TEST_F(ThreadCountCliTest, DensityRowsDoNotDependOnTheThreadCount) {
  ExpectSameRows(
      Write("density.yaml",
            "kind: density\nname: threads\nrobots: [ur10e, planar-3]\nreference_samples: 140000\n"
            "reference_seed: 9\ngrid_cells: 8\nseed: 1\n"
            "methods: [{name: agm-hom, order: 4, depth: 1, fitter: ceres}, gaussian, {name: batch, batches: 2},\n"
            "  {name: em, components: 4, samples: 140000}, {name: histogram, cells: 8, samples: 140000}]\n"),
      10);
}

}  // namespace
// A bad WSD_THREADS is refused by every command before it starts, even one that runs no parallel
// loop (the exact moments of a planar arm): one line naming the variable and its value, exit 2.
TEST_F(ThreadCountCliTest, ABadThreadCountIsOneLineBeforeAnyCommandRuns) {
  const std::string config = Write("m.yaml", "kind: moments\nrobot: planar-3\norder: 2\nbackends: [{name: exact}]\n");
  for (const std::string value : {"abc", "0", "-2", "4x", "99999999999"}) {
    for (const std::string& command :
         std::vector<std::string>{"moments --robot planar-3 --order 2", "run " + config + " --list"}) {
      const Outcome outcome =
          RunShell("WSD_THREADS='" + value + "' " + std::string(WSD_BINARY) + " " + command + " 2>&1");
      ExpectOneLineError(outcome, {"WSD_THREADS", value});
    }
  }
}

}  // namespace wsd::cli_test
