#include "wsd/dexterity/dexterity_objectives.h"

#include <memory>
#include <nlohmann/json.hpp>

#include "wsd/dexterity/measure_fields.h"
#include "wsd/kinematics/dexterity_cost.h"

namespace wsd {
namespace {

class ManipulabilityMaker : public PlaneFieldMaker {
 public:
  ResourceEstimate Cost(const TaskPlaneModel&, const PlaneFieldOptions&) const override { return {}; }
  PlaneField Make(const TaskPlaneModel& plane, const PlaneFieldOptions&) const override {
    const PlaneMeasure measure = ManipulabilityMeasure(plane);
    const nlohmann::json description = {
        {"measure", "manipulability sqrt(det(J J^T)) on the start branch, exact per point"},
        {"max", measure.max},
        {"floor", kMeasureFloor},
        {"max_search", "grid 360 x 120 over (psi, rho) of the annulus + compass search"}};
    return {measure.field, description.dump()};
  }
};

class ReachabilityMaker : public PlaneFieldMaker {
 public:
  ResourceEstimate Cost(const TaskPlaneModel& plane, const PlaneFieldOptions& options) const override {
    return ReachabilityCost(GridPoints(plane.rho_max(), options.step), options.orientations);
  }
  PlaneField Make(const TaskPlaneModel& plane, const PlaneFieldOptions& options) const override {
    const PlaneMeasure measure = ReachabilityMeasure(plane, options);
    const nlohmann::json description = {{"measure", "reachability index, bilinear on a grid"},
                                        {"orientations", options.orientations},
                                        {"step", options.step},
                                        {"max", measure.max},
                                        {"floor", 0.5 / options.orientations},
                                        {"check_points", measure.check_points},
                                        {"max_interpolation_error", measure.max_error},
                                        {"mean_interpolation_error", measure.mean_error}};
    return {measure.field, description.dump()};
  }
};

}  // namespace

ObjectiveEntry JmObjective() {
  return FieldObjective("jm", "Jm: joint distance and Yoshikawa's manipulability m~", "m~",
                        std::make_shared<ManipulabilityMaker>());
}

ObjectiveEntry JrObjective() {
  return FieldObjective("jr", "Jr: joint distance and the reachability index m~", "m~",
                        std::make_shared<ReachabilityMaker>());
}

}  // namespace wsd
