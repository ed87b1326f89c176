#include "wsd/harness/dexterity_experiment.h"

#include "wsd/core/config_node.h"
#include "wsd/dexterity/maps_experiment.h"

namespace wsd {

int RunDexterityMapsKind(const ConfigNode& config, const ExperimentContext& context) {
  const DexterityMapsExperiment experiment = DexterityMapsExperiment::FromConfig(config);
  PrepareOutput(context, config);
  return RunDexterityMaps(experiment, context.out_dir);
}

}  // namespace wsd
