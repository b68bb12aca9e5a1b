// What vmsim reads from a model file, for `vmsim inspect MODEL.xml|MODEL.urdf`: bodies,
// hinge/slide joints with their ranges, actuators with their kind and what they drive,
// sites, keyframes, nq/nv, and the chain vmsim would control by default (to site "ee" if the
// model has one, else to the site, else the body, with the longest chain from the world).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "sim/model/model_file.h"

namespace vmsim {

nlohmann::ordered_json modelReport(const LoadedModel& model, const std::string& path);
std::string modelReportText(const nlohmann::ordered_json& report);

}  // namespace vmsim
