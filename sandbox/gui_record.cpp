// Recording the window to an MP4 (video/video_writer.h): one video frame per frame drawn, the
// tank advancing exactly 1 / fps of its time per frame, so the video plays at true speed however
// slowly the frames are drawn (docs/decisions.md, "Recording").
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cstdio>
#include <filesystem>
#include <thread>

#include "core/error.h"
#include "gui_app.h"
#include "gui_script.h"
#include "render/screenshot.h"

namespace evo::gui {

namespace fs = std::filesystem;

std::string next_recording_file(const App& app) {
  for (int i = 1;; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "recording-%03d.mp4", i);
    const fs::path f = fs::path(app.options.out_dir) / name;
    std::error_code ec;
    if (!fs::exists(f, ec)) return f.string();
  }
}

bool start_recording(App& app, const std::string& file, bool with_ui) {
  if (app.recorder) stop_recording(app);
  int fb_w = 0, fb_h = 0;
  glfwGetFramebufferSize(app.window, &fb_w, &fb_h);
  VideoSettings s;
  s.width = even_floor(fb_w);
  s.height = even_floor(fb_h);
  s.fps = app.options.record_fps;
  try {
    const AnyCpu anywhere;  // the encoder's threads work on every core
    app.recorder = std::make_unique<VideoWriter>(file, s);
  } catch (const std::exception& e) {  // a bad target, or no H.264 encoder
    app.say(e.what(), true);
    return false;
  }
  app.recorder_ui = with_ui;
  app.record_due = std::chrono::steady_clock::now();
  app.say("recording " + file + " (" + std::to_string(s.width) + "x" + std::to_string(s.height) + ", " +
          std::to_string(s.fps) + " fps, " + (with_ui ? "with the panels" : "the tank alone") + ")");
  return true;
}

void stop_recording(App& app) {
  if (!app.recorder) return;
  std::unique_ptr<VideoWriter> w = std::move(app.recorder);
  try {
    w->finish();
    char buf[64];
    std::snprintf(buf, sizeof buf, ": %d frames, %.2f s at %d fps", w->frames(), w->seconds(), w->settings().fps);
    app.say("recorded " + w->file() + buf);
  } catch (const InputError& e) {
    app.say(e.what(), true);
  }
}

double tank_step(const App& app) {
  if (app.recorder) return 1.0 / double(app.recorder->settings().fps);
  return std::min(app.frame_dt, 0.1);
}

void record_frame(App& app, bool with_ui) {
  if (!app.recorder || app.recorder_ui != with_ui) return;
  int fb_w = 0, fb_h = 0;
  glfwGetFramebufferSize(app.window, &fb_w, &fb_h);
  const int w = even_floor(fb_w), h = even_floor(fb_h);
  if (w < 2 || h < 2) return;  // minimised: nothing to show
  read_back_buffer_rgba(w, h, &app.record_pixels);
  try {
    app.recorder->add_frame(bottom_up_rows(app.record_pixels.data(), w, h, std::ptrdiff_t(w) * 4, PixelFormat::Rgba32));
  } catch (const InputError& e) {  // e.g. the disk filled up: the partial file is removed
    app.recorder.reset();
    app.say(e.what(), true);
  }
}

void pace_recording(App& app) {
  // Automated runs (--frames, --script) take every frame as fast as it comes: the video is the
  // same, and a test need not wait for the wall clock.
  const bool automated = app.options.frames > 0 || !app.options.script.empty();
  if (!app.recorder || automated) return;
  using clock = std::chrono::steady_clock;
  app.record_due +=
      std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(1.0 / app.recorder->settings().fps));
  const clock::time_point now = clock::now();
  if (app.record_due > now) std::this_thread::sleep_until(app.record_due);
  else app.record_due = now;  // slower than the rate: slow motion on screen, true speed in the video
}

void record_controls(App& app) {
  if (!app.recorder) {
    if (ImGui::Button("Record###record", ImVec2(140, 0))) start_recording(app, next_recording_file(app), app.record_ui);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "An H.264 MP4 of the window at %d fps, into %s/recording-NNN.mp4.\n"
          "While it records, the tank moves exactly 1/%d s a frame, so the video\n"
          "plays at true speed however slowly the frames are drawn.",
          app.options.record_fps, app.options.out_dir.c_str(), app.options.record_fps);
  } else {
    const double t = app.recorder->seconds();
    char label[48];
    std::snprintf(label, sizeof label, "Stop  %d:%04.1f###record", int(t) / 60, t - 60.0 * (int(t) / 60));
    ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.70f, 0.16f, 0.14f, 1.0f));
    ImGui::PushStyleColor(ImGuiCol_ButtonHovered, ImVec4(0.82f, 0.22f, 0.18f, 1.0f));
    if (ImGui::Button(label, ImVec2(140, 0))) stop_recording(app);
    ImGui::PopStyleColor(2);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", app.recorder->file().c_str());
  }
  probe("Export/Record");
  ImGui::SameLine();
  ImGui::BeginDisabled(app.recorder != nullptr);
  ImGui::Checkbox("with panels", app.recorder ? &app.recorder_ui : &app.record_ui);
  probe("Export/with panels");
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("The video shows the panels and the status line too (else the tank alone).");
}

}  // namespace evo::gui
