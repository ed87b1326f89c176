// The objective registry (planning/objectives.h): every objective of `objectives:`, `wsd plan` and
// Python, in help order. It lives here, the lowest library that sees every objective's field.
#pragma once

#include "wsd/planning/objectives.h"

namespace wsd {

const Registry<ObjectiveSpec>& Objectives();

}  // namespace wsd
