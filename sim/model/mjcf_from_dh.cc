#include "sim/model/mjcf_from_dh.h"

#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

#include "core/io/number_format.h"

namespace vmsim {
namespace {

// `text` as the value of a double-quoted XML attribute.
std::string xmlAttribute(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string num(double v) { return formatNumber(std::abs(v) < 1e-15 ? 0.0 : v); }
std::string vec(const Eigen::Vector3d& p) { return num(p.x()) + " " + num(p.y()) + " " + num(p.z()); }
std::string quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

// Bodies of a modified-DH table: body i+1 = frame i+1, holding joint i+1; a capsule from each
// body's origin to the next one.
std::string modifiedDhBodies(const std::vector<DhRow>& rows, const DhMjcfOptions& o) {
  std::ostringstream x;
  const std::string mat = "\" density=\"" + num(o.density) + "\"";
  // Frame 0 is the world frame lifted by base_height; body link1 sits directly in the world
  // body (no extra base body: the chain nests as deep as a standard-DH one, kMaxDhRows).
  std::string in = "  ";
  for (size_t i = 0; i < rows.size(); ++i) {
    const DhRow& r = rows[i];
    const Eigen::Isometry3d A = modifiedDhTransform(r.a, r.alpha, r.d, r.theta);
    const Eigen::Vector3d p =
        A.translation() + (i == 0 ? Eigen::Vector3d(0, 0, o.base_height) : Eigen::Vector3d::Zero());
    if (A.translation().norm() > 1e-9) {
      x << in << "  <geom type=\"capsule\" fromto=\"" << (i == 0 ? vec(Eigen::Vector3d(0, 0, o.base_height)) : "0 0 0")
        << " " << vec(p) << "\" size=\"" << num(o.link_radius) << "\" material=\"link" << mat << "/>\n";
    }
    in += "  ";
    const std::string name = r.name.empty() ? "joint" + std::to_string(i + 1) : r.name;
    x << in << "<body name=\"link" << i + 1 << "\" pos=\"" << vec(p) << "\" quat=\"" << quat(A.linear()) << "\">\n";
    x << in << "  <joint name=\"" << xmlAttribute(name) << "\" type=\""
      << (r.type == JointType::Revolute ? "hinge" : "slide")
      << "\" axis=\"0 0 1\" armature=\"0.01\" damping=\"0.1\"/>\n";
    x << in << "  <geom type=\"sphere\" size=\"" << num(1.4 * o.link_radius) << "\" material=\"joint" << mat << "/>\n";
  }
  x << in << "  <site name=\"ee\" size=\".02\" rgba=\"0.1 0.9 0.1 1\"/>\n";
  for (size_t i = rows.size(); i > 0; --i) x << std::string(2 + 2 * i, ' ') << "</body>\n";
  return x.str();
}

}  // namespace

std::string mjcfFromDh(const std::vector<DhRow>& rows, const DhMjcfOptions& o) {
  std::ostringstream x;
  const auto f = [](double v) { return formatNumber(std::abs(v) < 1e-15 ? 0.0 : v); };
  x << "<mujoco model=\"" << xmlAttribute(o.model_name) << "\">\n"
    << "  <compiler angle=\"radian\"/>\n"
    << "  <default><geom contype=\"0\" conaffinity=\"0\"/></default>\n"
    << "  <option timestep=\"0.002\" integrator=\"Euler\"/>\n"
    << "  <visual><global offwidth=\"1280\" offheight=\"720\"/><quality shadowsize=\"2048\"/></visual>\n"
    << "  <asset>\n"
    << "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\".2 .3 .4\" rgb2=\".1 .15 .2\" width=\"512\" "
       "height=\"512\"/>\n"
    << "    <material name=\"grid\" texture=\"grid\" texrepeat=\"8 8\" reflectance=\".1\"/>\n"
    << "    <material name=\"link\" rgba=\".85 .55 .15 1\"/>\n"
    << "    <material name=\"joint\" rgba=\".25 .25 .3 1\"/>\n"
    << "  </asset>\n"
    << "  <worldbody>\n"
    << "    <light pos=\"0 0 4\" dir=\"0 0 -1\" directional=\"true\"/>\n"
    << "    <geom name=\"floor\" type=\"plane\" pos=\"0 0 " << f(o.base_height - 0.06)
    << "\" size=\"4 4 .05\" material=\"grid\" contype=\"0\" conaffinity=\"0\"/>\n"
    << "    <geom name=\"pedestal\" type=\"cylinder\" pos=\"0 0 " << f(o.base_height - 0.04)
    << "\" size=\".08 .02\" material=\"joint\" contype=\"0\" conaffinity=\"0\"/>\n"
    << "    <camera name=\"overview\" pos=\"2.2 -2.2 1.8\" xyaxes=\"1 1 0 -0.35 0.35 0.87\"/>\n"
    << "    <body name=\"target\" mocap=\"true\" pos=\"0 0 0\">\n"
    << "      <geom type=\"sphere\" size=\".025\" rgba=\"1 0.1 0.1 0.8\" contype=\"0\" conaffinity=\"0\"/>\n"
    << "    </body>\n";
  std::string indent = "    ";
  if (o.convention == DhConvention::Modified) {
    x << modifiedDhBodies(rows, o) << "  </worldbody>\n</mujoco>\n";
    return x.str();
  }
  x << indent << "<body name=\"link1\" pos=\"0 0 " << f(o.base_height) << "\">\n";
  for (size_t i = 0; i < rows.size(); ++i) {
    const DhRow& r = rows[i];
    const std::string in = indent + std::string(2 * (i + 1), ' ');
    const std::string name = r.name.empty() ? "joint" + std::to_string(i + 1) : r.name;
    // Joint i+1 acts along z of frame i (this body's frame). Offsets of the DH row are in
    // the fixed part of the transform to the next body (q = 0).
    x << in << "<joint name=\"" << xmlAttribute(name) << "\" type=\""
      << (r.type == JointType::Revolute ? "hinge" : "slide") << "\" axis=\"0 0 1\" armature=\"0.01\" damping=\"0.1\"";
    if (r.limited()) x << " limited=\"true\" range=\"" << f(r.lo) << " " << f(r.hi) << "\"";
    x << "/>\n";
    const Eigen::Isometry3d A = dhTransform(r.d, r.theta, r.a, r.alpha);
    const Eigen::Vector3d p = A.translation();
    const Eigen::Quaterniond q(A.linear());
    x << in << "<geom type=\"sphere\" size=\"" << f(1.4 * o.link_radius) << "\" material=\"joint\" density=\""
      << f(o.density) << "\"/>\n";
    if (p.norm() > 1e-9) {
      x << in << "<geom type=\"capsule\" fromto=\"0 0 0 " << f(p.x()) << " " << f(p.y()) << " " << f(p.z())
        << "\" size=\"" << f(o.link_radius) << "\" material=\"link\" density=\"" << f(o.density) << "\"/>\n";
    }
    if (i + 1 < rows.size()) {
      x << in << "<body name=\"link" << i + 2 << "\" pos=\"" << f(p.x()) << " " << f(p.y()) << " " << f(p.z())
        << "\" quat=\"" << f(q.w()) << " " << f(q.x()) << " " << f(q.y()) << " " << f(q.z()) << "\">\n";
    } else {
      x << in << "<site name=\"ee\" pos=\"" << f(p.x()) << " " << f(p.y()) << " " << f(p.z()) << "\" quat=\""
        << f(q.w()) << " " << f(q.x()) << " " << f(q.y()) << " " << f(q.z())
        << "\" size=\".02\" rgba=\"0.1 0.9 0.1 1\"/>\n";
    }
  }
  for (size_t i = rows.size(); i > 0; --i) x << indent << std::string(2 * (i - 1), ' ') << "</body>\n";
  x << "  </worldbody>\n</mujoco>\n";
  return x.str();
}

}  // namespace vmsim
