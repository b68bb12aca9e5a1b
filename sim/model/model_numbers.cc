#include "sim/model/model_numbers.h"

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "core/config/config_error.h"

namespace vmsim {
namespace {

using tinyxml2::XMLElement;

// Attributes whose value is a name or a file, never a number (MJCF and URDF).
bool holdsName(const std::string& attribute) {
  static const std::set<std::string> names = {
      "name",      "class",      "childclass", "model",    "file",       "filename", "prefix",
      "joint",     "joint1",     "joint2",     "body",     "body1",      "body2",    "site",
      "site1",     "site2",      "geom",       "geom1",    "geom2",      "tendon",   "actuator",
      "mesh",      "material",   "texture",    "hfield",   "target",     "objname",  "jointinparent",
      "cranksite", "slidersite", "link",       "meshdir",  "texturedir", "assetdir", "content_type",
      "fileback",  "filedown",   "filefront",  "fileleft", "fileright",  "fileup"};
  return names.count(attribute) > 0;
}

void check(const std::string& path, const XMLElement& e) {
  std::vector<double> v;
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
    if (holdsName(a->Name()) || !readNumbers(a->Value(), &v)) continue;
    for (double x : v) {
      if (!std::isfinite(x)) {
        throw ConfigError(describeAttribute(path, e, a->Name()) +
                          ": not finite; allowed: finite numbers (MuJoCo 2.2.2 reads nan and inf and compiles a "
                          "model that fails when it runs)");
      }
    }
  }
  for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) check(path, *c);
}

}  // namespace

void checkFiniteNumbers(const XmlFile& file) { check(file.path, *file.doc->RootElement()); }

}  // namespace vmsim
