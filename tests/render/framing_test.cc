// The free camera of a render frames the robot over the whole run: for every shipped config
// and for user-style models (a Menagerie-style MJCF with default classes, a ROS-style URDF),
// each geom's world AABB, at every tick of the run, projects inside the frame with a 5% margin.
// The projection is MuJoCo's own GL camera (mjv_updateScene) as a pinhole, not fitCamera().
#include "render/framing.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/config/config.h"
#include "render/render_observer.h"
#include "sim/experiment.h"
#include "sim/plant.h"
#include "tests/render/render_test_support.h"
#include "tests/repo_path.h"

namespace vmsim::render {
namespace {

namespace fs = std::filesystem;
using vmsim::testing::repoPath;

constexpr int kWidth = 480;
constexpr int kHeight = 360;

// Every state of a run: qpos, mocap_pos, mocap_quat, at the start and at each tick.
class StateRecorder : public RunObserver {
 public:
  void onStart(const Plant& plant, const Config&) override { record(plant); }
  void onTick(const Plant& plant, const TickRecord&) override { record(plant); }
  std::vector<std::vector<mjtNum>> states;

 private:
  void record(const Plant& plant) {
    const mjModel* m = plant.model();
    const mjData* d = plant.data();
    std::vector<mjtNum> s(d->qpos, d->qpos + m->nq);
    s.insert(s.end(), d->mocap_pos, d->mocap_pos + 3 * m->nmocap);
    s.insert(s.end(), d->mocap_quat, d->mocap_quat + 4 * m->nmocap);
    states.push_back(std::move(s));
  }
};

void setState(const mjModel* m, const std::vector<mjtNum>& s, mjData* d) {
  std::copy(s.begin(), s.begin() + m->nq, d->qpos);
  std::copy(s.begin() + m->nq, s.begin() + m->nq + 3 * m->nmocap, d->mocap_pos);
  std::copy(s.begin() + m->nq + 3 * m->nmocap, s.end(), d->mocap_quat);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_camlight(m, d);
}

// Points on the surface of geom g (world frame) whose AABB is the geom's: box corners, the
// rims of cylinders and capsule caps, the mesh's vertices, a sphere's poles on each axis.
std::vector<Eigen::Vector3d> extremePoints(const mjModel* m, const mjData* d, int g) {
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * g);
  const Eigen::Vector3d c(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
  const mjtNum* s = m->geom_size + 3 * g;
  std::vector<Eigen::Vector3d> local;
  const int type = m->geom_type[g];
  if (type == mjGEOM_BOX || type == mjGEOM_ELLIPSOID) {
    for (int k = 0; k < 8; ++k)
      local.emplace_back((k & 1 ? 1 : -1) * s[0], (k & 2 ? 1 : -1) * s[1], (k & 4 ? 1 : -1) * s[2]);
  } else if (type == mjGEOM_CYLINDER || type == mjGEOM_CAPSULE) {
    for (int k = 0; k < 72; ++k) {
      const double a = 2 * M_PI * k / 72;
      for (const double z : {-s[1], s[1]}) local.emplace_back(s[0] * std::cos(a), s[0] * std::sin(a), z);
    }
  } else if (type == mjGEOM_MESH) {
    const int mesh = m->geom_dataid[g];
    const float* v = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
    for (int i = 0; i < m->mesh_vertnum[mesh]; ++i) local.emplace_back(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  }
  std::vector<Eigen::Vector3d> world;
  for (const Eigen::Vector3d& p : local) world.push_back(c + R * p);
  // balls: sphere itself, a capsule's caps at its rim points
  const double ball = type == mjGEOM_SPHERE ? s[0] : (type == mjGEOM_CAPSULE ? s[0] : 0.0);
  if (type == mjGEOM_SPHERE) world.push_back(c);
  if (ball > 0) {
    const std::vector<Eigen::Vector3d> centers =
        type == mjGEOM_SPHERE ? world : std::vector<Eigen::Vector3d>{c - s[1] * R.col(2), c + s[1] * R.col(2)};
    for (const Eigen::Vector3d& q : centers) {
      for (int a = 0; a < 3; ++a) {
        for (const double sign : {-1.0, 1.0}) world.push_back(q + sign * ball * Eigen::Vector3d::Unit(a));
      }
    }
  }
  return world;
}

// The 8 corners of the world AABB of geom g, from its extreme points.
std::vector<Eigen::Vector3d> aabbCorners(const mjModel* m, const mjData* d, int g) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const Eigen::Vector3d& p : extremePoints(m, d, g)) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  std::vector<Eigen::Vector3d> corners;
  for (int k = 0; k < 8; ++k)
    corners.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
  return corners;
}

// The largest |coordinate| of any geom AABB corner over the states in the frame's normalized
// coordinates (-1 .. 1 across the frame), through MuJoCo's GL camera for `cam`; 1e9 behind it.
double worstProjection(const mjModel* m, const mjvCamera& cam, int skip_body,
                       const std::vector<std::vector<mjtNum>>& states, std::string* where) {
  mjData* d = mj_makeData(m);
  mjvScene scn;
  mjv_defaultScene(&scn);
  mjv_makeScene(m, &scn, 2 * m->ngeom + 100);
  mjvOption opt;
  mjv_defaultOption(&opt);
  mjvPerturb pert;
  mjv_defaultPerturb(&pert);
  mjvCamera c = cam;
  double worst = 0.0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    setState(m, states[i], d);
    mjv_updateScene(m, d, &opt, &pert, &c, mjCAT_ALL, &scn);
    const mjvGLCamera gl = mjv_averageCamera(scn.camera, scn.camera + 1);
    const Eigen::Vector3d pos(gl.pos[0], gl.pos[1], gl.pos[2]), fwd(gl.forward[0], gl.forward[1], gl.forward[2]),
        up(gl.up[0], gl.up[1], gl.up[2]);
    const double tan_v = gl.frustum_top / gl.frustum_near;
    const double tan_h = tan_v * kWidth / kHeight;
    for (int g = 0; g < m->ngeom; ++g) {
      const int b = m->geom_bodyid[g];
      if (b == 0 || b == skip_body || m->geom_type[g] == mjGEOM_PLANE) continue;
      for (const Eigen::Vector3d& p : aabbCorners(m, d, g)) {
        const Eigen::Vector3d v = p - pos;
        const double depth = v.dot(fwd);
        const double ndc = depth <= 0 ? 1e9
                                      : std::max(std::abs(v.dot(fwd.cross(up))) / (depth * tan_h),
                                                 std::abs(v.dot(up)) / (depth * tan_v));
        if (ndc > worst) {
          worst = ndc;
          const char* name = mj_id2name(m, mjOBJ_BODY, b);
          *where = "body '" + std::string(name ? name : "?") + "' at state " + std::to_string(i);
        }
      }
    }
  }
  mjv_freeScene(&scn);
  mj_deleteData(d);
  return worst;
}

