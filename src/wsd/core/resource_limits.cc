#include "wsd/core/resource_limits.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"

namespace wsd {
namespace {

ResourceLimits& Limits() {
  static ResourceLimits limits;
  return limits;
}

std::string Significant(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

// "16G", "512M", "2.5e9", "4GiB": a positive finite size in bytes (K/M/G/T are powers of 1024).
double ParseSize(const std::string& flag, const std::string& text, const std::string& source = "command line") {
  char* end = nullptr;
  const double number = text.empty() ? NAN : std::strtod(text.c_str(), &end);
  double scale = 1.0;
  const std::string suffix = end ? std::string(end) : "";
  if (suffix == "K" || suffix == "KiB")
    scale = 1024.0;
  else if (suffix == "M" || suffix == "MiB")
    scale = 1024.0 * 1024;
  else if (suffix == "G" || suffix == "GiB")
    scale = 1024.0 * 1024 * 1024;
  else if (suffix == "T" || suffix == "TiB")
    scale = 1024.0 * 1024 * 1024 * 1024;
  else if (!suffix.empty())
    scale = NAN;
  const double bytes = number * scale;
  if (!(std::isfinite(bytes) && bytes >= 1.0 && text.find_first_of(" \t") == std::string::npos))
    throw InputError(source, flag, text, "expected a positive size in bytes, e.g. 512M, 16G or 2.5e9");
  return bytes;
}

double ParseOperations(const std::string& flag, const std::string& text, const std::string& source = "command line") {
  char* end = nullptr;
  const double value = text.empty() ? NAN : std::strtod(text.c_str(), &end);
  if (!(std::isfinite(value) && value >= 1.0 && *end == '\0' && text.find_first_of(" \t") == std::string::npos))
    throw InputError(source, flag, text, "expected a positive operation count, e.g. 1e15");
  return value;
}

}  // namespace

const ResourceLimits& CurrentLimits() { return Limits(); }
void SetLimits(const ResourceLimits& limits) { Limits() = limits; }

std::vector<std::string> ParseLimitFlags(const std::vector<std::string>& args) {
  std::vector<std::string> rest;
  ResourceLimits limits = CurrentLimits();
  bool memory_seen = false, work_seen = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const std::string name = arg.substr(0, arg.find('='));
    if (name != "--max-memory" && name != "--max-work") {
      rest.push_back(arg);
      continue;
    }
    std::string value;
    if (name.size() < arg.size())
      value = arg.substr(name.size() + 1);
    else if (i + 1 < args.size())
      value = args[++i];
    else
      throw InputError("command line", name, "", "needs a value");
    bool& seen = name == "--max-memory" ? memory_seen : work_seen;
    if (seen) throw InputError("command line", name, value, "given twice");
    seen = true;
    if (name == "--max-memory") {
      limits.memory_bytes = ParseSize(name, value);
      limits.memory_from_command_line = true;
    } else {
      limits.work_operations = ParseOperations(name, value);
      limits.work_from_command_line = true;
    }
  }
  SetLimits(limits);
  return rest;
}

void ApplyConfigLimits(const ConfigNode& node) {
  if (node.IsNull()) return;
  node.RequireOnlyKeys({"memory", "work"});
  ResourceLimits limits = CurrentLimits();
  if (node.Has("memory") && !limits.memory_from_command_line)
    limits.memory_bytes = ParseSize(node["memory"].path(), node["memory"].AsString(), node.source());
  if (node.Has("work") && !limits.work_from_command_line)
    limits.work_operations = ParseOperations(node["work"].path(), node["work"].AsString(), node.source());
  SetLimits(limits);
}

std::string FormatBytes(double bytes) {
  if (bytes >= 1e12) return Significant(bytes / 1e12) + " TB";
  if (bytes >= 1e9) return Significant(bytes / 1e9) + " GB";
  if (bytes >= 1e6) return Significant(bytes / 1e6) + " MB";
  if (bytes >= 1e3) return Significant(bytes / 1e3) + " kB";
  return Significant(bytes) + " B";
}

void CheckResources(const ResourceEstimate& estimate, const std::string& source, const std::string& key,
                    const std::string& value, const std::string& what) {
  const ResourceLimits& limits = CurrentLimits();
  // NaN or infinite estimates (an overflowing product of inputs) are over every limit.
  if (!(estimate.bytes <= limits.memory_bytes)) {
    throw InputError(source, key, value,
                     "needs about " + FormatBytes(estimate.bytes) + " of memory (" + what + "), over the limit of " +
                         FormatBytes(limits.memory_bytes) + " (raise it with --max-memory or limits.memory)");
  }
  if (!(estimate.operations <= limits.work_operations)) {
    throw InputError(source, key, value,
                     "needs about " + Significant(estimate.operations) + " operations (" + what +
                         "), over the limit of " + Significant(limits.work_operations) +
                         " (raise it with --max-work or limits.work)");
  }
}

}  // namespace wsd
