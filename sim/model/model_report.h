// What vmsim reads from a model file, for `vmsim inspect MODEL.xml|MODEL.urdf`: bodies,
// hinge/slide joints with their ranges, actuators with their kind and what they drive,
// sites, keyframes, nq/nv, and the chain a run controls when the config gives neither
// model.site nor model.body (defaultEndEffector, sim/model/end_effector.h: the same rule).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "sim/model/model_file.h"

namespace vmsim {

nlohmann::ordered_json modelReport(const LoadedModel& model, const std::string& path);
std::string modelReportText(const nlohmann::ordered_json& report);

}  // namespace vmsim
