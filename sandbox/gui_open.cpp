// Opening what the user gives: files on the command line, dropped on the window, or named by a
// script's drop step all come through open_files, at the start of a frame.
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_parse.h"
#include "gui_app.h"

namespace evo::gui {

namespace {

enum class FileKind { Creature, Path, Other };

bool ends_with(std::string s, const std::string& suffix) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// By name (docs/formats.md); a plain .json is a creature when it says so in "format"
// (creature files always do), else taken for a path, whose reader then judges it.
FileKind kind_of(const std::string& file) {
  if (ends_with(file, ".creature.json")) return FileKind::Creature;
  if (ends_with(file, ".path.json")) return FileKind::Path;
  if (!ends_with(file, ".json")) return FileKind::Other;
  try {
    // The guarded parser, as every reader: a deeply nested file costs nothing here either.
    const JsonParseResult parsed = parse_json_guarded(read_file(file, 8u << 20));
    if (parsed.ok && parsed.value.is_object()) {
      const auto format = parsed.value.find("format");
      if (format != parsed.value.end() && *format == "evoquarium-creature") return FileKind::Creature;
    }
  } catch (const InputError&) {
    // Unreadable: the path reader says so, naming the file.
  }
  return FileKind::Path;
}

}  // namespace

void open_files(App& app, const std::vector<std::string>& files) {
  for (const std::string& f : files) {
    switch (kind_of(f)) {
      case FileKind::Creature: open_creature_file(app, f); break;
      case FileKind::Path:
        // A creature with a brain follows the path it is given (as one opened onto a path does).
        if (load_path_file(app, f) && app.has_creature && !app.creature.brains.empty() && !app.follow_path) {
          app.follow_path = true;
          app.brain_index = std::max(app.brain_index, 0);
          restart_live(app);
        }
        break;
      case FileKind::Other:
        app.say(input_message(f, "", "not a creature (.creature.json) or path (.path.json) file"), true);
        break;
    }
  }
}

void open_dropped(App& app) {
  if (app.dropped.empty()) return;
  const std::vector<std::string> files = std::move(app.dropped);
  app.dropped.clear();
  open_files(app, files);
}

void install_drop_callback(App& app) {
  glfwSetWindowUserPointer(app.window, &app);
  // Called from inside glfwPollEvents: only queue; the frame loop opens them.
  glfwSetDropCallback(app.window, [](GLFWwindow* window, int count, const char** paths) {
    App* a = static_cast<App*>(glfwGetWindowUserPointer(window));
    if (!a) return;
    for (int i = 0; i < count; ++i) a->dropped.emplace_back(paths[i]);
  });
}

}  // namespace evo::gui
