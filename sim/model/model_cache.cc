#include "sim/model/model_cache.h"

#include <stdexcept>

#include "sim/model/mjcf_from_dh.h"

namespace vmsim {
namespace {

std::string dhMjcf(const Config& c) {
  DhMjcfOptions o;
  o.convention = c.model.dh_convention;
  return mjcfFromDh(c.model.dh, o);
}

}  // namespace

LoadedModel loadConfigModel(const Config& c) {
  if (!c.model.mjcf_path.empty()) {
    ModelFileOptions o;
    o.package_path = c.model.package_path;
    return loadModelFile(c.model.mjcf_path, o);
  }
  LoadedModel lm;
  lm.model = loadMjcfString(dhMjcf(c), c.model.dh_source);
  return lm;
}

ModelPtr copyModel(const mjModel* m) {
  ModelPtr copy(mj_copyModel(nullptr, m));
  if (!copy) throw std::runtime_error("mj_copyModel failed (out of memory?)");
  return copy;
}

std::shared_ptr<const LoadedModel> ModelCache::get(const Config& c) {
  std::string key = c.model.mjcf_path.empty() ? "dh:" + dhMjcf(c) : "file:" + c.model.mjcf_path;
  for (const std::string& d : c.model.package_path) key += "\npackage_path:" + d;  // meshes resolve against it
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = models_.find(key);
  if (it == models_.end()) {
    it = models_.emplace(key, std::make_shared<const LoadedModel>(loadConfigModel(c))).first;
  }
  return it->second;
}

std::size_t ModelCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return models_.size();
}

RunBuffers ModelCache::takeBuffers(const LoadedModel* compiled) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = idle_.rbegin(); it != idle_.rend(); ++it) {  // the most recent first
    if (it->compiled != compiled) continue;
    RunBuffers b = std::move(it->buffers);
    idle_.erase(std::next(it).base());
    return b;
  }
  return {};
}

void ModelCache::giveBack(const LoadedModel* compiled, RunBuffers buffers) {
  if (!buffers.model || !buffers.data) return;
  std::deque<IdleBuffers> evicted;  // freed after the lock is released
  std::lock_guard<std::mutex> lock(mutex_);
  idle_.push_back({compiled, std::move(buffers)});
  while (idle_.size() > kIdleBuffers) {
    evicted.push_back(std::move(idle_.front()));
    idle_.pop_front();
  }
}

}  // namespace vmsim
