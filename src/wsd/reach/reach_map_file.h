// The files of a reach map (docs/formats.md, "Reach maps"):
//   positions.csv   one row per position cell with a sample: x,y,z,S,S_stderr,R_bins,samples
//                   (planar: x,y,…), the cell centre in metres, S and its standard error, the
//                   orientation coverage R_bins and the samples in the cell;
//   capability.h5   HDF5: the grid as attributes, the position maps (/positions/S, S_stderr, R_bins,
//                   hits: [nx, ny, nz]) and the capability map /capability/weighted_count
//                   [nx, ny, nz, K] (Σ w per pose cell; N = weighted_count · solution_count_scale).
// Both are written under temporary names in the folder and renamed when whole, positions.csv last:
// a killed build leaves no file under either name.
#pragma once

#include <Eigen/Core>
#include <string>

#include "wsd/reach/reach_map.h"

namespace wsd {

std::string PositionsCsv(const ReachMap& map);

// Writes dir/<positions> and dir/<capability> (dir exists; file names, by default positions.csv and
// capability.h5); `robot` names the chain in the file.
void WriteReachMap(const ReachMap& map, const std::string& robot, const std::string& dir,
                   const std::string& positions = "positions.csv", const std::string& capability = "capability.h5");

// A capability file read back for pose queries. Reading refuses (InputError naming the path) a file
// that is not HDF5, is truncated, or is not a wsd reach map of a known format version.
struct CapabilityFile {
  std::string robot, weight;
  PositionGrid grid;
  int orientation_cells = 0;
  bool planar = false;
  double solution_count_scale = 0.0;  // N = weighted_count · this
  long long samples = 0;
  std::vector<double> weighted_count;  // [cell · K + orientation]

  static CapabilityFile Read(const std::string& path);
  // The estimated solution count N at the pose (position, rotation), 0 outside the grid.
  double SolutionCount(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) const;
};

}  // namespace wsd
