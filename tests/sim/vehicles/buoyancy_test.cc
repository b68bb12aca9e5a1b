// Buoyancy (sim/vehicles/buoyancy.h) and MuJoCo's drag on the shipped UVMS model.
#include "sim/vehicles/buoyancy.h"

#include <cmath>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "tests/sim/model/model_test_support.h"
#include "tests/sim/vehicle_test_support.h"

namespace vmsim {
namespace {

using testing::shippedConfig;

double totalWeight(const mjModel* m) {
  double mass = 0;
  for (int b = 0; b < m->nbody; ++b) mass += m->body_mass[b];
  return mass * std::abs(m->opt.gravity[2]);
}

// The hull is one solid box 1.0 x 0.6 x 0.4 m: its equivalent inertia box is that box.
TEST(Buoyancy, InertiaBoxVolumeOfASolidBoxIsTheBox) {
  Plant plant(shippedConfig("uvms_kinematic.yaml"));
  const int hull = mj_name2id(plant.model(), mjOBJ_BODY, "vehicle");
  EXPECT_NEAR(inertiaBoxVolume(plant.model(), hull), 1.0 * 0.6 * 0.4, 1e-12);
}

// Every body of uvms.xml is one box of density 1000 (visual geoms have no mass), so the
// buoyancy rho V g equals the weight: neutral to rounding. Gravity is on.
TEST(Buoyancy, UvmsIsNeutrallyBuoyant) {
  Plant plant(shippedConfig("uvms_kinematic.yaml"));
  const mjModel* m = plant.model();
  ASSERT_DOUBLE_EQ(m->opt.density, 1000.0);
  ASSERT_LT(m->opt.gravity[2], -9.0);
  mjData* d = plant.data();
  double lift = 0;
  for (int b = 0; b < m->nbody; ++b) lift += d->xfrc_applied[6 * b + 2];
  EXPECT_NEAR(lift, totalWeight(m), 1e-9 * totalWeight(m));
}

// At rest with no thrust the vehicle stays put for 2 s (neutral, buoyancy at the COM).
// Without the buoyancy forces the same model sinks: drag limits the fall to a terminal
// speed sqrt(2 m g / (rho A)) ~ 2.8 m/s, so it falls well over 1 m in 2 s.
TEST(Buoyancy, AtRestItHoversAndWithoutBuoyancyItSinks) {
  Plant plant(shippedConfig("uvms_dynamic.yaml"));
  const mjModel* m = plant.model();
  mjData* d = plant.data();
  const double z0 = plant.vehicle()->position(d).z();
  for (int i = 0; i < 1000; ++i) mj_step(m, d);
  EXPECT_NEAR(plant.vehicle()->position(d).z(), z0, 1e-6);

  Plant sinking(shippedConfig("uvms_dynamic.yaml"));
  mjData* ds = sinking.data();
  std::fill(ds->xfrc_applied, ds->xfrc_applied + 6 * m->nbody, 0.0);
  for (int i = 0; i < 1000; ++i) mj_step(sinking.model(), ds);
  EXPECT_LT(sinking.vehicle()->position(ds).z(), z0 - 1.0);
}

// Drag: a surge of 0.5 m/s with no thrust decays by MuJoCo's quadratic inertia-box drag
// F = 1/2 rho A u^2 with A = 0.6 x 0.4 m^2 (hull face), m = 244.4 kg (no added mass):
// u(t) = u0 / (1 + k u0 t), k = rho A / (2 m). The arm's own drag (~5% more area) and the
// viscous term are left out, so the prediction holds to ~5%.
TEST(Buoyancy, SurgeDecaysByQuadraticDrag) {
  Plant plant(shippedConfig("uvms_dynamic.yaml"));
  const mjModel* m = plant.model();
  mjData* d = plant.data();
  const int a = plant.vehicle()->freeDofAdr();
  d->qvel[a] = 0.5;
  for (int i = 0; i < 1500; ++i) mj_step(m, d);  // 3 s
  double mass = 0;
  for (int b = 0; b < m->nbody; ++b) mass += m->body_mass[b];
  const double k = 1000.0 * 0.6 * 0.4 / (2.0 * mass);
  const double predicted = 0.5 / (1.0 + k * 0.5 * 3.0);
  EXPECT_NEAR(d->qvel[a], predicted, 0.05 * predicted);
  EXPECT_LT(d->qvel[a], 0.9 * 0.5);  // drag clearly acts
}

// A bare hull: one solid box 0.6 x 0.4 x 0.3 m of the water's density (72 kg, neutral), COM
// at its origin, in water with no viscosity (drag only from the quadratic inertia-box terms).
const char* kBareHull = R"(<mujoco model="bare_hull">
  <option density="1000" viscosity="0" timestep="0.002"/>
  <worldbody>
    <body name="hull" pos="0 0 -2">
      <freejoint/>
      <geom type="box" size="0.3 0.2 0.15" density="1000"/>
    </body>
  </worldbody>
</mujoco>)";

struct BareHull {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  int body = -1;
  explicit BareHull(const std::string& name) {
    char err[512] = "";
    m = mj_loadXML(testing::writeModelFile(name, kBareHull).c_str(), nullptr, err, sizeof(err));
    EXPECT_NE(m, nullptr) << err;
    d = mj_makeData(m);
    body = mj_name2id(m, mjOBJ_BODY, "hull");
    applyBuoyancy(m, d);
  }
  ~BareHull() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  void setAttitude(double roll, double pitch) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
    d->qpos[3] = q.w();
    d->qpos[4] = q.x();
    d->qpos[5] = q.y();
    d->qpos[6] = q.z();
    mj_kinematics(m, d);
    mj_comPos(m, d);
  }
  // Uncontrolled: the plant's order, mj_step1, the hull's buoyancy for this pose, mj_step2.
  void step(const HullBuoyancy& h) {
    mj_step1(m, d);
    applyHullBuoyancy(h, d);
    mj_step2(m, d);
  }
  double roll() const {
    const Eigen::Matrix3d R = Eigen::Quaterniond(d->qpos[3], d->qpos[4], d->qpos[5], d->qpos[6]).toRotationMatrix();
    return std::atan2(R(2, 1), R(2, 2));
  }
};

