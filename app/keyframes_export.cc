#include "app/keyframes_export.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

#include "core/config/config_error.h"
#include "core/config/config_schema.h"
#include "core/io/number_format.h"

namespace vmsim::app {
namespace {

constexpr double kMaxKeyInterval = 1e6;  // [s]

// `text` with no "--" (which would end or break an XML comment).
std::string commentText(std::string text) {
  for (std::size_t at = text.find("--"); at != std::string::npos; at = text.find("--", at)) text.insert(at + 1, " ");
  return text;
}

bool finiteState(const mjModel* m, const mjData* d) {
  for (int i = 0; i < m->nq; ++i) {
    if (!std::isfinite(d->qpos[i])) return false;
  }
  for (int i = 0; i < 3 * m->nmocap; ++i) {
    if (!std::isfinite(d->mocap_pos[i])) return false;
  }
  for (int i = 0; i < 4 * m->nmocap; ++i) {
    if (!std::isfinite(d->mocap_quat[i])) return false;
  }
  return true;
}

// "t=0.500"; where that is taken (ticks under 1 ms apart), t in full ("t=0.0005"), then a count.
std::string uniqueKeyName(double t, std::set<std::string>* used) {
  char name[48];
  std::snprintf(name, sizeof(name), "t=%.3f", t);
  if (used->insert(name).second) return name;
  std::string full = "t=" + formatNumber(t);
  for (int n = 2; !used->insert(full).second; ++n) full = "t=" + formatNumber(t) + "_" + std::to_string(n);
  return full;
}

void writeKey(const mjModel* m, const mjData* d, const std::string& name, double t, std::ostringstream* xml) {
  *xml << "    <key name=\"" << name << "\" time=\"" << t << "\" qpos=\"";
  for (int i = 0; i < m->nq; ++i) *xml << (i ? " " : "") << d->qpos[i];
  *xml << "\"";
  if (m->nmocap > 0) {
    *xml << " mpos=\"";
    for (int i = 0; i < 3 * m->nmocap; ++i) *xml << (i ? " " : "") << d->mocap_pos[i];
    *xml << "\" mquat=\"";
    for (int i = 0; i < 4 * m->nmocap; ++i) *xml << (i ? " " : "") << d->mocap_quat[i];
    *xml << "\"";
  }
  *xml << "/>\n";
}

}  // namespace

double parseKeyInterval(const std::string& text) {
  char* end = nullptr;
  const double every = std::strtod(text.c_str(), &end);
  if (!text.empty() && end == text.c_str() + text.size() && std::isfinite(every) && every >= 0 &&
      every <= kMaxKeyInterval)
    return every;
  throw ConfigError("--every " + clipForMessage(text) +
                    ": expected seconds between keys, a finite number >= 0 and <= " + formatNumber(kMaxKeyInterval) +
                    " (0: a key for every logged tick)");
}

KeyframesXml keyframesXml(render::LoggedRun& run, double every, const std::string& run_dir,
                          const std::string& file_name) {
  const mjModel* m = run.plant().model();
  const mjData* d = run.plant().data();
  std::ostringstream xml;
  xml.precision(17);
  xml << "<!-- vmsim export of " << commentText(run_dir) << ": the run's states as keyframes; add <include file=\""
      << commentText(file_name) << "\"/> to the model's <mujoco> -->\n<mujoco>\n  <keyframe>\n";
  KeyframesXml out;
  std::set<std::string> names;
  double next = -1e300;
  const std::vector<double>& times = run.log().column("t");
  for (std::size_t r = 0; r < run.rows(); ++r) {
    const double t = times[r];
    if (t + 1e-9 < next && r + 1 != run.rows()) continue;
    next = t + every;
    run.applyRow(r);
    if (!finiteState(m, d)) {
      if (out.non_finite++ == 0) out.first_non_finite = t;
      continue;
    }
    writeKey(m, d, uniqueKeyName(t, &names), t, &xml);
    ++out.keys;
  }
  xml << "  </keyframe>\n</mujoco>\n";
  out.xml = xml.str();
  return out;
}

}  // namespace vmsim::app
