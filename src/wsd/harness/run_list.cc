#include "wsd/harness/run_list.h"

#include <algorithm>
#include <exception>
#include <numeric>
#include <unordered_map>

#include "wsd/core/errors.h"
#include "wsd/core/interrupt.h"
#include "wsd/harness/records.h"

namespace wsd {
namespace {

void AppendJsonString(const std::string& text, std::string* out) {
  *out += '"';
  const bool plain = std::all_of(text.begin(), text.end(),
                                 [](char c) { return c != '"' && c != '\\' && static_cast<unsigned char>(c) >= 0x20; });
  if (plain) {
    *out += text;
    *out += '"';
    return;
  }
  for (char c : text) {
    if (c == '"' || c == '\\') {
      *out += '\\';
      *out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned char>(c));
      *out += escape;
    } else {
      *out += c;
    }
  }
  *out += '"';
}

// Adds `columns` to `all` keeping their order: a new column goes right after its predecessor in
// `columns` (so err_1, err_2 then err_1 … err_4 give err_1 … err_4).
void MergeColumns(const std::vector<std::string>& columns, std::vector<std::string>* all) {
  size_t insert_at = 0;
  for (const std::string& column : columns) {
    auto found = std::find(all->begin(), all->end(), column);
    if (found == all->end()) found = all->insert(all->begin() + static_cast<long>(insert_at), column);
    insert_at = static_cast<size_t>(found - all->begin()) + 1;
  }
}

std::vector<size_t> SlotsOf(const std::vector<std::string>& columns, const std::vector<std::string>& all,
                            size_t first) {
  std::vector<size_t> slots;
  for (const std::string& column : columns)
    slots.push_back(first + static_cast<size_t>(std::find(all.begin(), all.end(), column) - all.begin()));
  return slots;
}

}  // namespace

RunList::RunList(const ConfigNode& config, const ExperimentKind& kind, ExperimentContext context)
    : kind_(kind), context_(std::move(context)), sweep_(config) {}

RunList::Point& RunList::Load(long long point) {
  if (current_.index == point) return current_;
  Point loaded;
  loaded.index = point;
  const ConfigNode config = sweep_.PointConfig(point);
  loaded.sweep_values = sweep_.PointValues(point);
  try {
    ExperimentContext point_context = context_;
    point_context.sweep_points = sweep_.points();
    point_context.sweep_point = point;
    loaded.plan = kind_.make_plan(config, point_context);
  } catch (const InputError& error) {
    if (sweep_.paths().empty()) throw;
    std::string where;
    for (size_t i = 0; i < sweep_.paths().size(); ++i)
      where += (i ? ", sweep." : "sweep.") + sweep_.paths()[i] + " = " + loaded.sweep_values[i];
    throw InputError(error.source(), error.key(), error.value(), error.problem() + " (sweep point " + where + ")");
  }
  if (!sweep_.paths().empty()) {
    std::vector<size_t> order(sweep_.paths().size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return sweep_.paths()[a] < sweep_.paths()[b]; });
    loaded.sweep_key = ",\"sweep\":{";
    for (size_t i = 0; i < order.size(); ++i) {
      if (i) loaded.sweep_key += ',';
      AppendJsonString(sweep_.paths()[order[i]], &loaded.sweep_key);
      loaded.sweep_key += ':';
      AppendJsonString(loaded.sweep_values[order[i]], &loaded.sweep_key);
    }
    loaded.sweep_key += '}';
  }
  loaded.parameter_names = loaded.plan->ParameterColumns();
  loaded.parameter_order.resize(loaded.parameter_names.size());
  std::iota(loaded.parameter_order.begin(), loaded.parameter_order.end(), 0);
  std::sort(loaded.parameter_order.begin(), loaded.parameter_order.end(),
            [&](size_t a, size_t b) { return loaded.parameter_names[a] < loaded.parameter_names[b]; });
  if (offsets_.size() > 1) {  // columns are fixed: PlanAll has run
    const size_t first = 2 + sweep_.paths().size();
    loaded.parameter_slots = SlotsOf(loaded.parameter_names, parameter_columns_, first);
    loaded.result_slots = SlotsOf(loaded.plan->ResultColumns(), result_columns_, first + parameter_columns_.size());
  }
  current_ = std::move(loaded);
  return current_;
}

void RunList::PlanAll() {
  offsets_.assign(1, 0);
  for (long long point = 0; point < sweep_.points(); ++point) {
    Point& loaded = Load(point);
    MergeColumns(loaded.parameter_names, &parameter_columns_);
    MergeColumns(loaded.plan->ResultColumns(), &result_columns_);
    const long long runs = std::min(loaded.plan->size(), kRunCountCap);
    offsets_.push_back(runs > kRunCountCap - offsets_.back() ? kRunCountCap : offsets_.back() + runs);
  }
  current_ = Point();
}

