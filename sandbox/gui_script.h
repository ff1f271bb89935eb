#pragma once
// Scripted UI sessions for tests and demos: a small text file of steps that moves the mouse
// and clicks through the real ImGui widgets (found by name, see probe()), drags on the tank,
// waits for evolution, and checks the sandbox's state. Input is injected into ImGui's io
// after the GLFW backend's NewFrame (which overwrites io.MousePos and io.MouseDown every frame)
// and before ImGui::NewFrame: Debian's ImGui 1.86 has no io.AddMousePosEvent (1.87). A click
// takes three frames: hover, press, release (ImGui::Button is true on the release).
//
//   # comment
//   frames N                       wait N frames
//   click NAME                     hover, press, release the widget probed as NAME
//   hover NAME                     the pointer on the widget NAME, kept there (its tooltip
//                                  shows) until another step moves the pointer
//   wait_for NAME [SECONDS]        until a widget NAME has been drawn
//   wait_until QUANTITY OP NUMBER [SECONDS]   e.g. wait_until generations >= 2 120
//   drag_floor X Z X Z ...         press on the path plane at the first point, drag through
//                                  the others, release (metres from the camera's target)
//   point_floor X Z                click the water at X, Z (metres from the camera's target)
//                                  at the pointer's depth (the creature's): the pointer mode's
//                                  target goes there, through the same mouse path as a user's
//   expect QUANTITY OP NUMBER      fail the run unless it holds (OP: < <= == >= > !=)
//   set SETTING VALUE              population, generations, steps, seed, threads,
//                                  train_population, train_generations, train_steps,
//                                  tank_count (the panels' number fields, without typing);
//                                  hide_ui 1 hides the panels (the H key);
//                                  ui_refresh_ms N draws the panels again only on input
//                                  or every N ms, as the sandbox does (automated runs: 0,
//                                  every frame);
//                                  adaptive_resolution 1 lets the render scale follow the
//                                  frame times (automated runs pin it by default);
//                                  water NAME; run_dir DIR and train_dir DIR, the folders
//                                  stage 1's and stage 2's Continue read;
//                                  max_cost_of_transport C, the Evolution panel's cost
//                                  budget (0: off); breed_on 1 ticks "from the stage"
//   hover_tank RANK                the pointer on the tank creature of that rank (1 = best)
//   click_tank RANK                hover, press, release on it: the tank's picking selects it
//   measure_frames N               wait N frames, then print their median and p99 frame time
//                                  and where the time went (app/frame_phases.h)
//   say TEXT                       print a line
//   screenshot FILE                save this frame
//   record start FILE [ui]         record the window into FILE (.mp4), with the panels if "ui"
//   record stop                    finish the recording
//   drop FILE ...                  open files as if dropped on the window
//   key KEY                        press and release a key (a letter, a digit or space), as
//                                  the keyboard does: key F toggles the camera's follow
// Quantities: see script_quantity() in gui_script.cpp.
#include <string>
#include <vector>

#include <imgui.h>
#include <glm/vec3.hpp>

namespace evo::gui {

struct App;

// Records the last ImGui item's rectangle under `name` (panels call it after their widgets).
void probe(const std::string& name);

class Script {
 public:
  // Throws InputError "FILE: line N: problem" for a malformed script.
  explicit Script(const std::string& file);

  // Called every frame between the backend's NewFrame and ImGui::NewFrame.
  void inject(App& app, ImGuiIO& io);
  // Called after the frame is drawn, before the swap (screenshots, checks).
  void after_frame();

  bool done() const { return pc_ >= steps_.size() || failed_; }
  bool failed() const { return failed_; }
  // A screenshot is taken at the end of this frame (so the panels must be drawn anew).
  bool screenshot_due() const { return !pending_screenshot_.empty(); }
  const std::string& error() const { return error_; }

 private:
  struct Step {
    std::string op;
    std::vector<std::string> args;
    int line = 0;
  };
  void fail(const Step& s, const std::string& why);
  void next();

  std::string file_;
  std::vector<Step> steps_;
  size_t pc_ = 0;
  int phase_ = 0;             // progress inside the current step
  double step_start_ = -1.0;  // wall time the current step began
  std::vector<ImVec2> drag_points_;
  bool hold_pointer_ = false;  // hover: the pointer stays at held_pointer_ every frame
  ImVec2 held_pointer_{0.0f, 0.0f};
  glm::vec3 point_{0.0f};    // point_floor's world point
  size_t measure_from_ = 0;  // measure_frames: the frame-time sample it began at
  size_t phases_from_ = 0;   // and the frame of app.phases
  bool failed_ = false;
  std::string error_;
  std::string pending_screenshot_;
};

// The value of a named quantity of the app's state for wait_until / expect; throws
// std::invalid_argument for an unknown name.
double script_quantity(const App& app, const std::string& name);

}  // namespace evo::gui
