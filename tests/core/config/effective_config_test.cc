// The effective config: every schema key, defaults filled, paths absolute; reloading it
// gives the same typed config as the original file plus its overrides.
#include "core/config/effective_config.h"

#include <filesystem>

#include <gtest/gtest.h>

namespace vmsim {
namespace {

std::string repo(const std::string& rel) { return std::string(VMSIM_SOURCE_DIR) + "/" + rel; }

TEST(EffectiveConfig, HasEveryKeyWithDefaultsAndAbsolutePaths) {
  const Config c = loadConfigFile(repo("configs/planar2_tracking.yaml"), {"controller.gain=7.25"});
  const std::string text = effectiveConfigYaml(c, "line one\nline two");
  EXPECT_EQ(text.rfind("# line one\n# line two\n", 0), 0u) << text;
  const YAML::Node y = YAML::Load(text);
  // the node at a dotted key, nested at every dot (vehicle.buoyancy.volume: vehicle, buoyancy, volume)
  auto at = [&y](const std::string& key) {
    YAML::Node n = YAML::Clone(y);
    for (std::size_t start = 0, dot = 0; dot != std::string::npos; start = dot + 1) {
      dot = key.find('.', start);
      const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      if (!n.IsMap() || !n[part]) return false;
      n = n[part];
    }
    return true;
  };
  for (const SchemaEntry& e : configSchema()) {
    const std::string key = e.key;
    if (e.default_yaml[0] == '\0' && !at(key)) continue;  // optional, unset
    ASSERT_TRUE(at(key)) << key << "\n" << text;
  }
  EXPECT_EQ(y["controller"]["gain"].as<std::string>(), "7.25");
  const std::string mjcf = y["model"]["mjcf"].as<std::string>();
  EXPECT_TRUE(std::filesystem::path(mjcf).is_absolute()) << mjcf;
  EXPECT_TRUE(std::filesystem::exists(mjcf)) << mjcf;
  EXPECT_EQ(y["output"]["log_every"].as<int>(), 1);  // a default the file leaves out
}

TEST(EffectiveConfig, ReloadsToTheSameTypedConfigFromAnotherDirectory) {
  const Config a = loadConfigFile(repo("configs/uvms_dynamic.yaml"), {"sim.duration=0.5", "controller.damping=0.0625"});
  const Config b = loadConfigString(effectiveConfigYaml(a), "effective.yaml", "/nonexistent-dir");
  EXPECT_EQ(b.model.mjcf_path, std::filesystem::absolute(a.model.mjcf_path).lexically_normal().string());
  EXPECT_EQ(b.sim.duration, a.sim.duration);
  EXPECT_TRUE(b.sim.mode == a.sim.mode);
  EXPECT_EQ(b.controller.solver.damping, 0.0625);
  EXPECT_EQ(b.controller.gain, a.controller.gain);
  ASSERT_EQ(b.controller.solver.weights.size(), a.controller.solver.weights.size());
  EXPECT_TRUE(b.controller.solver.weights == a.controller.solver.weights);
  EXPECT_TRUE(b.vehicle.type == a.vehicle.type);
  EXPECT_EQ(b.vehicle.eta0, a.vehicle.eta0);
  EXPECT_TRUE(b.target.path == a.target.path);
  EXPECT_TRUE(b.target.point == a.target.point);
  EXPECT_EQ(b.settle_threshold, a.settle_threshold);
  // And the effective text is a fixed point.
  EXPECT_EQ(effectiveConfigYaml(b), effectiveConfigYaml(a));
}

TEST(EffectiveConfig, ABodyEndEffectorGetsNoDefaultSite) {
  // model.site's default "ee" does not apply with model.body: both would be refused.
  const Config a = loadConfigFile(repo("configs/urdf_arm.yaml"));
  const std::string text = effectiveConfigYaml(a);
  const YAML::Node y = YAML::Load(text);
  EXPECT_FALSE(y["model"]["site"]) << text;
  EXPECT_EQ(y["model"]["body"].as<std::string>(), "tool0");
  const Config b = loadConfigString(text, "effective.yaml", "/nonexistent-dir");
  EXPECT_EQ(b.model.body, a.model.body);
  EXPECT_FALSE(b.model.site_given);
  EXPECT_EQ(effectiveConfigYaml(b), text);
}

TEST(EffectiveConfig, ATopLevelTaskStackStaysTopLevel) {
  // tasks (the task stack) is a key of its own, not a section: it reloads to the same stack.
  const Config a = loadConfigFile(repo("configs/uvms_task_priority.yaml"));
  const std::string text = effectiveConfigYaml(a);
  const YAML::Node y = YAML::Load(text);
  ASSERT_TRUE(y["tasks"].IsSequence()) << text;
  EXPECT_EQ(y["tasks"].size(), 3u);
  const Config b = loadConfigString(text, "effective.yaml", "/nonexistent-dir");
  EXPECT_EQ(effectiveConfigYaml(b), text);
}

TEST(EffectiveConfig, InlineDhTableStaysInline) {
  const Config a = loadConfigFile(repo("configs/scara_dh.yaml"));
  const Config b = loadConfigString(effectiveConfigYaml(a), "effective.yaml", "/nonexistent-dir");
  ASSERT_EQ(b.model.dh.size(), a.model.dh.size());
  for (std::size_t i = 0; i < a.model.dh.size(); ++i) {
    EXPECT_EQ(b.model.dh[i].a, a.model.dh[i].a);
    EXPECT_EQ(b.model.dh[i].d, a.model.dh[i].d);
  }
}

TEST(EffectiveConfig, EveryShippedConfigIsTheTextYamlCppEmitsForIt) {
  // The text is written without yaml-cpp's emitter (core/config/yaml_emit.h): re-emitting its
  // parse with yaml-cpp (sequences in flow style) must give the same bytes, on every shipped
  // config and on a user-style file with block sequences, a flow map and a quoted name.
  std::vector<Config> configs;
  for (const auto& f : std::filesystem::directory_iterator(repo("configs"))) {
    if (f.path().extension() == ".yaml") configs.push_back(loadConfigFile(f.path().string()));
  }
  ASSERT_GE(configs.size(), 20u);
  configs.push_back(loadConfigString(R"(
model:
  mjcf: mjcf/arm6.xml
  q0:
    - 0
    - 0.4
    - -0.8
    - 0
    - 0.6
    - 0
target: {path: circle, radius: 0.1}
controller:
  speed_limit: [2, 2, 2, 2, 2, 2]
tasks:
  - type: ee
  - type: posture
    gain: 0.5
output:
  log_every: 1
)",
                                     "user.yaml", VMSIM_SOURCE_DIR));
  for (const Config& c : configs) {
    const std::string text = effectiveConfigYaml(c);
    YAML::Emitter em;
    em.SetSeqFormat(YAML::Flow);
    em << YAML::Load(text);
    EXPECT_EQ(std::string(em.c_str()) + "\n", text);
  }
}

}  // namespace
}  // namespace vmsim
