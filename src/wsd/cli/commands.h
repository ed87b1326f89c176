// The `wsd` subcommands. Each takes the arguments after its name and returns the exit code:
// 0 success, 1 a run failed, 2 bad usage or bad input (thrown as InputError, reported by main).
#pragma once

#include <string>
#include <vector>

namespace wsd {

using Args = std::vector<std::string>;

int MomentsCommand(const Args& args);  // wsd moments
int RunCommand(const Args& args);      // wsd run
int PlanCommand(const Args& args);     // wsd plan
int DensityCommand(const Args& args);  // wsd density
int MergeCommand(const Args& args);    // wsd merge
int ReachCommand(const Args& args);    // wsd reach

struct CommandEntry {
  const char* name;
  const char* summary;
  int (*run)(const Args& args);
};

// The table main dispatches on; a new subcommand adds one line to it (commands.cc).
const std::vector<CommandEntry>& Commands();

}  // namespace wsd
