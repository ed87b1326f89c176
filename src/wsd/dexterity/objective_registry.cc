#include "wsd/dexterity/objective_registry.h"

#include "wsd/dexterity/dexterity_objectives.h"

namespace wsd {

const Registry<ObjectiveSpec>& Objectives() {
  static const Registry<ObjectiveSpec> registry("objective",
                                                {J1Objective(), J2Objective(), JmObjective(), JrObjective()});
  return registry;
}

}  // namespace wsd
