#include "wsd/reach/reach_map_file.h"

#include <hdf5.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <functional>
#include <vector>

#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/core/format.h"

namespace wsd {
namespace {

constexpr const char* kFormat = "wsd-reach-map";
constexpr int kFormatVersion = 1;

// An HDF5 identifier closed on scope exit.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// HDF5 prints its error stack to stderr by default; wsd reports one line instead.
void SilenceHdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

void Check(herr_t status, const std::string& path, const std::string& what) {
  if (status < 0) throw IoError(path, "HDF5: " + what + " failed");
}

void WriteAttribute(hid_t target, const char* name, hid_t type, const void* data, hsize_t count,
                    const std::string& path) {
  Handle space(count == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &count, nullptr), H5Sclose);
  Handle attribute(H5Acreate2(target, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attribute.ok()) throw IoError(path, std::string("HDF5: attribute ") + name);
  Check(H5Awrite(attribute.get(), type, data), path, std::string("attribute ") + name);
}

void WriteNumber(hid_t target, const char* name, double value, const std::string& path) {
  WriteAttribute(target, name, H5T_NATIVE_DOUBLE, &value, 1, path);
}
void WriteInteger(hid_t target, const char* name, long long value, const std::string& path) {
  WriteAttribute(target, name, H5T_NATIVE_LLONG, &value, 1, path);
}
// Variable-length UTF-8 text (h5py reads it as str).
void WriteText(hid_t target, const char* name, const std::string& value, const std::string& path) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  const char* text = value.c_str();
  WriteAttribute(target, name, type.get(), &text, 1, path);
}

// A compressed, chunked dataset of `rank` dims.
void WriteDataset(hid_t group, const char* name, hid_t type, const std::vector<hsize_t>& dims, const void* data,
                  const std::string& path) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  Handle properties(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  std::vector<hsize_t> chunk = dims;
  hsize_t elements = 1;
  for (hsize_t& d : chunk) elements *= d;
  for (size_t a = 0; a < chunk.size() && elements > (1u << 18); ++a) {  // chunks of <= 2^18 elements
    const hsize_t keep = std::max<hsize_t>(1, chunk[a] * (1u << 18) / elements);
    elements = elements / chunk[a] * keep;
    chunk[a] = keep;
  }
  Check(H5Pset_chunk(properties.get(), static_cast<int>(chunk.size()), chunk.data()), path, "chunking");
  Check(H5Pset_deflate(properties.get(), 4), path, "compression");
  Check(H5Pset_obj_track_times(properties.get(), false), path, "times");  // same map, same bytes
  Handle dataset(H5Dcreate2(group, name, type, space.get(), H5P_DEFAULT, properties.get(), H5P_DEFAULT), H5Dclose);
  if (!dataset.ok()) throw IoError(path, std::string("HDF5: dataset ") + name);
  Check(H5Dwrite(dataset.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), path, std::string("writing ") + name);
}

// A group without modification times, so that one map always gives the same file.
hid_t CreateGroup(hid_t parent, const char* name, const std::string& path) {
  Handle properties(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  Check(H5Pset_obj_track_times(properties.get(), false), path, "times");
  const hid_t group = H5Gcreate2(parent, name, H5P_DEFAULT, properties.get(), H5P_DEFAULT);
  if (group < 0) throw IoError(path, std::string("HDF5: group ") + name);
  return group;
}

void WriteCapability(const ReachMap& map, const std::string& robot, const std::string& path) {
  SilenceHdf5();
  Handle file(H5Fcreate(path.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) throw IoError(path, "HDF5: cannot create the file");
  const hid_t root = file.get();
  const PositionGrid& grid = map.grid;
  WriteText(root, "format", kFormat, path);
  WriteInteger(root, "format_version", kFormatVersion, path);
  WriteText(root, "robot", robot, path);
  WriteText(root, "weight", SampleWeightName(map.options.weight), path);
  WriteText(root, "sampler", map.options.sampler == Sampler::kSobol ? "sobol" : "pseudo", path);
  WriteInteger(root, "samples", map.options.samples, path);
  WriteInteger(root, "seed", static_cast<long long>(map.options.seed), path);
  WriteInteger(root, "task_dim", grid.dim, path);
  WriteNumber(root, "cell", grid.cell, path);
  WriteAttribute(root, "lower", H5T_NATIVE_DOUBLE, grid.lower.data(), 3, path);
  const long long shape[3] = {grid.shape[0], grid.shape[1], grid.shape[2]};
  WriteAttribute(root, "shape", H5T_NATIVE_LLONG, shape, 3, path);
  WriteNumber(root, "joint_box_volume", map.joint_box_volume, path);
  WriteNumber(root, "rotation_group_volume", map.rotation_group_volume, path);
  WriteInteger(root, "scale_bits", map.scale_bits, path);

  const std::vector<hsize_t> dims = {static_cast<hsize_t>(shape[0]), static_cast<hsize_t>(shape[1]),
                                     static_cast<hsize_t>(shape[2])};
  const long long cells = grid.size();
  std::vector<double> s(cells), stderr_(cells), coverage(cells);
  for (long long c = 0; c < cells; ++c) {
    s[c] = map.SolutionCount(c);
    stderr_[c] = map.SolutionCountStderr(c);
    coverage[c] = map.OrientationCoverage(c);
  }
  {
    Handle positions(CreateGroup(root, "positions", path), H5Gclose);
    WriteDataset(positions.get(), "S", H5T_NATIVE_DOUBLE, dims, s.data(), path);
    WriteDataset(positions.get(), "S_stderr", H5T_NATIVE_DOUBLE, dims, stderr_.data(), path);
    WriteDataset(positions.get(), "R_bins", H5T_NATIVE_DOUBLE, dims, coverage.data(), path);
    WriteDataset(positions.get(), "hits", H5T_NATIVE_LLONG, dims, map.hits.data(), path);
  }
  if (map.orientation_cells > 0) {
    Handle capability(CreateGroup(root, "capability", path), H5Gclose);
    const OrientationGrid orientations = OrientationGrid::Make(grid.dim == 2, map.orientation_cells, "", "");
    WriteText(capability.get(), "orientation_grid", grid.dim == 2 ? "so2-uniform" : "hopf-healpix-zyz", path);
    WriteInteger(capability.get(), "orientation_cells", map.orientation_cells, path);
    WriteInteger(capability.get(), "healpix_nside", orientations.nside(), path);
    WriteNumber(capability.get(), "orientation_cell_volume", orientations.CellVolume(), path);
    const double scale = map.joint_box_volume /
                         (static_cast<double>(map.options.samples) * grid.CellVolume() * orientations.CellVolume());
    WriteNumber(capability.get(), "solution_count_scale", scale, path);
    std::vector<double> weighted(map.pose_weight_sum.size());
    for (size_t i = 0; i < weighted.size(); ++i) weighted[i] = map.Weight(map.pose_weight_sum[i]);
    std::vector<hsize_t> pose_dims = dims;
    pose_dims.push_back(static_cast<hsize_t>(map.orientation_cells));
    WriteDataset(capability.get(), "weighted_count", H5T_NATIVE_DOUBLE, pose_dims, weighted.data(), path);
  }
  Check(H5Fflush(root, H5F_SCOPE_GLOBAL), path, "flush");
}

// Runs `write` on a fresh temporary name in dir, then renames it to `name`; removes it on failure.
void Publish(const std::string& dir, const std::string& name, const std::function<void(const std::string&)>& write) {
  const std::string final_path = dir + "/" + name;
  CheckRegularOrAbsent(final_path, "--out");
  const std::string temporary = dir + "/" + name + ".tmp." + std::to_string(getpid());  // merge skips ".tmp."
  std::remove(temporary.c_str());
  try {
    write(temporary);
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
  if (std::rename(temporary.c_str(), final_path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw IoError(final_path, "cannot rename the finished file into place");
  }
}

// Reading: each step either succeeds or names what is wrong with the file.
[[noreturn]] void NotOurs(const std::string& path, const std::string& problem) {
  throw InputError(path, "", "", problem);
}

std::string ReadText(hid_t target, const char* name, const std::string& path) {
  if (H5Aexists(target, name) <= 0) NotOurs(path, std::string("not a wsd reach map (no attribute ") + name + ")");
  Handle attribute(H5Aopen(target, name, H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(attribute.get()), H5Tclose);
  Handle space(H5Aget_space(attribute.get()), H5Sclose);
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) <= 0 ||
      H5Sget_simple_extent_npoints(space.get()) != 1)
    NotOurs(path, std::string("attribute ") + name + " is not one variable-length text");
  Handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(memory.get(), H5T_VARIABLE);
  H5Tset_cset(memory.get(), H5Tget_cset(type.get()));
  char* text = nullptr;
  if (H5Aread(attribute.get(), memory.get(), &text) < 0 || text == nullptr)
    NotOurs(path, std::string("unreadable attribute ") + name);
  std::string value(text, strnlen(text, 4096));
  H5free_memory(text);
  return value;
}

template <typename T>
std::vector<T> ReadNumbers(hid_t target, const char* name, hid_t type, size_t count, const std::string& path) {
  if (H5Aexists(target, name) <= 0) NotOurs(path, std::string("not a wsd reach map (no attribute ") + name + ")");
  Handle attribute(H5Aopen(target, name, H5P_DEFAULT), H5Aclose);
  Handle space(H5Aget_space(attribute.get()), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != static_cast<hssize_t>(count))
    NotOurs(path, std::string("attribute ") + name + " has the wrong size");
  std::vector<T> values(count);
  if (H5Aread(attribute.get(), type, values.data()) < 0) NotOurs(path, std::string("unreadable ") + name);
  return values;
}

}  // namespace

std::string PositionsCsv(const ReachMap& map) {
  const bool planar = map.grid.dim == 2;
  std::string csv = planar ? "x,y,S,S_stderr,R_bins,samples\n" : "x,y,z,S,S_stderr,R_bins,samples\n";
  for (long long c = 0; c < map.grid.size(); ++c) {
    if (map.hits[c] == 0) continue;
    const Eigen::Vector3d centre = map.grid.Centre(c);
    csv += FormatNumber(centre.x()) + "," + FormatNumber(centre.y()) + ",";
    if (!planar) csv += FormatNumber(centre.z()) + ",";
    csv += FormatNumber(map.SolutionCount(c)) + "," + FormatNumber(map.SolutionCountStderr(c)) + "," +
           (map.orientation_cells > 0 ? FormatNumber(map.OrientationCoverage(c)) : "") + "," +
           std::to_string(map.hits[c]) + "\n";
  }
  return csv;
}

void WriteReachMap(const ReachMap& map, const std::string& robot, const std::string& dir, const std::string& positions,
                   const std::string& capability) {
  // Both files are formed before either is renamed into place, so a kill leaves at most a moment
  // with the capability file and no positions.csv (the file a finished map is recognised by).
  const std::string csv = PositionsCsv(map);
  Publish(dir, capability, [&](const std::string& path) { WriteCapability(map, robot, path); });
  WriteFileAtomically(dir + "/" + positions, csv, "--out");
}

CapabilityFile CapabilityFile::Read(const std::string& path) {
  SilenceHdf5();
  if (!IsRegularFile(path)) NotOurs(path, "not a regular file (a capability map is an HDF5 file)");
  if (H5Fis_hdf5(path.c_str()) <= 0) NotOurs(path, "not an HDF5 file (or truncated)");
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) NotOurs(path, "an HDF5 file that cannot be opened (truncated?)");
  const hid_t root = file.get();
  if (ReadText(root, "format", path) != kFormat) NotOurs(path, "an HDF5 file that is not a wsd reach map");
  const long long version = ReadNumbers<long long>(root, "format_version", H5T_NATIVE_LLONG, 1, path)[0];
  if (version != kFormatVersion) NotOurs(path, "reach map format version " + ToText(version) + " (this wsd reads 1)");
  CapabilityFile out;
  out.robot = ReadText(root, "robot", path);
  out.weight = ReadText(root, "weight", path);
  out.samples = ReadNumbers<long long>(root, "samples", H5T_NATIVE_LLONG, 1, path)[0];
  out.grid.dim = static_cast<int>(ReadNumbers<long long>(root, "task_dim", H5T_NATIVE_LLONG, 1, path)[0]);
  out.grid.cell = ReadNumbers<double>(root, "cell", H5T_NATIVE_DOUBLE, 1, path)[0];
  const std::vector<double> lower = ReadNumbers<double>(root, "lower", H5T_NATIVE_DOUBLE, 3, path);
  const std::vector<long long> shape = ReadNumbers<long long>(root, "shape", H5T_NATIVE_LLONG, 3, path);
  out.planar = out.grid.dim == 2;
  if ((out.grid.dim != 2 && out.grid.dim != 3) || !(out.grid.cell > 0.0) || !std::isfinite(out.grid.cell))
    NotOurs(path, "a reach map with a bad grid (task_dim, cell)");
  double cells = 1.0;
  for (int a = 0; a < 3; ++a) {
    if (shape[a] < 1 || !std::isfinite(lower[a])) NotOurs(path, "a reach map with a bad grid (shape, lower)");
    out.grid.shape[a] = shape[a];
    out.grid.lower[a] = lower[a];
    cells *= static_cast<double>(shape[a]);
  }
  if (H5Lexists(root, "capability", H5P_DEFAULT) <= 0) NotOurs(path, "a reach map without a capability map");
  Handle capability(H5Gopen2(root, "capability", H5P_DEFAULT), H5Gclose);
  out.orientation_cells =
      static_cast<int>(ReadNumbers<long long>(capability.get(), "orientation_cells", H5T_NATIVE_LLONG, 1, path)[0]);
  OrientationGrid::Make(out.planar, out.orientation_cells, path, "capability.orientation_cells");
  out.solution_count_scale =
      ReadNumbers<double>(capability.get(), "solution_count_scale", H5T_NATIVE_DOUBLE, 1, path)[0];
  if (!(out.solution_count_scale > 0.0) || !std::isfinite(out.solution_count_scale))
    NotOurs(path, "a reach map with a bad solution_count_scale");
  if (cells * out.orientation_cells > 2e9) NotOurs(path, "a reach map larger than wsd writes");
  Handle dataset(H5Dopen2(capability.get(), "weighted_count", H5P_DEFAULT), H5Dclose);
  if (!dataset.ok()) NotOurs(path, "a reach map without /capability/weighted_count");
  Handle space(H5Dget_space(dataset.get()), H5Sclose);
  hsize_t dims[4] = {0, 0, 0, 0};
  if (H5Sget_simple_extent_ndims(space.get()) != 4 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) != 4 ||
      dims[0] != static_cast<hsize_t>(shape[0]) || dims[1] != static_cast<hsize_t>(shape[1]) ||
      dims[2] != static_cast<hsize_t>(shape[2]) || dims[3] != static_cast<hsize_t>(out.orientation_cells))
    NotOurs(path, "/capability/weighted_count does not match the grid");
  out.weighted_count.resize(static_cast<size_t>(cells) * out.orientation_cells);
  if (H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.weighted_count.data()) < 0)
    NotOurs(path, "/capability/weighted_count cannot be read (truncated?)");
  return out;
}

double CapabilityFile::SolutionCount(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) const {
  const long long cell = grid.IndexOf(position.x(), position.y(), position.z());
  if (cell < 0) return 0.0;
  double r[9];
  for (int e = 0; e < 9; ++e) r[e] = rotation(e / 3, e % 3);
  const OrientationGrid orientations = OrientationGrid::Make(planar, orientation_cells, "", "");
  return weighted_count[cell * orientation_cells + orientations.CellOf(r)] * solution_count_scale;
}

}  // namespace wsd
