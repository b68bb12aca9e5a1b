#include "sim/model/model_report.h"

#include <cstdio>
#include <sstream>

#include "core/config/config_error.h"
#include "core/io/number_format.h"
#include "sim/model/actuator_inventory.h"
#include "sim/model/end_effector.h"
#include "sim/model/kinematic_chain.h"
#include "sim/vehicles/thrusters.h"

namespace vmsim {
namespace {

using json = nlohmann::ordered_json;

const char* jointType(int t) {
  switch (t) {
    case mjJNT_FREE: return "free";
    case mjJNT_BALL: return "ball";
    case mjJNT_SLIDE: return "slide";
    default: return "hinge";
  }
}

std::string siteName(const mjModel* m, int s) {
  const char* n = mj_id2name(m, mjOBJ_SITE, s);
  return n && *n ? n : "site" + std::to_string(s);
}

// The default end effector (defaultEndEffector: the one a run without model.site and
// model.body uses) and its chain from the world.
json defaultChain(const mjModel* m) {
  json c;
  const DefaultEndEffector d = defaultEndEffector(m);
  std::vector<int> joints;
  if (d.site >= 0) {
    c["end_effector"] = "site '" + siteName(m, d.site) + "'";
    c["config"] = "model.site: " + siteName(m, d.site);
  } else if (d.body > 0) {
    c["end_effector"] = "body '" + bodyName(m, d.body) + "'";
    c["config"] = "model.body: " + bodyName(m, d.body) + " (with model.offset: [x, y, z] m in its frame)";
  }
  if (d.body > 0) joints = chainJoints(m, 0, d.body);
  if (c.contains("end_effector"))
    c["default"] = d.rule.empty() ? "the site 'ee'" : d.rule;  // why a run without model.site/body uses it
  json names = json::array();
  for (int j : joints) names.push_back(jointName(m, j));
  c["joints"] = names;
  json off = json::array();
  for (int j : jointsOffChain(m, joints, {})) off.push_back(jointName(m, j));
  c["not_controlled"] = off;
  return c;
}

// The thrusters of every body on a free joint in the world (a vehicle.type floating candidate):
// the allocation matrix B (sim/vehicles/thrusters.h) and the DOFs it actuates.
json vehicleThrusters(const mjModel* m) {
  json out = json::array();
  for (int b = 1; b < m->nbody; ++b) {
    const int j = m->body_jntadr[b];
    if (m->body_parentid[b] != 0 || m->body_jntnum[b] < 1 || m->jnt_type[j] != mjJNT_FREE) continue;
    json v = {{"body", bodyName(m, b)}};
    try {
      const ThrusterLayout t = readThrusters(m, b);
      if (t.size() == 0) continue;
      v["thrusters"] = t.names;
      json rows = json::array();
      for (int i = 0; i < 6; ++i) {
        std::vector<double> row;
        for (Eigen::Index c = 0; c < t.B.cols(); ++c) row.push_back(t.B(i, c));
        rows.push_back(row);
      }
      v["allocation_matrix"] = rows;
      v["actuated_dofs"] = t.actuatedText();
    } catch (const KeyError& e) {
      v["error"] = e.what();
    }
    out.push_back(v);
  }
  return out;
}

void thrustersText(const json& r, std::ostringstream& s) {
  for (const auto& v : r["vehicle_thrusters"]) {
    s << "thrusters on '" << v["body"].get<std::string>() << "'";
    if (v.contains("error")) {
      s << ": " << v["error"].get<std::string>() << "\n";
      continue;
    }
    s << " (a floating vehicle.body): allocation matrix B, body wrench per unit ctrl [N, N m]\n        ";
    char cell[32];
    for (const auto& n : v["thrusters"]) {
      std::snprintf(cell, sizeof(cell), " %16.16s", n.get<std::string>().c_str());
      s << cell;
    }
    s << "\n";
    for (int i = 0; i < 6; ++i) {
      std::snprintf(cell, sizeof(cell), "  %-6s", kWrenchDofNames[i]);
      s << cell;
      for (const auto& x : v["allocation_matrix"][static_cast<size_t>(i)]) {
        std::snprintf(cell, sizeof(cell), " %16.5f", x.get<double>());
        s << cell;
      }
      s << "\n";
    }
    s << "  actuated DOFs: " << v["actuated_dofs"].get<std::string>() << "\n";
  }
}

}  // namespace

json modelReport(const LoadedModel& lm, const std::string& path) {
  const mjModel* m = lm.model.get();
  json r;
  r["model"] = path;
  r["format"] = toString(lm.format);
  r["nq"] = m->nq;
  r["nv"] = m->nv;
  r["nu"] = m->nu;
  r["rewrites"] = lm.warnings;
  json bodies = json::array();
  for (int b = 1; b < m->nbody; ++b) {
    bodies.push_back(
        {{"name", bodyName(m, b)}, {"parent", bodyName(m, m->body_parentid[b])}, {"mass_kg", m->body_mass[b]}});
  }
  r["bodies"] = bodies;
  json joints = json::array();
  for (int j = 0; j < m->njnt; ++j) {
    json jj = {{"name", jointName(m, j)}, {"type", jointType(m->jnt_type[j])}, {"body", bodyName(m, m->jnt_bodyid[j])}};
    if (m->jnt_limited[j])
      jj["range"] = {m->jnt_range[2 * j], m->jnt_range[2 * j + 1]};
    else
      jj["range"] = nullptr;
    joints.push_back(jj);
  }
  r["joints"] = joints;
  json acts = json::array();
  for (const ActuatorInfo& a : actuatorInventory(m)) {
    json aj = {{"name", a.name}, {"kind", toString(a.kind)}, {"drives", a.target}, {"gear", a.gear}};
    if (m->actuator_ctrllimited[a.id])
      aj["ctrlrange"] = {m->actuator_ctrlrange[2 * a.id], m->actuator_ctrlrange[2 * a.id + 1]};
    acts.push_back(aj);
  }
  r["actuators"] = acts;
  json sites = json::array();
  for (int s = 0; s < m->nsite; ++s)
    sites.push_back({{"name", siteName(m, s)}, {"body", bodyName(m, m->site_bodyid[s])}});
  r["sites"] = sites;
  json keys = json::array();
  for (int k = 0; k < m->nkey; ++k) {
    const char* n = mj_id2name(m, mjOBJ_KEY, k);
    keys.push_back({{"name", n && *n ? n : "key" + std::to_string(k)},
                    {"qpos", std::vector<double>(m->key_qpos + m->nq * k, m->key_qpos + m->nq * (k + 1))}});
  }
  r["keyframes"] = keys;
  r["chain"] = defaultChain(m);
  r["vehicle_thrusters"] = vehicleThrusters(m);
  return r;
}

std::string modelReportText(const json& r) {
  std::ostringstream s;
  auto num = [](const json& v) { return formatNumber(v.get<double>()); };
  s << "model    " << r["model"].get<std::string>() << " (" << r["format"].get<std::string>() << ")   nq = " << r["nq"]
    << "  nv = " << r["nv"] << "  nu = " << r["nu"] << "\n";
  for (const auto& w : r["rewrites"]) s << "rewrite  " << w.get<std::string>() << "\n";
  s << "bodies   ";
  for (size_t i = 0; i < r["bodies"].size(); ++i) {
    const json& b = r["bodies"][i];
    char mass[32];
    std::snprintf(mass, sizeof(mass), "%.4g", b["mass_kg"].get<double>());
    s << (i ? ", " : "") << b["name"].get<std::string>() << " (" << mass << " kg, in " << b["parent"].get<std::string>()
      << ")";
  }
  s << "\njoints\n";
  for (const auto& j : r["joints"]) {
    s << "  " << j["name"].get<std::string>() << "  " << j["type"].get<std::string>() << " in "
      << j["body"].get<std::string>();
    if (j["range"].is_null())
      s << ", unlimited";
    else
      s << ", range [" << num(j["range"][0]) << ", " << num(j["range"][1]) << "]";
    s << "\n";
  }
  s << "actuators" << (r["actuators"].empty() ? "  (none)" : "") << "\n";
  for (const auto& a : r["actuators"]) {
    s << "  " << a["name"].get<std::string>() << "  " << a["kind"].get<std::string>() << " on "
      << a["drives"].get<std::string>() << ", gear " << num(a["gear"]);
    if (a.contains("ctrlrange"))
      s << ", ctrlrange [" << num(a["ctrlrange"][0]) << ", " << num(a["ctrlrange"][1]) << "]";
    s << "\n";
  }
  s << "sites    ";
  if (r["sites"].empty()) s << "(none: use model.body, with model.offset, as the end effector)";
  for (size_t i = 0; i < r["sites"].size(); ++i)
    s << (i ? ", " : "") << r["sites"][i]["name"].get<std::string>() << " (on "
      << r["sites"][i]["body"].get<std::string>() << ")";
  s << "\nkeyframes";
  if (r["keyframes"].empty()) s << " (none)";
  for (const auto& k : r["keyframes"]) {
    s << "\n  " << k["name"].get<std::string>() << "  qpos [";
    for (size_t i = 0; i < k["qpos"].size(); ++i) s << (i ? " " : "") << num(k["qpos"][i]);
    s << "]";
  }
  const json& c = r["chain"];
  s << "\nchain    ";
  if (!c.contains("end_effector")) {
    s << "(no body to control)\n";
    thrustersText(r, s);
    return s.str();
  }
  s << "to " << c["end_effector"].get<std::string>() << " (the default: " << c["default"].get<std::string>() << "; "
    << c["config"].get<std::string>() << " names it): ";
  for (size_t i = 0; i < c["joints"].size(); ++i) s << (i ? ", " : "") << c["joints"][i].get<std::string>();
  if (c["joints"].empty()) s << "(no hinge or slide joints)";
  s << "\n";
  if (!c["not_controlled"].empty()) {
    s << "         not controlled (off the chain): ";
    for (size_t i = 0; i < c["not_controlled"].size(); ++i)
      s << (i ? ", " : "") << c["not_controlled"][i].get<std::string>();
    s << "\n";
  }
  thrustersText(r, s);
  return s.str();
}

}  // namespace vmsim
