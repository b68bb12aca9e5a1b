// No heap allocation in the control-tick loop: this binary replaces malloc & co. and the
// global operator new, and counts calls. A separate executable (tests/no_alloc/), so the
// replacement touches no other test. Three measurements:
//  - the controller tick alone (RateController::tick), for every solver and task space;
//  - the task stack in the closed loop (target, plant, controller, plant.step), counted over
//    every tick after the first: the default [joint_limits, ee] stack on the limited 7-DOF arm,
//    where the active set changes (the test checks that it does), and a 3-level stack;
//  - the whole experiment loop (runExperiment), as the difference between a run of N and one
//    of 2N ticks of the same config, logging every tick: setup allocates the same in both, so
//    any per-tick allocation shows as a difference of at least N.
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <new>
#include <string>

#include <gtest/gtest.h>

#include "core/config/config.h"
#include "core/control/rate_controller.h"
#include "sim/controller_setup.h"
#include "sim/experiment.h"
#include "sim/plant.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// Every heap allocation goes through malloc & co. (Eigen calls malloc directly, libstdc++'s
// operator new calls malloc): count them here, glibc's own allocator does the work.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void* malloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
void* memalign(std::size_t alignment, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) { return memalign(alignment, n); }
int posix_memalign(void** p, std::size_t alignment, std::size_t n) {
  *p = memalign(alignment, n);
  return *p ? 0 : ENOMEM;
}
}

