#pragma once
// The windowed sandbox (sandbox/gui_*.cpp, built when EVQ_GUI is on).
#include <string>
#include <vector>

namespace evo::gui {

struct Options {
  bool demo = false;           // open on a bundled creature following a preset path, then
                               // (without a script) loop the unattended demo (gui_demo_loop.cpp)
  int demo_loops = 0;          // the demo ends after this many loops (0: never)
  double demo_seconds = 30.0;  // length of each phase of a demo loop
  int frames = -1;             // quit after this many frames (-1: run until closed)
  std::string screenshot;      // save the last frame here (PNG)
  std::string script;          // drive the UI from this script (tests, see gui_script.h)
  std::string out_dir = ".";   // where exports, saved paths and creatures go by default
  int width = 1280, height = 720;
  std::string record;      // record the tank from the first frame into this MP4
  bool record_ui = false;  // the video shows the panels too (else the tank alone)
  int record_fps = 30;
  std::vector<std::string> files;  // creature and path files to open, in order
};

// True when a window can be opened: DISPLAY is set and GLFW initialises.
bool display_available();

// A --record target is checked before any window opens: false after a one-line error naming
// the file (missing folder, not writable, not .mp4, no H.264 encoder).
bool record_target_ok(const Options& options);

// Opens the window and runs until closed (or `frames`); returns the exit code.
int run(const Options& options);

}  // namespace evo::gui
