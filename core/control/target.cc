#include "core/control/target.h"

#include <cmath>

#include "core/expects.h"
#include "core/kinematics/rotation.h"

namespace vmsim {

bool periodic(TargetPath path) { return path == TargetPath::Circle || path == TargetPath::Figure8; }

bool alwaysMoves(const TargetSpec& spec) {
  return periodic(spec.path) || (spec.path == TargetPath::Line && spec.velocity.norm() >= 1e-12);
}

Target::Target(const TargetSpec& spec) : spec_(spec) {
  VMSIM_EXPECTS(spec_.normal.norm() >= 1e-12, "a non-zero target normal");
  n_ = spec_.normal.normalized();
  // u: any unit vector orthogonal to n (world x projected, else world y).
  Eigen::Vector3d seed = std::abs(n_.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  u_ = (seed - seed.dot(n_) * n_).normalized();
  v_ = n_.cross(u_);
  VMSIM_EXPECTS(!periodic(spec_.path) || spec_.period > 0, "a periodic path's period > 0");
  if (spec_.path == TargetPath::Waypoints) {
    VMSIM_EXPECTS(!spec_.waypoints.empty(), "a waypoints path of at least one waypoint");
    for (size_t i = 1; i < spec_.waypoints.size(); ++i) {
      VMSIM_EXPECTS(spec_.waypoints[i].t > spec_.waypoints[i - 1].t, "waypoint times increasing strictly");
    }
  }
  VMSIM_EXPECTS(spec_.orientation != OrientationMode::Follow || alwaysMoves(spec_),
                "orientation follow on a path that always moves");
  R_offset_ = rotationFromRpy(spec_.rpy.x(), spec_.rpy.y(), spec_.rpy.z());
}

void Target::position(double t, TargetState* s) const {
  const TargetSpec& k = spec_;
  const double w = 2.0 * M_PI / k.period;
  switch (k.path) {
    case TargetPath::Static: s->p = k.point; break;
    case TargetPath::Line:
      s->p = k.point + k.velocity * t;
      s->v = k.velocity;
      break;
    case TargetPath::Circle: {
      // p = c + r (cos(wt+phi) u + sin(wt+phi) v)
      const double ph = w * t + k.phase;
      const Eigen::Vector3d radial = std::cos(ph) * u_ + std::sin(ph) * v_;
      const Eigen::Vector3d tangent = -std::sin(ph) * u_ + std::cos(ph) * v_;
      s->p = k.point + k.radius * radial;
      s->v = k.radius * w * tangent;
      s->a = -k.radius * w * w * radial;
      break;
    }
    case TargetPath::Figure8: {
      // Lissajous 1:2: p = c + A_u sin(wt+phi) u + A_v sin(2(wt+phi)) / 2 v
      const double ph = w * t + k.phase;
      const double Au = k.amplitude.x(), Av = k.amplitude.y();
      s->p = k.point + Au * std::sin(ph) * u_ + 0.5 * Av * std::sin(2 * ph) * v_;
      s->v = Au * w * std::cos(ph) * u_ + Av * w * std::cos(2 * ph) * v_;
      s->a = -Au * w * w * std::sin(ph) * u_ - 2.0 * Av * w * w * std::sin(2 * ph) * v_;
      break;
    }
    case TargetPath::Waypoints: {
      const auto& W = k.waypoints;
      if (t <= W.front().t) {
        s->p = W.front().p;
      } else if (t >= W.back().t) {
        s->p = W.back().p;
      } else {
        size_t i = 1;
        while (W[i].t < t) ++i;
        const double dt = W[i].t - W[i - 1].t;
        s->v = (W[i].p - W[i - 1].p) / dt;
        s->p = W[i - 1].p + s->v * (t - W[i - 1].t);
      }
      break;
    }
  }
}

TargetState Target::at(double t) const {
  TargetState s;
  position(t, &s);
  if (spec_.orientation == OrientationMode::Fixed) {
    s.R = R_offset_;
    return s;
  }
  // Follow: x along the velocity, z along the plane normal (or any normal for a line).
  const Eigen::Vector3d x = s.v.normalized();
  Eigen::Vector3d z = (n_ - n_.dot(x) * x);
  if (z.norm() < 1e-9) z = (u_ - u_.dot(x) * x);
  z.normalize();
  Eigen::Matrix3d R_path;
  R_path << x, z.cross(x), z;
  s.R = R_path * R_offset_;
  // Angular velocity of the tangent frame of a plane curve: w = (v x a) / |v|^2.
  s.w = s.v.cross(s.a) / s.v.squaredNorm();
  return s;
}

}  // namespace vmsim
