// The window and the frame loop: GLFW + OpenGL 3.3 core + Dear ImGui. Thin on purpose: the
// tank (gui_tank.cpp) and the panels (gui_panel_*.cpp) do the work.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <thread>

#include "core/error.h"
#include "core/numbered_dir.h"
#include "core/thread_pool.h"
#include "genome/creature_file.h"
#include "genome/operators.h"
#include "gui_app.h"
#include "gui_script.h"
#include "render/screenshot.h"
#include "render/shader.h"
#include "video/video_writer.h"

namespace evo::gui {

namespace fs = std::filesystem;

void App::say(const std::string& text, bool error) {
  message = text;
  message_error = error;
  message_time = clock;
  log.push_back(text);
  errors += error;
  std::fprintf(error ? stderr : stdout, "%s%s\n", error ? "evoquarium: " : "", text.c_str());
  std::fflush(error ? stderr : stdout);
}

std::string new_run_folder(const App& app, const std::string& stem, std::string* why) {
  try {
    return make_numbered_dir(app.options.out_dir, stem);
  } catch (const InputError& e) {
    *why = e.what();
    return {};
  }
}

void adapt_resolution(App& app, bool on) {
  Renderer& r = *app.renderer;
  if (r.scale_pinned()) {
    if (on) app.say("EVQ_RENDER_SCALE pins the render scale at " + std::to_string(r.settings.render_scale));
    return;
  }
  app.governor.reset();
  r.settings.render_scale = r.default_scale();
  if (!on) return;
  GovernorSettings g;
  g.ceiling = r.default_scale();
  app.governor.emplace(g);
}

std::vector<std::string> frame_phase_names() {
  std::vector<std::string> names = {"ui", "tank", "scene"};
  for (int p = 0; p < Renderer::kPassCount; ++p) names.push_back(Renderer::pass_name(p));
  for (const char* n : {"imgui", "record", "swap"}) names.push_back(n);
  return names;
}

bool ui_due(const App& app, const ImGuiIO& io, int width, int height, bool screenshot) {
  if (screenshot || !app.ui_layer || !app.ui_layer->fits(width, height)) return true;
  // Input changes what the panels show at once: a hover, a press or release, a wheel, typing
  // (a text field's cursor blinks too).
  if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f || io.MouseWheel != 0.0f || io.MouseWheelH != 0.0f ||
      io.WantTextInput || io.InputQueueCharacters.Size > 0)
    return true;
  for (int b = 0; b < 5; ++b)
    if (io.MouseDown[b] || io.MouseReleased[b]) return true;
  for (bool k : io.KeysDown)
    if (k) return true;
  return app.clock - app.ui_drawn_at >= 1e-3 * app.ui_refresh_ms;
}

std::atomic<int>& running_jobs() {
  static std::atomic<int> count{0};
  return count;
}

void start_in_background(const std::function<void()>& f, int nice) {
  std::exception_ptr failure;
  std::thread([&] {
    leave_render_cpu();  // and so do the threads f starts
#ifdef __linux__
    const id_t self = id_t(syscall(SYS_gettid));
    errno = 0;
    const int now = getpriority(PRIO_PROCESS, self);
    if (errno == 0) setpriority(PRIO_PROCESS, self, now + nice);
#else
    (void)nice;
#endif
    try {
      f();
    } catch (...) {
      failure = std::current_exception();
    }
  }).join();
  if (failure) std::rethrow_exception(failure);
}