// Runs `config`, collecting RunFraming's box and every state; returns the worst projection of
// the free camera a render of the run uses.
double worstOverTheRun(const Config& config, std::string* where) {
  RunFraming framing;
  StateRecorder states;
  RunOptions options;
  options.observers = {&framing, &states};
  const RunResult r = runExperiment(config, options);
  EXPECT_EQ(r.status, RunStatus::Ok);
  Plant plant(config);  // at the initial pose, as the render's onStart sees it
  plant.refreshKinematics();
  const mjvCamera cam = runFreeCamera(plant, config, double(kWidth) / kHeight, &framing.box());
  return worstProjection(plant.model(), cam, targetBody(plant), states.states, where);
}

TEST(Framing, EveryShippedConfigKeepsTheRobotInTheFrameOverTheWholeRun) {
  int configs = 0;
  for (const auto& e : fs::directory_iterator(repoPath("configs"))) {
    if (e.path().extension() != ".yaml") continue;
    const Config config = loadConfigFile(e.path().string());
    std::string where;
    const double worst = worstOverTheRun(config, &where);
    EXPECT_LT(worst, 0.95) << e.path().filename().string() << ": " << where;
    ++configs;
  }
  EXPECT_GE(configs, 30);
}

// A model as users bring them: default classes (visual / collision groups, a mesh-free
// Menagerie layout), a base on a mount, no floor, and the run's config beside it.
const char* kMenagerieXml = R"(<mujoco model="user_arm">
  <compiler angle="radian" autolimits="true"/>
  <default>
    <default class="user_arm">
      <joint damping="1" axis="0 1 0"/>
      <default class="visual"><geom contype="0" conaffinity="0" group="2" rgba=".9 .9 .95 1"/></default>
      <default class="collision"><geom group="3"/></default>
    </default>
  </default>
  <worldbody>
    <body name="base" pos="0.3 -0.2 0.1" childclass="user_arm">
      <geom class="visual" type="cylinder" size="0.09 0.06"/>
      <geom class="collision" type="cylinder" size="0.1 0.06"/>
      <body name="link1" pos="0 0 0.06">
        <joint name="j1" axis="0 0 1" range="-3 3"/>
        <geom class="visual" type="capsule" fromto="0 0 0 0 0 0.35" size="0.05"/>
        <body name="link2" pos="0 0 0.35">
          <joint name="j2" range="-2 2"/>
          <geom class="visual" type="box" pos="0.2 0 0" size="0.2 0.04 0.04"/>
          <body name="link3" pos="0.4 0 0">
            <joint name="j3" range="-2.5 2.5"/>
            <geom class="visual" type="capsule" fromto="0 0 0 0.3 0 0" size="0.035"/>
            <site name="tool" pos="0.3 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
)";

