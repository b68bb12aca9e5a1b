// The model cache compiles each distinct model once; a copy is the compiled model, byte for byte.
#include "sim/model/model_cache.h"

#include <cstring>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace vmsim
