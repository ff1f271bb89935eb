#pragma once
// A core for the render loop. Under a software renderer the render thread is busy for the
// whole frame, and background work (evolution, training, the speed column, the tank's
// simulations) that the scheduler puts on its core stretches the frames it lands in: the
// slowest 1 % of frames while evolving (docs/decisions.md, A core for the render loop). So
// the render thread keeps one core, and every background thread runs on the others.
// Linux only; elsewhere, and with one core or EVQ_RENDER_CPU=any, these do nothing.

namespace evo::gui {

// On the render thread, once the GL context exists (the renderer's own threads, made with
// the context, keep every core): binds it to the fastest core it may use (the last of
// equals). Returns that core, or -1 when nothing was reserved.
int reserve_render_cpu();
// First thing on a background thread: it may run on every core but the render thread's,
// and it is named "evq-background".
void leave_render_cpu();

// Where the process's threads may run, for scripts and tests: the render thread's core (-1
// when none is reserved), how many background threads there are (those that called
// leave_render_cpu, and the threads they started: named "evq-background"), and how many of
// those may still run on the render thread's core.
struct CpuLayout {
  int render_cpu = -1;
  int background = 0;
  int background_on_render_cpu = 0;
};
CpuLayout cpu_layout();

// While one lives, the render thread may run anywhere, so threads that a library starts from
// it (the video encoder's) do not inherit its one core.
class AnyCpu {
 public:
  AnyCpu();
  ~AnyCpu();
  AnyCpu(const AnyCpu&) = delete;
  AnyCpu& operator=(const AnyCpu&) = delete;

 private:
  bool widened_ = false;
};

}  // namespace evo::gui