void wait_for_jobs() {
  while (running_jobs().load() > 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

bool display_available() {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) return false;
  // GLFW stays initialised for run(): a glfwTerminate/glfwInit pair in quick succession
  // failed in 5 of 6 starts under Xvfb here (measured), and glfwInit on an initialised
  // library just returns true.
  return glfwInit() == GLFW_TRUE;
}

namespace {

std::string assets_dir() { return std::string(EVQ_SOURCE_DIR) + "/assets"; }

std::vector<std::string> files_in(const std::string& dir, const std::string& suffix) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The bundled creature the sandbox opens on: the featured one (the follower when a brain is
// wanted, else the swimmer), then the others in name order; the first that carries a brain
// when one is wanted, else the first at all. nullopt when none can be read.
std::optional<Creature> bundled_creature(App& app, bool want_brain) {
  std::vector<std::string> files = files_in(assets_dir() + "/creatures", ".creature.json");
  const std::string featured = std::string(want_brain ? kFeaturedFollower : kFeaturedSwimmer) + ".creature.json";
  auto rank = [&](const std::string& f) { return fs::path(f).filename().string() == featured ? 0 : 1; };
  std::stable_sort(files.begin(), files.end(),
                   [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
  std::optional<Creature> first;
  for (const std::string& f : files) {
    try {
      Creature c = load_creature(f);
      if (!want_brain || !c.brains.empty()) return c;
      if (!first) first = std::move(c);
    } catch (const InputError& e) {
      app.say(e.what(), true);
    }
  }
  return first;
}

// The demo's path: the S-curve preset (assets/paths/s-curve.path.json, the README's
// screenshot), else a preset the bundled brain was not trained on, if the file says which.
std::optional<std::string> demo_path(const App& app, const Creature& c) {
  const std::string trained = c.brains.empty() ? "" : c.brains.front().trained_on;
  for (const std::string& p : app.path_presets) {
    const std::string stem = fs::path(p).stem().stem().string();
    if (!trained.empty() && trained.find(stem) != std::string::npos) continue;
    std::string letters;  // "s-curve", "s_curve" and "scurve" alike
    for (char ch : stem)
      if (ch != '-' && ch != '_') letters += ch;
    if (letters == "scurve") return p;
  }
  for (const std::string& p : app.path_presets) {
    const std::string stem = fs::path(p).stem().stem().string();
    if (trained.empty() || trained.find(stem) == std::string::npos) return p;
  }
  if (!app.path_presets.empty()) return app.path_presets.front();
  return std::nullopt;
}

void open_first_creature(App& app) {
  app.path_presets = files_in(assets_dir() + "/paths", ".json");
  app.bundled = files_in(assets_dir() + "/creatures", ".creature.json");
  if (app.options.demo) {
    if (std::optional<Creature> c = bundled_creature(app, true)) {
      if (std::optional<std::string> p = demo_path(app, *c)) {
        if (load_path_file(app, *p)) {
          app.follow_path = true;
          app.brain_index = c->brains.empty() ? -1 : 0;
        }
      }
      set_creature(app, *c, 0, c->name);
      return;
    }
  } else if (std::optional<Creature> c = bundled_creature(app, false)) {
    set_creature(app, *c, 0, c->name);
    return;
  }
  // Nothing bundled yet: a random body, so the tank is never empty.
  Rng rng(app.settings.seed);
  Creature c;
  c.name = "random";
  c.genome = random_genome(rng);
  set_creature(app, c, 0, "random creature");
}

// Where the panel layout lives: $XDG_CONFIG_HOME/evoquarium/imgui.ini, else
// $HOME/.config/evoquarium/imgui.ini (the directory is made). Empty, after a one-line
// warning, when there is no such place: the sandbox then runs without saving a layout.
std::string layout_file() {
  fs::path base;
  // The XDG spec says to ignore a relative XDG_CONFIG_HOME.
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg && fs::path(xdg).is_absolute()) base = xdg;
  else if (const char* home = std::getenv("HOME"); home && *home) base = fs::path(home) / ".config";
  if (base.empty()) {
    std::fprintf(stderr, "evoquarium: no XDG_CONFIG_HOME or HOME: the panel layout will not be saved\n");
    return {};
  }
  const fs::path dir = base / "evoquarium";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir, ec)) {
    std::fprintf(stderr, "evoquarium: cannot create %s: the panel layout will not be saved\n", dir.c_str());
    return {};
  }
  return (dir / "imgui.ini").string();
}

// SIGINT or SIGTERM close the window as its close button does (so a recording is finished and
// playable); a second one ends the program at once (SA_RESETHAND).
volatile std::sig_atomic_t stop_signal = 0;

extern "C" void on_stop_signal(int sig) { stop_signal = sig; }

void close_on_signals() {
  struct sigaction sa = {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

void load_fonts(float scale) {
  ImGuiIO& io = ImGui::GetIO();
  const char* candidates[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"};
  for (const char* f : candidates) {
    std::error_code ec;
    if (fs::exists(f, ec)) {
      io.Fonts->AddFontFromFileTTF(f, 15.0f * scale);
      return;
    }
  }
  io.Fonts->AddFontDefault();
}

}  // namespace

bool record_target_ok(const Options& options) {
  if (options.record.empty()) return true;
  try {
    check_video_target(options.record);
  } catch (const InputError& e) {
    std::fprintf(stderr, "evoquarium: %s\n", e.what());
    return false;
  }
  if (h264_encoder_name().empty()) {
    std::fprintf(stderr, "evoquarium: %s: this FFmpeg's libavcodec has no H.264 encoder (libx264)\n",
                 options.record.c_str());
    return false;
  }
  return true;
}

int run(const Options& options) {
  if (!record_target_ok(options)) return 2;
  if (!glfwInit()) {
    std::fprintf(stderr, "evoquarium: cannot open a window (glfwInit failed)\n");
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  // No multisampling: the 3D scene is drawn offscreen (renderer.h) and ImGui needs none.
  GLFWwindow* window = glfwCreateWindow(options.width, options.height, "Evoquarium", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "evoquarium: cannot create an OpenGL 3.3 core window\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  reserve_render_cpu();  // after the context: the renderer's threads, made with it, keep every core
  const bool automated = options.frames > 0 || !options.script.empty();
  glfwSwapInterval(automated ? 0 : 1);

  // Automated runs start from the default layout and leave the user's imgui.ini alone.
  // (Outlives the ImGui context, which saves the layout when it is destroyed.)
  const std::string ini = automated ? std::string() : layout_file();
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = ini.empty() ? nullptr : ini.c_str();
  float xscale = 1.0f, yscale = 1.0f;
  glfwGetWindowContentScale(window, &xscale, &yscale);
  const float ui_scale = std::max(1.0f, yscale);
  apply_style(ui_scale);
  load_fonts(ui_scale);
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  int exit_code = 0;
  stop_signal = 0;
  close_on_signals();
  {
    auto app = std::make_unique<App>();
    app->options = options;
    app->window = window;
    app->threads = std::max(1, ThreadPool::default_threads() - 1);  // a core for the frames
    app->export_file = (fs::path(options.out_dir) / "creature.glb").string();
    start_in_background([&] { app->speed_meter = std::make_unique<SpeedMeter>(); }, kMeasureNice);
    std::unique_ptr<Script> script;
    try {
      app->renderer = std::make_unique<Renderer>(find_shader_dir());
      app->renderer->settings.profile = std::getenv("EVQ_PROFILE") != nullptr;
      // Automated runs and screenshots keep the default scale, so they do not depend on the
      // machine's speed (a script can ask: set adaptive_resolution 1).
      adapt_resolution(*app, !automated && options.screenshot.empty());
      // Automated runs draw the panels every frame, as they are (a script can ask:
      // set ui_refresh_ms 100).
      if (automated || !options.screenshot.empty()) app->ui_refresh_ms = 0;
      if (!options.script.empty()) script = std::make_unique<Script>(options.script);
      open_first_creature(*app);
      install_drop_callback(*app);
      app->dropped = options.files;  // opened in the first frame, as if dropped
      if (!options.record.empty() && !start_recording(*app, options.record, options.record_ui)) exit_code = 2;
    } catch (const InputError& e) {
      std::fprintf(stderr, "evoquarium: %s\n", e.what());
      exit_code = 2;
    }

    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    auto last = start;
    // The phases are laps of one clock, so a frame's phases add up to its wall time.
    auto lap_mark = start;
    auto lap = [&](int phase) {
      const auto t = clock::now();
      app->phases.add(phase, std::chrono::duration<double>(t - lap_mark).count());
      lap_mark = t;
    };
    while (exit_code == 0 && !glfwWindowShouldClose(window)) {
      app->phases.begin_frame();
      glfwPollEvents();
      if (stop_signal) glfwSetWindowShouldClose(window, GLFW_TRUE);
      const auto now = clock::now();
      app->frame_dt = std::chrono::duration<double>(now - last).count();
      last = now;
      app->clock = std::chrono::duration<double>(now - start).count();
      if (app->frame > 0) {
        app->frame_times.add(app->frame_dt);
        if (app->governor) app->renderer->settings.render_scale = app->governor->add_frame(app->frame_dt);
      }

      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      if (script) script->inject(*app, io);
      open_dropped(*app);
      ImGui::NewFrame();

      poll_evolution(*app);
      poll_stages(*app);
      poll_export(*app);
      demo_loop_frame(*app);
      if (!app->hide_ui) {
        evolution_panel(*app);
        population_panel(*app);
        stages_panel(*app);
        path_panel(*app);
        export_panel(*app);
      }
      status_overlay(*app);
      lap(kPhaseUi);
      handle_tank_mouse(*app);
      update_tank(*app);
      lap(kPhaseTank);
      ImGui::Render();

      int fb_w = 0, fb_h = 0;
      glfwGetFramebufferSize(window, &fb_w, &fb_h);
      // The panels into their layer when they may have changed; the renderer lays it over the
      // scene. A recording without the panels reads the window before they are drawn.
      const bool layered = app->ui_refresh_ms > 0 && !(app->recorder && !app->recorder_ui) && fb_w > 0 && fb_h > 0;
      if (layered) {
        if (!app->ui_layer) app->ui_layer = std::make_unique<UiLayer>();
        const bool whole = script && script->screenshot_due();
        if (ui_due(*app, io, fb_w, fb_h, whole)) {
          draw_ui_layer(*app, fb_w, fb_h, whole);
          app->ui_drawn_at = app->clock;
        }
      }
      lap(kPhaseImgui);
      build_drawn_scene(app->scene, app->camera.target, &app->drawn);
      app->renderer->draw(app->drawn, app->camera, fb_w, fb_h, layered ? app->ui_layer->texture() : 0);
      if (app->renderer->settings.profile) {
        for (int p = 0; p < Renderer::kPassCount; ++p) {
          const double s = 1e-3 * app->renderer->frame_pass_ms[p];
          app->phases.add(kPhaseFirstPass + p, s);
          lap_mark += std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(s));
        }
      }
      lap(kPhaseScene);
      record_frame(*app, false);
      lap(kPhaseRecord);
      if (!layered) ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      lap(kPhaseImgui);
      record_frame(*app, true);
      lap(kPhaseRecord);

      ++app->frame;
      const bool last_frame = options.frames > 0 && app->frame >= options.frames;
      if (script) {
        script->after_frame();
        if (script->done()) {
          if (script->failed()) {
            std::fprintf(stderr, "evoquarium: %s\n", script->error().c_str());
            exit_code = 1;
          }
          glfwSetWindowShouldClose(window, GLFW_TRUE);
        }
      }
      const bool closing = last_frame || glfwWindowShouldClose(window);
      if (closing && !options.screenshot.empty()) {
        try {
          save_png(options.screenshot, read_framebuffer(fb_w, fb_h));
          std::printf("screenshot: %s (%dx%d)\n", options.screenshot.c_str(), fb_w, fb_h);
        } catch (const InputError& e) {
          std::fprintf(stderr, "evoquarium: %s\n", e.what());
          exit_code = 2;
        }
      }
      lap(kPhaseUi);
      glfwSwapBuffers(window);
      lap(kPhaseSwap);
      pace_recording(*app);
      lap(kPhaseRecord);
      if (last_frame) glfwSetWindowShouldClose(window, GLFW_TRUE);
    }
    stop_recording(*app);  // the window closed, the script ended or a signal came: a whole file
    glfwSetWindowUserPointer(window, nullptr);
    if (stop_signal) {
      std::fprintf(stderr, "evoquarium: stopped by %s\n", stop_signal == SIGINT ? "SIGINT" : "SIGTERM");
      exit_code = 128 + int(stop_signal);
    }
    if (app->renderer && app->renderer->profiled_frames > 0) {
      std::printf("render passes (ms/frame):");
      for (int p = 0; p < Renderer::kPassCount; ++p)
        std::printf(" %s %.2f", Renderer::pass_name(p), app->renderer->pass_ms[p] / app->renderer->profiled_frames);
      std::printf("\n");
    }
    if (app->frame_times.count() > 0) {
      std::printf("%s", app->phases.report(1).c_str());
      std::printf("frames: %d, frame time median %.2f ms, p99 %.2f ms, render scale %.2f%s\n", app->frame,
                  1e3 * app->frame_times.median(), 1e3 * app->frame_times.p99(), app->renderer->settings.render_scale,
                  app->governor ? " (adaptive)" : "");
      if (app->governor && app->governor->changes() > 0) {
        // The frames at the scale it ended on, which the total above mixes with the others.
        const std::vector<double>& all = app->frame_times.samples();
        const size_t n = std::min(all.size(), size_t(app->governor->frames_since_change()));
        const std::vector<double> settled(all.end() - long(n), all.end());
        std::printf(
            "render scale changed %d times; the last %zu frames at %.2f: median %.2f ms, "
            "p99 %.2f ms\n",
            app->governor->changes(), n, app->renderer->settings.render_scale, 1e3 * quantile(settled, 0.5),
            1e3 * quantile(settled, 0.99));
      }
    }
    if (app->run) app->run->stop();
    // The App's jobs (evolution, speed meter, pending futures) end with it, before GL goes.
    app.reset();
    wait_for_jobs();
  }

  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return exit_code;
}

}  // namespace evo::gui