// The center of buoyancy GM = 0.05 m above the COM: rolled by phi (or pitched by theta) the
// hull feels naval architecture's righting moment rho g V GM sin(phi) about the roll axis
// (the world x axis), opposing the tilt. Combined tilts: the generalized force MuJoCo derives
// from the force and torque at the COM (mj_applyFT) equals that of the force rho g V e_z
// applied at the center of buoyancy itself.
TEST(Buoyancy, CenterAboveTheComGivesTheRightingMomentOfNavalArchitecture) {
  BareHull hull("hull.xml");
  const double V = 0.6 * 0.4 * 0.3, GM = 0.05, F = 1000.0 * 9.81 * V;
  const HullBuoyancy h = hullBuoyancy(hull.m, hull.body, 0.0, {0, 0, GM});
  EXPECT_NEAR(h.force, F, 1e-9 * F);  // volume 0: the model's own (neutral) volume
  for (double phi : {0.05, 0.2, -0.5, 1.2}) {
    hull.setAttitude(phi, 0);
    applyHullBuoyancy(h, hull.d);
    const double* t = hull.d->xfrc_applied + 6 * hull.body + 3;
    EXPECT_NEAR(t[0], -F * GM * std::sin(phi), 1e-9 * F * GM) << phi;
    EXPECT_NEAR(std::hypot(t[1], t[2]), 0.0, 1e-12) << phi;
    hull.setAttitude(0, phi);
    applyHullBuoyancy(h, hull.d);
    EXPECT_NEAR(t[1], -F * GM * std::sin(phi), 1e-9 * F * GM) << phi;
    EXPECT_NEAR(std::hypot(t[0], t[2]), 0.0, 1e-12) << phi;
  }
  const HullBuoyancy off = hullBuoyancy(hull.m, hull.body, 0.08, {0.04, -0.03, 0.06});
  hull.setAttitude(0.4, -0.3);
  applyHullBuoyancy(off, hull.d);
  const mjModel* m = hull.m;
  std::vector<mjtNum> at_com(static_cast<size_t>(m->nv)), at_cob(static_cast<size_t>(m->nv));
  mjtNum* x = hull.d->xfrc_applied + 6 * hull.body;
  mj_applyFT(m, hull.d, x, x + 3, hull.d->xipos + 3 * hull.body, hull.body, at_com.data());
  const Eigen::Matrix3d R =
      Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(hull.d->xmat + 9 * hull.body);
  const Eigen::Vector3d p_B =
      Eigen::Map<const Eigen::Vector3d>(hull.d->xpos + 3 * hull.body) + R * Eigen::Vector3d(0.04, -0.03, 0.06);
  mjtNum force[3] = {0, 0, 1000.0 * 9.81 * 0.08}, none[3] = {0, 0, 0};
  mj_applyFT(m, hull.d, force, none, p_B.data(), hull.body, at_cob.data());
  for (int i = 0; i < m->nv; ++i) EXPECT_NEAR(at_com[static_cast<size_t>(i)], at_cob[static_cast<size_t>(i)], 1e-9);
}