const char* kRosUrdf = R"(<?xml version="1.0"?>
<robot name="ros_arm">
  <material name="blue"><color rgba="0.1 0.2 0.8 1"/></material>
  <link name="world"/>
  <joint name="mount" type="fixed"><parent link="world"/><child link="base_link"/><origin xyz="-0.2 0.3 0"/></joint>
  <link name="base_link">
    <inertial><mass value="2"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.1" length="0.1"/></geometry></collision>
    <visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.1" length="0.1"/></geometry><material name="blue"/></visual>
  </link>
  <link name="upper">
    <inertial><origin xyz="0 0 0.2"/><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.2"/><geometry><box size="0.06 0.06 0.4"/></geometry><material name="orange"><color rgba="1 0.5 0 1"/></material></visual>
    <collision><origin xyz="0 0 0.2"/><geometry><box size="0.06 0.06 0.4"/></geometry></collision>
  </link>
  <link name="fore">
    <inertial><origin xyz="0.15 0 0"/><mass value="0.5"/><inertia ixx="0.001" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0.15 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.03" length="0.3"/></geometry><material name="blue"/></visual>
  </link>
  <link name="tool"/>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="upper"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="10" velocity="2"/></joint>
  <joint name="j2" type="revolute"><parent link="upper"/><child link="fore"/><origin xyz="0 0 0.4"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="10" velocity="2"/></joint>
  <joint name="tool_joint" type="fixed"><parent link="fore"/><child link="tool"/><origin xyz="0.3 0 0"/></joint>
</robot>
)";

TEST(Framing, UserMjcfWithDefaultClassesAndRosUrdfStayInTheFrame) {
  const std::string dir = testing::makeTempDir();
  std::ofstream(dir + "/user_arm.xml") << kMenagerieXml;
  std::ofstream(dir + "/ros_arm.urdf") << kRosUrdf;
  const std::string task =
      "sim:\n  mode: kinematic\n  duration: 4\ntask:\n  space: position\ncontroller:\n  method: dls\n  gain: 3\n"
      "target:\n  path: circle\n  radius: 0.15\n  period: 4\n";
  const std::vector<std::pair<std::string, std::string>> models = {
      {"model:\n  mjcf: user_arm.xml\n  site: tool\n  q0: [0.3, 0.6, 1.0]\n", "  point: [0.7, -0.1, 0.4]\n"},
      {"model:\n  urdf: ros_arm.urdf\n  body: tool\n  q0: [0.5, 0.8]\n", "  point: [0.0, 0.5, 0.45]\n"}};
  for (const auto& [model, point] : models) {
    const std::string yaml = model + task + point;
    const Config config = loadConfigString(yaml, "user.yaml", dir);
    std::string where;
    EXPECT_LT(worstOverTheRun(config, &where), 0.95) << model << where;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vmsim::render