// The global operator new, replaced too (what C++ code allocates with): malloc above.
void* operator new(std::size_t n) {
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return std::malloc(n ? n : 1); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return std::malloc(n ? n : 1); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace vmsim {
namespace {

std::string repoPath(const std::string& rel) { return std::string(VMSIM_SOURCE_DIR) + "/" + rel; }

long allocationsOf(const std::function<void()>& f) {
  const long before = g_allocations.load();
  f();
  return g_allocations.load() - before;
}

TEST(AllocationCounter, CountsNewAndEigen) {
  // The counter itself works (else every 0 below would be meaningless).
  const long n = allocationsOf([] {
    auto* v = new std::string(100, 'x');
    delete v;
  });
  EXPECT_EQ(n, 2);  // the string object and its buffer
  EXPECT_EQ(allocationsOf([] {
              Eigen::VectorXd v = Eigen::VectorXd::Ones(6);
              EXPECT_EQ(v.sum(), 6.0);
            }),
            1);
}

// Each solver and task space: 1000 ticks after the first allocate nothing.
TEST(ControllerTick, NoAllocation) {
  for (const char* method : {"dls", "wdls", "pinv", "transpose", "inverse"}) {
    for (const char* task : {"pose", "position"}) {
      if (std::string(method) == "inverse" && std::string(task) != "pose") continue;  // square only
      const Config c = loadConfigFile(repoPath("configs/default.yaml"),
                                      {std::string("controller.method=") + method, std::string("task.space=") + task});
      Plant plant(c);
      RateController controller = makeRateController(c, plant);
      const Target target(c.target);
      Matrix6Xd J(6, plant.nzeta());
      Eigen::VectorXd q(plant.armDof());
      plant.refreshKinematics();
      plant.jacobian(&J);
      controller.tick(controllerInputs(plant, J, target.at(0.0), &q), 0.01);  // first tick may size buffers
      double sink = 0;
      const long n = allocationsOf([&] {
        for (int k = 1; k <= 1000; ++k) {
          const TargetState ts = target.at(0.01 * k);
          plant.refreshKinematics();
          plant.jacobian(&J);
          sink += controller.tick(controllerInputs(plant, J, ts, &q), 0.01).zeta[0];
        }
      });
      EXPECT_EQ(n, 0) << method << " / " << task;
      EXPECT_TRUE(std::isfinite(sink));
    }
  }
}

// The closed loop with a task stack, tick by tick as runExperiment runs it: after the first
// tick nothing allocates. `changes`: how often the first set-based task's active row count
// changed (the joint_limits task entering and leaving its zones).
struct StackLoop {
  long allocations = 0, ticks = 0;
  int changes = 0, max_active = 0;
};
StackLoop runStackLoop(const Config& c) {
  Plant plant(c);
  RateController controller = makeRateController(c, plant);
  const Target target(c.target);
  const double dt = c.sim.timestep * c.sim.control_every;
  const long ticks = controlTicks(c.sim);
  Matrix6Xd J(6, plant.nzeta());
  Eigen::VectorXd q(plant.armDof()), zeta(plant.nzeta());
  const Task* set_based = nullptr;
  for (const Task* t : controller.tasks()) {
    if (t->setBased() && !set_based) set_based = t;
  }
  StackLoop s;
  int last_active = 0;
  auto tick = [&](long k) {
    const TargetState ts = target.at(static_cast<double>(k) * dt);
    plant.beginTick(ts);
    plant.jacobian(&J);
    zeta = controller.tick(controllerInputs(plant, J, ts, &q), dt).zeta;
    if (set_based) {
      const int active = set_based->activeCount();
      s.changes += active != last_active ? 1 : 0;
      s.max_active = std::max(s.max_active, active);
      last_active = active;
    }
    plant.step(zeta, dt);
  };
  tick(0);  // first use sizes buffers
  s.allocations = allocationsOf([&] {
    for (long k = 1; k < ticks; ++k) tick(k);
  });
  s.ticks = ticks - 1;
  return s;
}

TEST(TaskStackLoop, DefaultStackOnTheLimitedArmAllocatesNothingAlsoWhenTheActiveSetChanges) {
  const Config c = loadConfigFile(repoPath("configs/arm7_joint_limits.yaml"));
  ASSERT_GE(c.sim.duration, 1.0);
  const StackLoop s = runStackLoop(c);
  EXPECT_GE(s.changes, 2) << "the joint_limits task must enter and leave its zones for this test to mean anything";
  EXPECT_GE(s.max_active, 1);
  EXPECT_EQ(s.allocations, 0) << s.allocations << " allocations in " << s.ticks << " ticks, " << s.changes
                              << " active-set changes";
}

TEST(TaskStackLoop, ThreeLevelStackAllocatesNothing) {
  const Config c = loadConfigFile(repoPath("configs/uvms_task_priority.yaml"), {"sim.duration=2"});
  ASSERT_EQ(c.tasks.size(), 3u);
  const StackLoop s = runStackLoop(c);
  EXPECT_GT(s.ticks, 100);
  EXPECT_EQ(s.allocations, 0) << s.allocations << " allocations in " << s.ticks << " ticks";
}

// runExperiment's allocations do not depend on the number of ticks: log.csv written every
// tick, in both modes, for a fixed base, a floating and a wheeled vehicle (also with thrust
// allocation on eight and five thrusters, a current and a thrust lag).
TEST(ExperimentLoop, NoAllocationPerTick) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "vmsim_no_alloc_test";
  for (const char* name :
       {"default", "arm6_dynamic", "uvms_dynamic", "uvms_kinematic", "wheeled_dynamic", "wheeled_kinematic",
        "tracking_k10", "arm7_joint_limits", "uvms_task_priority", "wheeled_task_priority", "arm7_obstacle",
        "uvms_seabed", "rov8_circle", "rov8_station_current", "auv5_circle"}) {
    auto allocationsOfRun = [&](double duration) {
      const Config c = loadConfigFile(repoPath(std::string("configs/") + name + ".yaml"),
                                      {"sim.duration=" + std::to_string(duration), "output.log_every=1",
                                       "metrics.settle_threshold=100"});  // no run-end warning in either run
      RunOptions o;
      o.out_dir = out.string();
      o.write_summary = false;  // its length (wall time) varies, and it is written once
      RunResult r;
      const long n = allocationsOf([&] { r = runExperiment(c, o); });
      EXPECT_EQ(r.status, RunStatus::Ok) << name << ": " << r.reason;
      return std::make_pair(n, r.metrics.ticks);
    };
    allocationsOfRun(0.1);  // first-use allocations of the process (locale, MuJoCo, ...)
    const auto [n1, ticks1] = allocationsOfRun(0.5);
    const auto [n2, ticks2] = allocationsOfRun(1.0);
    ASSERT_GT(ticks2, ticks1 + 40) << name;
    EXPECT_EQ(n2, n1) << name << ": " << (n2 - n1) << " allocations in " << (ticks2 - ticks1) << " extra ticks";
  }
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace vmsim
