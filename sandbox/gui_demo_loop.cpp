// The unattended demo (--demo without --script): for as long as it runs, a short stage 1
// (the same EvolutionRun as the Evolution panel's, so whatever the tank shows of a run shows
// here too), its best swimming, a bundled brain following a preset path it never saw, then
// that brain following the pointer, the pointer moved by a wandering target
// (app/wander.h); a caption says what is happening. --demo-loops N ends it after N loops,
// --demo-seconds S sets each phase's length. Each loop replaces what the last one made, so
// memory stays flat (tests/render/gui_pointer_test.cpp measures it).
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <unistd.h>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include "app/wander.h"
#include "core/error.h"
#include "genome/creature_file.h"
#include "genome/expand.h"
#include "gui_app.h"

namespace evo::gui {

namespace fs = std::filesystem;

namespace {

// Resident memory of this process, bytes (/proc/self/statm's second field: pages).
double resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  double size = 0.0, resident = 0.0;
  if (!(statm >> size >> resident)) return 0.0;
  return resident * double(sysconf(_SC_PAGESIZE));
}

std::string stem_of(const std::string& file) { return fs::path(file).stem().stem().string(); }

}  // namespace

class DemoLoop {
 public:
  enum class Phase { Evolve, Best, Follow, Pointer };

  explicit DemoLoop(App& app) : app_(app) {
    for (const std::string& f : app.bundled) {
      try {
        if (!load_creature(f).brains.empty()) followers_.push_back(f);
      } catch (const InputError& e) {
        app.say(e.what(), true);
      }
    }
    // The featured follower leads (the first loop shows it); the others follow in name order.
    std::stable_partition(followers_.begin(), followers_.end(),
                          [](const std::string& f) { return stem_of(f) == kFeaturedFollower; });
    // Paths the bundled brains were not trained on: the S-curve first, then the others in turn.
    for (const std::string& p : app.path_presets)
      if (stem_of(p).rfind("train", 0) != 0) paths_.push_back(p);
    std::stable_partition(paths_.begin(), paths_.end(), [](const std::string& p) { return stem_of(p) == "s-curve"; });
    // A show: the tank and the captions only (H brings the panels back).
    app.hide_ui = true;
    begin(Phase::Evolve);
  }

  void frame() {
    const double in_phase = app_.clock - phase_start_;
    const double length = std::max(app_.options.demo_seconds, 1.0);
    switch (phase_) {
      case Phase::Evolve: {
        const RunStatus s = app_.run ? app_.run->status() : RunStatus::Failed;
        const int done = app_.snapshot ? int(app_.snapshot->history.size()) : 0;
        char buf[200];
        if (done > 0)
          std::snprintf(buf, sizeof buf,
                        "Stage 1: random bodies evolve to swim. Generation %d of %d; the best swims %.2f BL/s", done,
                        settings_.generations, app_.snapshot->history.back().best_bl_per_s);
        else
          std::snprintf(buf, sizeof buf, "Stage 1: %d random bodies try to swim; the fastest for their size breed",
                        settings_.population);
        caption_ = buf;
        // Its length, but at least one generation (there must be a best to take).
        if (s == RunStatus::Finished || s == RunStatus::Failed || (done > 0 && in_phase >= length)) {
          if (app_.run) app_.run->stop();
          begin(Phase::Best);
        }
        break;
      }
      case Phase::Best:
        if (in_phase >= std::min(length, 8.0)) begin(Phase::Follow);
        break;
      case Phase::Follow:
        if (in_phase >= length) begin(Phase::Pointer);
        break;
      case Phase::Pointer:
        if (app_.pointer_frame) {
          if (!wander_) {  // from the creature, once it is placed: 4 body lengths around it
            const double bl = app_.pointer_frame->body_length;
            wander_.emplace(app_.pointer_frame->centre_of_mass, 4.0 * bl, 0.2 * bl, 1 + uint64_t(loops_));
            wander_start_ = app_.clock;
          }
          set_pointer_target(app_, wander_->at(app_.clock - wander_start_));
          char buf[200];
          std::snprintf(buf, sizeof buf,
                        "Follow the pointer: the brain chases a target wandering the tank, %.1f BL away now",
                        app_.pointer_frame->distance_bl);
          caption_ = buf;
        }
        if (in_phase >= length || !app_.follow_pointer) end_loop();
        break;
    }
    draw_caption();
  }

