// What the files of the `wsd` Python module share (wsd_module.cc: robots, moments, densities, reach
// maps; harness_binding.cc: plans, dexterity maps, results folders; docstrings.h: the help texts).
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "wsd/kinematics/chain.h"

namespace wsd {

// The robot argument `key` of the Python function `function`: a wsd.Robot, or what `--robot`
// accepts — a preset name, a robot YAML or a URDF path (str or os.PathLike). A name that is none of
// these is an InputError naming the function and key (a robot file's own error names the file);
// another type is a TypeError.
Chain RobotArgument(const pybind11::handle& robot, const std::string& function, const std::string& key = "robot");

// A preset, robot YAML or URDF named `name`: the command line's resolution, its errors naming the
// Python function and `key` instead of --robot.
Chain ResolveRobotFor(const std::string& name, const std::string& function, const std::string& key);

// A Python value (dict, list, str, numbers, numpy scalars and arrays, os.PathLike) as JSON text,
// which ConfigNode::Parse reads as the config dialect's YAML.
std::string JsonText(const pybind11::handle& value);

// Adds wsd.plan, wsd.dexterity_map, wsd.read_results and the wsd.Columns type to the module.
void DefineHarnessFunctions(pybind11::module_& module);

}  // namespace wsd