void RunList::RequireDistinctKeys() {
  std::unordered_map<std::string, long long> first_with_key;
  for (long long index = 0; index < size(); ++index) {
    const auto [found, inserted] = first_with_key.emplace(Key(index), index);
    if (!inserted)
      throw InputError(context_.config_path, "run_key", found->first,
                       "runs " + std::to_string(found->second) + " and " + std::to_string(index) +
                           " have the same parameters; the runs of one experiment must differ in one (a list "
                           "holds one entry twice — two methods, backends, objectives or planners alike — or two "
                           "robots of one name need labels)");
  }
  current_ = Point();
}

std::vector<std::string> RunList::Header() const {
  std::vector<std::string> header = {"run", "run_key"};
  for (const std::string& path : sweep_.paths()) header.push_back("sweep." + path);
  header.insert(header.end(), parameter_columns_.begin(), parameter_columns_.end());
  header.insert(header.end(), result_columns_.begin(), result_columns_.end());
  header.insert(header.end(), {"status", "error"});
  return header;
}

long long RunList::PointOf(long long index) const {
  return static_cast<long long>(std::upper_bound(offsets_.begin(), offsets_.end(), index) - offsets_.begin()) - 1;
}

std::string RunList::KeyOf(const Point& point, const std::vector<std::string>& parameters) const {
  std::string key = "{\"run\":{";
  bool first = true;
  for (size_t i : point.parameter_order) {
    if (parameters[i].empty()) continue;
    if (!first) key += ',';
    first = false;
    AppendJsonString(point.parameter_names[i], &key);
    key += ':';
    AppendJsonString(parameters[i], &key);
  }
  key += '}';
  key += point.sweep_key;
  key += '}';
  return key;
}

std::string RunList::Key(long long index) {
  Point& point = Load(PointOf(index));
  return KeyOf(point, point.plan->Describe(index - offsets_[static_cast<size_t>(point.index)]));
}

std::vector<std::string> RunList::Artifacts(long long index) {
  Point& point = Load(PointOf(index));
  return point.plan->Artifacts(index - offsets_[static_cast<size_t>(point.index)], index);
}

RunWork RunList::WorkEstimate(long long index) {
  Point& point = Load(PointOf(index));
  return point.plan->WorkEstimate(index - offsets_[static_cast<size_t>(point.index)]);
}

std::string RunList::RunRecord(long long index, const ExperimentContext& context, std::string* status) {
  Point& point = Load(PointOf(index));
  const long long local = index - offsets_[static_cast<size_t>(point.index)];
  const std::vector<std::string> parameters = point.plan->Describe(local);
  std::vector<std::string> row(4 + sweep_.paths().size() + parameter_columns_.size() + result_columns_.size());
  row[0] = std::to_string(index);
  row[1] = KeyOf(point, parameters);
  for (size_t i = 0; i < point.sweep_values.size(); ++i) row[2 + i] = point.sweep_values[i];
  for (size_t i = 0; i < parameters.size() && i < point.parameter_slots.size(); ++i)
    row[point.parameter_slots[i]] = parameters[i];
  ExperimentContext run_context = context;
  run_context.run = index;
  RunResult result;
  try {
    result = point.plan->Run(local, run_context);
  } catch (const Interrupted&) {
    throw;  // the host's Ctrl-C ends the command, it fails no run
  } catch (const UnsupportedError& unsupported) {
    result = RunResult{{}, "unsupported", unsupported.what()};
  } catch (const std::exception& failure) {
    result = RunResult{{}, "failed", failure.what()};
  }
  for (size_t i = 0; i < result.values.size() && i < point.result_slots.size(); ++i)
    row[point.result_slots[i]] = result.values[i];
  row[row.size() - 2] = result.status;
  row[row.size() - 1] = result.error;
  *status = result.status;
  return CsvLine(row);
}

long long RunList::List(int shard_index, int shard_count, std::FILE* out) {
  long long index = 0;
  std::string text;
  static std::vector<char> buffer(1 << 20);                 // lives as long as the stream may use it
  std::setvbuf(out, buffer.data(), _IOFBF, buffer.size());  // before the first write to `out`
  for (long long point = 0; point < sweep_.points(); ++point) {
    Point& loaded = Load(point);
    const long long runs = loaded.plan->size();
    for (long long local = 0; local < runs; ++local, ++index) {
      if (index % shard_count != shard_index) continue;
      text = std::to_string(index);
      text += '\t';
      text += KeyOf(loaded, loaded.plan->Describe(local));
      text += '\n';
      std::fwrite(text.data(), 1, text.size(), out);
    }
  }
  current_ = Point();
  return index;
}

}  // namespace wsd