 private:
  void begin(Phase p) {
    phase_ = p;
    phase_start_ = app_.clock;
    switch (p) {
      case Phase::Evolve: {
        leave_tank_modes(app_);
        app_.follow_path = false;
        app_.path.clear();   // stage 1 swims straight: the last phase's path would only confuse
        restart_live(app_);  // the last creature swims straight until the first champion
        settings_ = app_.settings;
        settings_.population = 30;
        settings_.generations = 8;
        settings_.trial.steps = 600;
        settings_.seed = 1 + uint64_t(loops_);  // another run each loop, each one reproducible
        app_.settings = settings_;              // the Evolution panel shows the run's settings
        app_.run.reset();
        if (app_.speed_meter) app_.speed_meter->forget();
        // Unsaved: a show running for hours must not fill the disc with run folders.
        app_.run = std::make_unique<EvolutionRun>(start_evolution(settings_), app_.threads, "");
        start_in_background([&] { app_.run->start(); }, kEvolutionNice);
        app_.watch_best = true;
        app_.say("demo: evolution of " + std::to_string(settings_.population) + " bodies, seed " +
                 std::to_string(settings_.seed));
        break;
      }
      case Phase::Best: {
        char buf[200];
        const int done = app_.snapshot ? int(app_.snapshot->history.size()) : 0;
        std::snprintf(buf, sizeof buf, "The best of %d generations: %s. Next, a trained brain steers a body", done,
                      app_.creature_label.c_str());
        caption_ = buf;
        break;
      }
      case Phase::Follow: {
        if (followers_.empty() || paths_.empty()) {
          caption_ = "No bundled creature with a brain, or no preset path: the stage-2 part is skipped";
          break;
        }
        const std::string file = followers_[size_t(loops_) % followers_.size()];
        const std::string path = paths_[size_t(loops_) % paths_.size()];
        app_.watch_best = false;
        leave_tank_modes(app_);
        if (!load_path_file(app_, path)) break;
        try {
          const Creature c = load_creature(file);
          app_.follow_path = true;
          app_.brain_index = 0;
          set_creature(app_, c, 0, c.name);
          caption_ = "Stage 2: " + c.name + "'s brain steers it along the " + stem_of(path) + " path, one it never saw";
        } catch (const InputError& e) {
          app_.say(e.what(), true);
        }
        break;
      }
      case Phase::Pointer:
        wander_.reset();
        caption_ = "Follow the pointer: placing " + app_.creature_label;
        if (!start_pointer_mode(app_)) end_loop();
        break;
    }
  }

  void end_loop() {
    ++loops_;
    app_.log.clear();  // scripts read it; over hours it would only grow
    std::printf("demo: loop %d done, resident %.1f MiB\n", loops_, resident_bytes() / (1024.0 * 1024.0));
    std::fflush(stdout);
    if (app_.options.demo_loops > 0 && loops_ >= app_.options.demo_loops) {
      glfwSetWindowShouldClose(app_.window, GLFW_TRUE);
      return;
    }
    begin(Phase::Evolve);
  }

  void draw_caption() const {
    if (caption_.empty()) return;
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(0.5f * io.DisplaySize.x, 78.0f), ImGuiCond_Always, ImVec2(0.5f, 0.0f));
    ImGui::SetNextWindowBgAlpha(0.45f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoNav | ImGuiWindowFlags_AlwaysAutoResize;
    if (ImGui::Begin("##demo_caption", nullptr, flags)) {
      ImGui::SetWindowFontScale(1.15f);
      // Within the gap between the side panels when they show, as the status line.
      const float width = app_.hide_ui ? 0.7f * io.DisplaySize.x : std::max(360.0f, io.DisplaySize.x - 820.0f);
      ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);
      ImGui::TextColored(ImVec4(1.0f, 0.93f, 0.75f, 1.0f), "%s", caption_.c_str());
      ImGui::PopTextWrapPos();
    }
    ImGui::End();
  }

  App& app_;
  Phase phase_ = Phase::Evolve;
  double phase_start_ = 0.0;
  int loops_ = 0;
  EvolutionSettings settings_;
  std::vector<std::string> followers_, paths_;
  std::optional<WanderingTarget> wander_;
  double wander_start_ = 0.0;
  std::string caption_;
};

void demo_loop_frame(App& app) {
  if (!app.options.demo || !app.options.script.empty()) return;  // a script drives the UI itself
  if (!app.demo) app.demo = std::make_shared<DemoLoop>(app);
  app.demo->frame();
}

}  // namespace evo::gui
