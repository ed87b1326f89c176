// Experiment kinds `dexterity-maps` and `dexterity-paths` (wsd/dexterity/): validated in full, then the
// output folder and meta.json, then the experiment.
#pragma once

#include "wsd/harness/experiment.h"

namespace wsd {

int RunDexterityMapsKind(const ConfigNode& config, const ExperimentContext& context);

}  // namespace wsd
