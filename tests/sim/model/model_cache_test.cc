// The model cache compiles each distinct model once; a copy is the compiled model, byte for
// byte; a plant that starts from buffers another plant handed back starts as a new one.
#include "sim/model/model_cache.h"

#include <cstring>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <mujoco/mjxmacro.h>

#include "sim/experiment.h"
#include "sim/plant.h"
#include "tests/sim/model/model_test_support.h"
#include "tests/sim/sim_test_support.h"

namespace vmsim {
namespace {

using testing::shippedConfig;

TEST(ModelCache, CompilesEachDistinctModelOnce) {
  ModelCache cache;
  const Config a = shippedConfig("default.yaml");
  const Config b = shippedConfig("arm6_dynamic.yaml");  // the same MJCF file
  const Config dh = shippedConfig("scara_dh.yaml");     // a model generated from a DH table
  const auto m1 = cache.get(a);
  const auto m2 = cache.get(b);
  EXPECT_EQ(m1.get(), m2.get());
  EXPECT_EQ(cache.size(), 1u);
  const auto m3 = cache.get(dh);
  EXPECT_NE(m3.get(), m1.get());
  EXPECT_EQ(cache.get(dh).get(), m3.get());
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_EQ(m3->model->njnt, 3);
}

TEST(ModelCache, ConcurrentRequestsShareOneModel) {
  ModelCache cache;
  const Config c = shippedConfig("uvms_kinematic.yaml");
  std::vector<const LoadedModel*> got(4, nullptr);
  std::vector<std::thread> threads;
  for (size_t i = 0; i < got.size(); ++i) threads.emplace_back([&, i] { got[i] = cache.get(c).get(); });
  for (std::thread& t : threads) t.join();
  for (const LoadedModel* m : got) EXPECT_EQ(m, got[0]);
  EXPECT_EQ(cache.size(), 1u);
}

TEST(ModelCache, CopyIsTheFreshlyCompiledModelByteForByte) {
  const Config c = shippedConfig("wheeled_dynamic.yaml");
  const ModelPtr fresh = std::move(loadConfigModel(c).model);
  ModelCache cache;
  const ModelPtr copy = copyModel(cache.get(c)->model.get());
  ASSERT_EQ(copy->nbuffer, fresh->nbuffer);
  EXPECT_EQ(std::memcmp(copy->buffer, fresh->buffer, static_cast<size_t>(fresh->nbuffer)), 0);
  EXPECT_EQ(std::memcmp(&copy->opt, &fresh->opt, sizeof(mjOption)), 0);
}

// A user-style arm that swings into a block on the floor: contacts, a keyframe, default
// classes, motor actuators.
Config blockArmConfig(const std::vector<std::string>& sets = {}) {
  const std::string mjcf = testing::writeModelFile("block_arm.xml", R"(<mujoco model="block_arm">
  <compiler angle="radian"/>
  <option timestep="0.002"/>
  <default>
    <default class="link"><joint type="hinge" damping="0.5" range="-3 3"/><geom type="capsule" size=".04" density="800"/></default>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="3 3 .1"/>
    <geom name="block" type="box" pos=".45 .25 .1" size=".1 .1 .1"/>
    <body name="target" mocap="true" pos=".5 0 .3"><geom type="sphere" size=".02" contype="0" conaffinity="0"/></body>
    <body name="base" pos="0 0 .25">
      <joint name="j1" class="link" axis="0 0 1"/>
      <geom class="link" fromto="0 0 0 .3 0 0"/>
      <body name="forearm" pos=".3 0 0">
        <joint name="j2" class="link" axis="0 1 0"/>
        <geom class="link" fromto="0 0 0 .3 0 0"/>
        <site name="tool" pos=".3 0 0"/>
      </body>
    </body>
  </worldbody>
  <actuator><motor joint="j1" gear="1"/><motor joint="j2" gear="1"/></actuator>
  <keyframe><key name="home" qpos="0.4 0.5"/></keyframe>
</mujoco>
)");
  return testing::inlineConfig("model: {mjcf: " + mjcf +
                                   ", site: tool}\n"
                                   "sim: {mode: dynamic, duration: 1}\ntask: {space: position}\n"
                                   "target: {path: circle, point: [0.45, 0.1, 0.2], radius: 0.1, period: 1}\n",
                               sets);
}

// Every mjData field (MJDATA_POINTERS) and the scalars a run reads, a against b.
void expectSameData(const mjModel* m, const mjData* a, const mjData* b) {
  MJDATA_POINTERS_PREAMBLE(m)
#define X(type, name, nr, nc) \
  EXPECT_EQ(std::memcmp(a->name, b->name, sizeof(type) * static_cast<size_t>(m->nr) * (nc)), 0) << #name;
  MJDATA_POINTERS
#undef X
  EXPECT_EQ(a->time, b->time);
  EXPECT_EQ(a->ncon, b->ncon);
  EXPECT_EQ(a->ne, b->ne);
  EXPECT_EQ(a->nefc, b->nefc);
  EXPECT_EQ(a->pstack, b->pstack);
  EXPECT_EQ(std::memcmp(a->warning, b->warning, sizeof(a->warning)), 0);
  EXPECT_EQ(std::memcmp(a->energy, b->energy, sizeof(a->energy)), 0);
}

// A plant that ran into contacts with another model option and then handed its buffers back:
// the next plant of that model starts from them exactly as a new plant does.
TEST(ModelCache, APlantFromRecycledBuffersStartsAsANewOne) {
  ModelCache cache;
  const Config first = blockArmConfig({"sim.timestep=0.001"});
  const Config next = blockArmConfig();
  const LoadedModel* compiled = cache.get(first).get();
  ASSERT_EQ(cache.get(next).get(), compiled);
  const mjData* used = nullptr;
  {
    Plant plant(first, compiled, &cache);
    plant.mutableModel()->opt.gravity[2] = -3.0;  // a run that changed its model copy
    int contacts = 0;
    for (int s = 0; s < 400; ++s) {
      plant.data()->ctrl[0] = 2.0;
      mj_step(plant.model(), plant.data());
      contacts = std::max(contacts, plant.data()->ncon);
    }
    EXPECT_GT(contacts, 0);  // the arm reached the block: the data holds contacts and constraints
    used = plant.data();
  }
  const Plant recycled(next, compiled, &cache);
  EXPECT_EQ(recycled.data(), used);  // the buffers were reused
  const Plant fresh(next, compiled);
  ASSERT_EQ(recycled.model()->nbuffer, fresh.model()->nbuffer);
  EXPECT_EQ(std::memcmp(recycled.model()->buffer, fresh.model()->buffer, static_cast<size_t>(fresh.model()->nbuffer)),
            0);
  EXPECT_EQ(std::memcmp(&recycled.model()->opt, &fresh.model()->opt, sizeof(mjOption)), 0);
  expectSameData(fresh.model(), recycled.data(), fresh.data());
}

// Runs through one cache (each after the first on the buffers of the one before) give the
// results of runs that each compile their own model.
TEST(ModelCache, RunsOnRecycledBuffersGiveTheResultsOfFreshRuns) {
  ModelCache cache;
  for (const char* gain : {"controller.gain=2", "controller.gain=8", "controller.gain=2"}) {
    const Config c = blockArmConfig({gain});
    RunOptions through_cache;
    through_cache.models = &cache;
    const RunResult a = runExperiment(c, through_cache);
    const RunResult b = runExperiment(c, RunOptions{});
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.physics_steps, b.physics_steps);
    EXPECT_EQ(a.metrics.rms_position_error, b.metrics.rms_position_error) << gain;
    EXPECT_EQ(a.metrics.max_position_error, b.metrics.max_position_error) << gain;
    EXPECT_EQ(a.metrics.min_sigma_min, b.metrics.min_sigma_min) << gain;
  }
}

TEST(ModelCache, KeepsAtMostTheIdleBuffersItIsAllowed) {
  ModelCache cache;
  const Config c = blockArmConfig();
  const LoadedModel* compiled = cache.get(c).get();
  {
    std::vector<std::unique_ptr<Plant>> plants;
    for (size_t i = 0; i < ModelCache::kIdleBuffers + 2; ++i)
      plants.push_back(std::make_unique<Plant>(c, compiled, &cache));
  }  // all handed back
  size_t reused = 0;
  std::vector<RunBuffers> taken;
  for (RunBuffers b = cache.takeBuffers(compiled); b.data; b = cache.takeBuffers(compiled)) {
    ++reused;
    taken.push_back(std::move(b));
  }
  EXPECT_EQ(reused, ModelCache::kIdleBuffers);
  EXPECT_FALSE(cache.takeBuffers(nullptr).data);  // another model's: none
}

}  // namespace
}  // namespace vmsim
