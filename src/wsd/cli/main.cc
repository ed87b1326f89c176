// The `wsd` command: dispatches to a subcommand; bad usage or bad input is one line on stderr and
// exit code 2; an unexpected failure is exit code 1.
#include <cstdio>
#include <exception>
#include <string>

#include "wsd/cli/commands.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/core/parallel.h"
#include "wsd/core/resource_limits.h"

namespace {

void PrintUsage(std::FILE* out) {
  std::fputs(
      "usage: wsd <command> [options]   (wsd <command> --help for its options)\n\n"
      "Workspace density approximation and dexterity-aware planning for serial manipulators.\n\n"
      "commands:\n",
      out);
  for (const wsd::CommandEntry& command : wsd::Commands())
    std::fprintf(out, "  %-9s %s\n", command.name, command.summary);
  std::fputs(
      "\nevery command takes --max-memory SIZE (default 4G) and --max-work OPS (default 1e13): the limits\n"
      "a run's estimated memory and a command's estimated work must stay within (docs/limits.md)\n",
      out);
  std::fputs("\nexit codes: 0 success, 1 a run failed, 2 bad usage or bad input\n", out);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    PrintUsage(stderr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    PrintUsage(stdout);
    return 0;
  }
  try {
    wsd::WorkerCount();  // a bad WSD_THREADS is refused before any command starts, not at its first parallel loop
    for (const wsd::CommandEntry& command : wsd::Commands()) {
      if (name != command.name) continue;
      const int code = command.run(wsd::ParseLimitFlags(wsd::Args(argv + 2, argv + argc)));
      wsd::CheckStdout();  // a failed write to stdout (a full disk, a closed pipe) is exit 1
      return code;
    }
    throw wsd::InputError("command line", "command", name, "unknown command (see wsd --help)");
  } catch (const wsd::InputError& error) {
    std::fprintf(stderr, "wsd: error: %s\n", error.what());
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "wsd: failed: %s\n", wsd::OneLine(error.what(), 4 * wsd::kMaxMessageField).c_str());
    return 1;
  }
}
