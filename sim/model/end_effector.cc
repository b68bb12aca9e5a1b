#include "sim/model/end_effector.h"

#include "core/config/config_error.h"
#include "core/config/config_schema.h"
#include "core/io/number_format.h"
#include "sim/model/kinematic_chain.h"
#include "sim/model/mujoco_model.h"

namespace vmsim {

namespace {

// Hinge and slide joints on the path from the world to body b.
size_t chainLength(const mjModel* m, int b) { return chainJoints(m, 0, b).size(); }

std::string joints(size_t n) { return std::to_string(n) + (n == 1 ? " joint" : " joints"); }

std::string siteName(const mjModel* m, int s) {
  const char* n = mj_id2name(m, mjOBJ_SITE, s);
  return n && *n ? n : "site" + std::to_string(s);
}

}  // namespace

DefaultEndEffector defaultEndEffector(const mjModel* m) {
  DefaultEndEffector d;
  d.site = mj_name2id(m, mjOBJ_SITE, "ee");
  if (d.site >= 0) {
    d.body = m->site_bodyid[d.site];
    return d;
  }
  size_t best = 0;
  for (int s = 0; s < m->nsite; ++s) {
    const size_t n = chainLength(m, m->site_bodyid[s]);
    if (d.site < 0 || n > best) {
      d.site = s;
      best = n;
    }
  }
  if (d.site >= 0) {
    d.body = m->site_bodyid[d.site];
    d.rule = "no site 'ee'; the site at the end of the longest chain (" + joints(best) + ")";
    return d;
  }
  for (int b = 1; b < m->nbody; ++b) {
    const size_t n = chainLength(m, b);
    if (d.body < 0 || n >= best) {
      d.body = b;
      best = n;
    }
  }
  if (d.body > 0) d.rule = "no sites; the body at the end of the longest chain (" + joints(best) + ")";
  return d;
}

EndEffector::EndEffector(const mjModel* m, const EndEffectorSpec& s) {
  if (s.body.empty() && !s.site_given && s.offset.squaredNorm() == 0 && mj_name2id(m, mjOBJ_SITE, "ee") < 0) {
    const DefaultEndEffector d = defaultEndEffector(m);
    if (d.site >= 0 || d.body > 0) {
      site_ = d.site;
      body_ = d.body;
      description_ = (d.site >= 0 ? "site '" + siteName(m, d.site) + "'" : "body '" + bodyName(m, d.body) + "'") +
                     " (default: " + d.rule + ")";
      return;
    }
  }
  if (!s.body.empty()) {
    if (s.site_given)
      throw KeyError("model.body",
                     "give either model.site (a site) or model.body (a body, with model.offset), not both");
    body_ = mj_name2id(m, mjOBJ_BODY, s.body.c_str());
    if (body_ <= 0) {
      throw KeyError("model.body", "body '" + clipForMessage(s.body) + "' not found" +
                                       (body_ == 0 ? " (the world cannot be the end effector)" : "") +
                                       "; bodies are: " + objectNamesNear(m, mjOBJ_BODY, s.body));
    }
    offset_ = s.offset;
    description_ = "body '" + s.body + "'";
    if (offset_.squaredNorm() > 0) {
      description_ += " + [" + formatNumber(offset_.x()) + " " + formatNumber(offset_.y()) + " " +
                      formatNumber(offset_.z()) + "] m";
    }
    return;
  }
  if (s.offset.squaredNorm() > 0)
    throw KeyError("model.offset", "an offset needs model.body (a site has its own position)");
  site_ = mj_name2id(m, mjOBJ_SITE, s.site.c_str());
  if (site_ < 0) {
    std::string what =
        "site '" + clipForMessage(s.site) + "' not found; sites are: " + objectNamesNear(m, mjOBJ_SITE, s.site);
    what += m->nsite == 0
                ? ". The model has no sites (a URDF has none): set model.body to the end-effector body (a link), "
                  "optionally with model.offset [x, y, z] m in its frame; bodies are: " +
                      objectNames(m, mjOBJ_BODY)
                : "; or set model.body (with model.offset) for a point of a body";
    throw KeyError("model.site", what);
  }
  body_ = m->site_bodyid[site_];
  description_ = "site '" + s.site + "'";
}

Frame EndEffector::frame(const mjData* d) const {
  Frame f;
  const mjtNum* p = site_ >= 0 ? d->site_xpos + 3 * site_ : d->xpos + 3 * body_;
  const mjtNum* R = site_ >= 0 ? d->site_xmat + 9 * site_ : d->xmat + 9 * body_;  // row-major
  f.R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R);
  f.p = Eigen::Vector3d(p[0], p[1], p[2]);
  if (site_ < 0) f.p += f.R * offset_;
  return f;
}

void EndEffector::jacobian(const mjModel* m, mjData* d, mjtNum* jacp, mjtNum* jacr) const {
  if (site_ >= 0) {
    mj_jacSite(m, d, jacp, jacr, site_);
    return;
  }
  const Eigen::Vector3d p = frame(d).p;
  mjtNum point[3] = {p.x(), p.y(), p.z()};
  mj_jac(m, d, jacp, jacr, point, body_);
}

}  // namespace vmsim
