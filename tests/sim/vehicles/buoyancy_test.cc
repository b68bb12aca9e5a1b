// Buoyancy (sim/vehicles/buoyancy.h) and MuJoCo's drag on the shipped UVMS model.
#include "sim/vehicles/buoyancy.h"

#include <cmath>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace vmsim
