// The files of a `plan` results folder (plan_experiment.h): summary.json, density_plane.csv and
// each run's path_, tree_, costs_ and trajectory_<run>.csv; the path CSV fields dexterity-paths shares.
#pragma once

#include <string>
#include <vector>

#include "wsd/harness/plan_experiment.h"
#include "wsd/planning/plan.h"

namespace wsd {

// A number of rows.csv: shortest round-trip text, empty when not finite.
std::string Value(double value);
// A path sample as CSV fields: x, y, z, then its joints (no line break).
std::string SampleCsv(const MotionSample& sample);
// The joint columns of a header: ",<prefix>1" … ",<prefix>dof".
std::string JointHeader(const std::string& prefix, int dof);

// The density plane (density_plane.csv) at `path`: x, y and p̃ on a 2 cm grid of the task plane.
void WriteDensityPlane(const PlanExperiment& experiment, const std::string& path);
// The static description of summary.json (no timings, so every shard writes the same file).
std::string SummaryJson(const PlanExperiment& experiment);
// path_, tree_ and costs_<stem>.csv of one run.
void WritePathArtifacts(const PlanExperiment& experiment, const PlanResult& result, const std::string& stem,
                        const std::string& out_dir);
// The virtual-leader simulation of a reached path: writes trajectory_<stem>.csv and returns the
// finished, duration and maximum tracking error values (empty when there is no trajectory).
std::vector<std::string> SimulatePath(const PlanExperiment& experiment, const PlanResult& result,
                                      const std::string& stem, const std::string& out_dir);

}  // namespace wsd