// Released at 0.2 rad roll with no control, the hull rolls back and forth about level:
// I phi'' = -rho g V GM sin(phi), small-angle period T0 = 2 pi sqrt((I_xx + A_pp) / (rho g V GM)).
// I_xx = m (0.4^2 + 0.3^2) / 12 = 1.5 kg m^2; A_pp, the added roll inertia, is 0: MuJoCo
// 2.2.2's inertia-box fluid model has no added mass. rho g V GM = 35.3 N m/rad, T0 = 1.2946 s.
// The finite amplitude lengthens it by phi0^2 / 16 (0.25%); the quadratic drag damps the swing.
// The mean of the first four periods (upward zero crossings) is within 1% of T0 (1 + phi0^2/16),
// and the amplitude decays but stays positive. With the center at the COM there is no moment:
// the hull keeps its 0.2 rad.
TEST(Buoyancy, ReleasedRolledHullOscillatesWithTheHydrostaticPeriod) {
  const double V = 0.6 * 0.4 * 0.3, GM = 0.05, mass = 1000.0 * V, I = mass * (0.4 * 0.4 + 0.3 * 0.3) / 12.0;
  const double T0 = 2.0 * M_PI * std::sqrt(I / (1000.0 * 9.81 * V * GM)), phi0 = 0.2;
  for (bool above : {true, false}) {
    BareHull hull(above ? "above.xml" : "at_com.xml");
    const HullBuoyancy h = hullBuoyancy(hull.m, hull.body, 0.0, {0, 0, above ? GM : 0.0});
    hull.setAttitude(phi0, 0);
    std::vector<double> crossings;
    double prev = hull.roll(), lowest = prev, highest_late = 0;
    for (int k = 0; k < 4000; ++k) {  // 8 s
      hull.step(h);
      const double r = hull.roll();
      if (prev < 0 && r >= 0) crossings.push_back(hull.d->time - 0.002 * r / (r - prev));
      lowest = std::min(lowest, r);
      if (hull.d->time > 6) highest_late = std::max(highest_late, r);
      prev = r;
    }
    if (!above) {
      EXPECT_TRUE(crossings.empty());
      EXPECT_NEAR(hull.roll(), phi0, 1e-9);
      continue;
    }
    ASSERT_GE(crossings.size(), 5u);
    const double T = (crossings[4] - crossings[0]) / 4.0;
    EXPECT_NEAR(T, T0 * (1 + phi0 * phi0 / 16), 0.01 * T0) << "T0 = " << T0;
    ::testing::Test::RecordProperty("period_s", std::to_string(T));
    ::testing::Test::RecordProperty("late_peak_rad", std::to_string(highest_late));
    EXPECT_LT(lowest, -0.1);  // it swings through level
    EXPECT_GT(highest_late, 0.01);
    EXPECT_LT(highest_late, phi0);
  }
}

// A neutral hull at rest in a current c = 0.3 m/s along x (mjOption.wind) is carried along by
// the quadratic drag F = 1/2 rho A |c - u| (c - u), A = 0.4 x 0.3 m^2, m = rho V: with
// w = c - u, w' = -k w^2, k = rho A / (2 m) = 1 / (2 * 0.6 m), so u(t) = c - c / (1 + k c t).
// Within 1% of c at t = 1, 2, 4, 8 s (Euler steps of 2 ms); it never overtakes the current.
TEST(Buoyancy, AHullInACurrentAcceleratesTowardsTheCurrentsVelocity) {
  BareHull hull("current.xml");
  hull.m->opt.wind[0] = 0.3;
  const HullBuoyancy h = hullBuoyancy(hull.m, hull.body, 0.0, {});
  const double c = 0.3, k = 1.0 / (2 * 0.6);
  int checked = 0;
  for (int step = 1; step <= 4000; ++step) {
    hull.step(h);
    EXPECT_LE(hull.d->qvel[0], c);
    const double t = hull.d->time;
    if (step == 500 || step == 1000 || step == 2000 || step == 4000) {
      EXPECT_NEAR(hull.d->qvel[0], c - c / (1 + k * c * t), 0.01 * c) << t;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4);
  EXPECT_NEAR(hull.d->qvel[1], 0.0, 1e-9);
  EXPECT_NEAR(hull.d->qvel[2], 0.0, 1e-9);
}

}  // namespace
}  // namespace vmsim
