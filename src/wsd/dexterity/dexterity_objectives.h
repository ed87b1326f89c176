// The dexterity objectives (docs/mathematics.md, "Dexterity objectives"): the J2 form with the
// density replaced by a normalised dexterity measure of the task plane (measure_fields.h).
//   jm  Yoshikawa's manipulability, exact at every motion sample;
//   jr  the reachability index, bilinear on the plan's `reachability:` grid.
// Each is one registry entry (planning/objectives.h FieldObjective) whose maker builds its field
// once per plan; summary.json's `measures` holds the field's description.
#pragma once

#include "wsd/planning/objectives.h"

namespace wsd {

ObjectiveEntry JmObjective();
ObjectiveEntry JrObjective();

}  // namespace wsd
