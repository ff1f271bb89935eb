#include "gui_cpus.h"

#ifdef __linux__
#include <pthread.h>
#include <sched.h>
#endif

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace evo::gui {

#ifdef __linux__
namespace {

constexpr const char* kBackgroundName = "evq-background";  // at most 15 characters

// Written once on the render thread before any background thread starts, read after.
cpu_set_t g_all;                    // the cores the process could use at the start
std::atomic<int> g_render_cpu{-1};  // the render thread's, or -1

}  // namespace

int reserve_render_cpu() {
  if (const char* env = std::getenv("EVQ_RENDER_CPU"); env && std::strcmp(env, "any") == 0) return -1;
  CPU_ZERO(&g_all);
  if (sched_getaffinity(0, sizeof g_all, &g_all) != 0 || CPU_COUNT(&g_all) < 2) return -1;
  // The fastest core (the kernel's cpu_capacity: on big.LITTLE and hybrid chips the small
  // cores have less), the last of equals.
  int chosen = -1;
  long best = -1;
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (!CPU_ISSET(c, &g_all)) continue;
    long capacity = 0;
    std::ifstream("/sys/devices/system/cpu/cpu" + std::to_string(c) + "/cpu_capacity") >> capacity;
    if (capacity >= best) {
      best = capacity;
      chosen = c;
    }
  }
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(chosen, &one);
  if (sched_setaffinity(0, sizeof one, &one) != 0) return -1;
  g_render_cpu = chosen;
  return chosen;
}

void leave_render_cpu() {
  // Named, so tools (top -H, perf) and cpu_layout tell background work apart; the threads it
  // starts inherit the name, as they inherit the cores.
  pthread_setname_np(pthread_self(), kBackgroundName);
  const int render = g_render_cpu.load();
  if (render < 0) return;
  cpu_set_t others = g_all;
  CPU_CLR(render, &others);
  sched_setaffinity(0, sizeof others, &others);
}

CpuLayout cpu_layout() {
  CpuLayout l;
  l.render_cpu = g_render_cpu.load();
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/proc/self/task", ec)) {
    const pid_t tid = pid_t(std::atoi(e.path().filename().c_str()));
    std::ifstream comm(e.path() / "comm");
    std::string name;
    if (!std::getline(comm, name) || name != kBackgroundName) continue;
    ++l.background;
    cpu_set_t set;
    CPU_ZERO(&set);
    if (l.render_cpu >= 0 && sched_getaffinity(tid, sizeof set, &set) == 0 && CPU_ISSET(l.render_cpu, &set))
      ++l.background_on_render_cpu;
  }
  return l;
}

AnyCpu::AnyCpu() {
  if (g_render_cpu.load() < 0) return;
  widened_ = sched_setaffinity(0, sizeof g_all, &g_all) == 0;
}

AnyCpu::~AnyCpu() {
  if (!widened_) return;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(g_render_cpu.load(), &one);
  sched_setaffinity(0, sizeof one, &one);
}

#else

int reserve_render_cpu() { return -1; }
void leave_render_cpu() {}
CpuLayout cpu_layout() { return {}; }
AnyCpu::AnyCpu() {}
AnyCpu::~AnyCpu() {}

#endif

}  // namespace evo::gui
