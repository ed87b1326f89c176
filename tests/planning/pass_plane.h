// The PASS task plane of the planning tests: the UR10e's horizontal plane through the tool point
// at the start joints `start`, with the task-plane defaults otherwise (docs/planning.md).
#pragma once

#include "wsd/kinematics/robot_file.h"
#include "wsd/planning/scene.h"
#include "wsd/planning/task_plane.h"

namespace wsd {

inline TaskPlaneModel PassPlane(const Vector6d& start = Ur10eStartJoints(), Scene scene = Scene()) {
  TaskPlaneOptions options;
  options.plane_z = ResolveRobot("ur10e").Position(start).z();
  options.start_joints = start;
  return TaskPlaneModel(ResolveRobot("ur10e"), options, std::move(scene));
}

}  // namespace wsd
