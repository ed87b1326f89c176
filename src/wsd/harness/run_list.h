// The run list of an experiment (docs/formats.md, "Runs and sweeps"): every sweep point's config planned by
// its kind, concatenated in point order. Run i has a stable key — canonical JSON (keys sorted,
// compact) of its non-empty parameters and its sweep values:
//   {"run":{"backend":"exact","order":"2","robot":"planar-3",...},"sweep":{"orders":"[2]"}}
// The list holds one offset per sweep point and at most one point's plan at a time, never the
// runs themselves, so a list of 10^6 runs costs kilobytes.
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "wsd/core/config_node.h"
#include "wsd/harness/experiment.h"
#include "wsd/harness/sweep.h"

namespace wsd {

class RunList {
 public:
  RunList(const ConfigNode& config, const ExperimentKind& kind, ExperimentContext context);

  // Plans every sweep point (validating every run of the list; a bad value is an InputError naming
  // its sweep point) and fixes the columns: the union of every point's columns.
  void PlanAll();
  long long size() const { return offsets_.back(); }  // after PlanAll
  // After PlanAll, once the run count is known to be within its limit: an InputError naming the
  // first two runs with one key (the key is a run's identity: resume, merge and the gates match by it).
  void RequireDistinctKeys();
  const Sweep& sweep() const { return sweep_; }

  // The rows.csv header: run, run_key, sweep.<path>…, parameters, results, status, error.
  std::vector<std::string> Header() const;
  // The key of run i (after PlanAll).
  std::string Key(long long index);
  // The artifacts of run i (RunPlan::Artifacts), after PlanAll.
  std::vector<std::string> Artifacts(long long index);
  // The estimated operations of run i (RunPlan::WorkEstimate), for the progress ETA.
  RunWork WorkEstimate(long long index);
  // Does run i and returns its rows.csv record (one line); `status` receives its status.
  std::string RunRecord(long long index, const ExperimentContext& context, std::string* status);

  // Without PlanAll: writes "index<TAB>key" for every run with index % shard_count == shard_index,
  // planning one point at a time, and returns the number of runs in the whole list.
  long long List(int shard_index, int shard_count, std::FILE* out);

  const ExperimentContext& context() const { return context_; }
  void set_out_dir(const std::string& out_dir) { context_.out_dir = out_dir; }

 private:
  struct Point {
    long long index = -1;
    std::unique_ptr<RunPlan> plan;
    std::vector<std::string> sweep_values;
    std::string sweep_key;                // ,"sweep":{...} or empty
    std::vector<size_t> parameter_order;  // parameter columns sorted by name, for the key
    std::vector<std::string> parameter_names;
    std::vector<size_t> parameter_slots, result_slots;  // into the row, after PlanAll
  };
  Point& Load(long long point);
  long long PointOf(long long index) const;
  std::string KeyOf(const Point& point, const std::vector<std::string>& parameters) const;

  ExperimentKind kind_;
  ExperimentContext context_;
  Sweep sweep_;
  std::vector<long long> offsets_{0};  // run index of each point's first run; back() = size
  std::vector<std::string> parameter_columns_, result_columns_;
  Point current_;
};

}  // namespace wsd
