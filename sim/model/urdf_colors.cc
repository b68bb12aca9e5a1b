#include "sim/model/urdf_colors.h"

#include <array>
#include <cstring>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace vmsim {
namespace {

using tinyxml2::XMLElement;
using Rgba = std::array<float, 4>;
using Palette = std::map<std::string, Rgba>;

constexpr Rgba kMujocoGrey = {0.5f, 0.5f, 0.5f, 1.0f};

// <color rgba="r g b a"> of a <material>; nothing when it has none or it is not 4 numbers in [0, 1].
std::optional<Rgba> materialColor(const XMLElement& material) {
  const XMLElement* color = material.FirstChildElement("color");
  const char* text = color ? color->Attribute("rgba") : nullptr;
  if (text == nullptr) return std::nullopt;
  std::istringstream in(text);
  Rgba rgba{};
  for (float& c : rgba) {
    if (!(in >> c) || !(c >= 0.0f && c <= 1.0f)) return std::nullopt;
  }
  return rgba;
}

// The colour of a <visual>: its inline colour (remembered under the material's name), else
// the named material's.
std::optional<Rgba> visualColor(const XMLElement& visual, Palette* palette) {
  const XMLElement* material = visual.FirstChildElement("material");
  if (material == nullptr) return std::nullopt;
  const char* name = material->Attribute("name");
  if (const std::optional<Rgba> inline_rgba = materialColor(*material)) {
    if (name != nullptr) palette->emplace(name, *inline_rgba);
    return inline_rgba;
  }
  if (name == nullptr) return std::nullopt;
  const auto it = palette->find(name);
  return it == palette->end() ? std::nullopt : std::optional<Rgba>(it->second);
}

struct LinkGeoms {
  std::vector<std::optional<Rgba>> visuals;  // per <visual>, file order
  std::vector<bool> order;                   // per <visual>/<collision> in file order: true = visual
  std::size_t collisions = 0;
};

LinkGeoms readLink(const XMLElement& link, Palette* palette) {
  LinkGeoms out;
  for (const XMLElement* e = link.FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::strcmp(e->Name(), "visual") == 0) {
      out.visuals.push_back(visualColor(*e, palette));
      out.order.push_back(true);
    } else if (std::strcmp(e->Name(), "collision") == 0) {
      ++out.collisions;
      out.order.push_back(false);
    }
  }
  return out;
}

// The colour of the link's collision number `i`.
Rgba collisionColor(const LinkGeoms& link, std::size_t i) {
  if (link.visuals.size() == link.collisions && link.visuals[i]) return *link.visuals[i];
  for (const std::optional<Rgba>& v : link.visuals) {
    if (v) return *v;
  }
  return kMujocoGrey;
}

// The colours of the compiled body's geoms, in MuJoCo's order.
std::vector<Rgba> geomColors(const LinkGeoms& link, bool keep_visual) {
  std::vector<Rgba> out;
  std::size_t v = 0, c = 0;
  for (const bool is_visual : link.order) {
    if (is_visual) {
      if (keep_visual) out.push_back(link.visuals[v] ? *link.visuals[v] : kMujocoGrey);
      ++v;
    } else {
      out.push_back(collisionColor(link, c++));
    }
  }
  return out;
}

bool keepsVisuals(const XMLElement& robot) {
  const XMLElement* mj = robot.FirstChildElement("mujoco");
  const XMLElement* c = mj ? mj->FirstChildElement("compiler") : nullptr;
  const char* d = c ? c->Attribute("discardvisual") : nullptr;
  return d != nullptr && std::strcmp(d, "false") == 0;
}

}  // namespace

void applyUrdfColors(const XmlFile& urdf, mjModel* m) {
  const XMLElement* robot = urdf.doc->RootElement();
  Palette palette;
  for (const XMLElement* mat = robot->FirstChildElement("material"); mat; mat = mat->NextSiblingElement("material")) {
    const char* name = mat->Attribute("name");
    const std::optional<Rgba> rgba = materialColor(*mat);
    if (name != nullptr && rgba) palette.emplace(name, *rgba);
  }
  const bool keep_visual = keepsVisuals(*robot);
  for (const XMLElement* link = robot->FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    const int body = name ? mj_name2id(m, mjOBJ_BODY, name) : -1;
    const std::vector<Rgba> colors = geomColors(readLink(*link, &palette), keep_visual);
    if (body < 0 || colors.empty() || m->body_geomnum[body] != static_cast<int>(colors.size())) continue;
    for (std::size_t i = 0; i < colors.size(); ++i) {
      std::memcpy(m->geom_rgba + 4 * (m->body_geomadr[body] + static_cast<int>(i)), colors[i].data(), sizeof(Rgba));
    }
  }
}

}  // namespace vmsim
