#include "wsd/harness/sweep.h"

#include <algorithm>

#include "wsd/core/errors.h"
#include "wsd/harness/experiment.h"

namespace wsd {
namespace {

std::vector<ConfigNode> AxisValues(const ConfigNode& list, const std::string& key) {
  if (!list.IsSequence() || list.size() == 0)
    throw InputError(list.source(), key, list.Text(), "a sweep axis must be a non-empty list of values");
  std::vector<ConfigNode> values;
  for (size_t i = 0; i < list.size(); ++i) values.push_back(list[i]);
  return values;
}

}  // namespace

Sweep::Sweep(const ConfigNode& config) : base_(config.Without("sweep")) {
  const ConfigNode sweep = config["sweep"];
  if (sweep.IsNull()) return;
  if (!sweep.IsMap() || sweep.Keys().empty()) sweep.Fail("sweep must be a map of key paths to lists of values");
  auto add_path = [&](const std::string& path, const ConfigNode& list, Axis* axis) {
    const std::string key = "sweep." + path;
    if (path == "sweep" || path == "kind") throw InputError(config.source(), key, "", "this key cannot be swept");
    if (std::find(paths_.begin(), paths_.end(), path) != paths_.end())
      throw InputError(config.source(), key, "", "the key path is swept twice");
    std::vector<ConfigNode> values = AxisValues(list, key);
    base_.Replaced(path, values.front(), key);  // throws for an unknown key path
    if (axis->path_indices.empty()) axis->length = values.size();
    if (values.size() != axis->length)
      throw InputError(config.source(), key, list.Text(),
                       "the lists of a zip group must have one length (" + std::to_string(axis->length) + ")");
    axis->path_indices.push_back(paths_.size());
    axis->values.push_back(std::move(values));
    paths_.push_back(path);
  };
  for (const std::string& key : sweep.Keys()) {
    if (key != "zip") {
      Axis axis;
      add_path(key, sweep[key], &axis);
      axes_.push_back(std::move(axis));
      continue;
    }
    const ConfigNode zip = sweep["zip"];
    std::vector<ConfigNode> groups;
    if (zip.IsMap())
      groups.push_back(zip);
    else if (zip.IsSequence() && zip.size() > 0)
      groups = AxisValues(zip, "sweep.zip");
    else
      zip.Fail("zip must be a map of key paths to lists (or a list of such maps)");
    for (const ConfigNode& group : groups) {
      if (!group.IsMap() || group.Keys().empty()) group.Fail("a zip group must be a map of key paths to lists");
      Axis axis;
      for (const std::string& path : group.Keys()) add_path(path, group[path], &axis);
      axes_.push_back(std::move(axis));
    }
  }
  for (const Axis& axis : axes_) points_ = RunCountProduct(points_, static_cast<long long>(axis.length));
}

std::vector<size_t> Sweep::Digits(long long point) const {
  std::vector<size_t> digits(axes_.size());
  for (size_t a = axes_.size(); a-- > 0;) {
    const long long length = static_cast<long long>(axes_[a].length);
    digits[a] = static_cast<size_t>(point % length);
    point /= length;
  }
  return digits;
}

ConfigNode Sweep::PointConfig(long long point) const {
  ConfigNode config = base_;
  const std::vector<size_t> digits = Digits(point);
  for (size_t a = 0; a < axes_.size(); ++a)
    for (size_t p = 0; p < axes_[a].path_indices.size(); ++p)
      config = config.Replaced(paths_[axes_[a].path_indices[p]], axes_[a].values[p][digits[a]],
                               "sweep." + paths_[axes_[a].path_indices[p]]);
  return config;
}

std::vector<std::string> Sweep::PointValues(long long point) const {
  std::vector<std::string> values(paths_.size());
  const std::vector<size_t> digits = Digits(point);
  for (size_t a = 0; a < axes_.size(); ++a)
    for (size_t p = 0; p < axes_[a].path_indices.size(); ++p)
      values[axes_[a].path_indices[p]] = axes_[a].values[p][digits[a]].Text();
  return values;
}

}  // namespace wsd
