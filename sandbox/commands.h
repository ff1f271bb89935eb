#pragma once
// The command line: each subcommand lives in its own cmd_*.cpp and registers itself here.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/settings_table.h"
#include "genome/creature.h"
#include "sim/swimmer.h"

namespace evo::cli {

// What a subcommand returns to main: its CLI11 app, and what to run when it is chosen.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command add_demo(CLI::App& root);        // cmd_demo.cpp: the headless demo
Command add_random(CLI::App& root);      // cmd_random.cpp
Command add_check(CLI::App& root);       // cmd_check.cpp
Command add_evolve(CLI::App& root);      // cmd_evolve.cpp: stage-1 evolution
Command add_swim(CLI::App& root);        // cmd_swim.cpp: swim a creature straight, report its speed
Command add_export(CLI::App& root);      // cmd_export.cpp: glTF 2.0 export of an animated creature
Command add_train(CLI::App& root);       // cmd_train.cpp: stage-2 training of a path-following brain
Command add_follow(CLI::App& root);      // cmd_follow.cpp: follow a path with a brain, report how well
Command add_curriculum(CLI::App& root);  // cmd_curriculum.cpp: the generated training paths as files
Command add_course(CLI::App& root);      // cmd_course.cpp: a brain over many paths it never saw
Command add_targets(CLI::App& root);
Command add_turns(CLI::App& root);  // cmd_turns.cpp: how tightly a body can turn     // cmd_targets.cpp: a brain
                                    // steering to a jumping target

// The brain --brain NAME asks for, else the first; -1 for a creature without brains. Throws
// InputError "FILE: brains: no brain named ..." for a name it does not have (cmd_follow.cpp).
int brain_to_use(const Creature& creature, const std::string& name, const std::string& file);

// CLI::Range(lo, hi) for a real number that also refuses NaN: Range only compares, and NaN
// fails every comparison, so `--seconds nan` passed it and ran with NaN. Text that is not a
// number is left to CLI11's conversion, which names the option and the text.
inline CLI::Validator finite_range(double lo, double hi) {
  std::ostringstream description;
  description << "FLOAT in [" << lo << " - " << hi << "]";  // as CLI::Range prints it in --help
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0') return {};
        if (std::isfinite(v) && v >= lo && v <= hi) return {};
        std::ostringstream why;
        why << "Value " << text << " not in range " << lo << " to " << hi;
        return why.str();
      },
      description.str());
}

// A real number within `b` (an open end refused, NaN and infinities too): "Value 0 not in range
// (0, 100]", the interval as the engine's messages write it.
inline CLI::Validator in_bounds(const Bounds& b) {
  return CLI::Validator(
      [b](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0') return {};
        if (b.contains(v)) return {};
        return std::string("Value ").append(text).append(" not in range ").append(b.text());
      },
      std::string("FLOAT in ").append(b.text()));
}

// The option that sets settings field `f` (core/settings_table.h), named and range-checked as the
// table says, so the command line refuses exactly what the engine refuses.
template <class S, class T>
CLI::Option* add_field_option(CLI::App* app, const SettingField<S>& f, T& value, const std::string& help) {
  CLI::Option* option = app->add_option(f.option, value, help);
  if (f.kind == FieldKind::Integer) option->check(CLI::Range(int(f.bounds.lo), int(f.bounds.hi)));
  if (f.kind == FieldKind::Number) option->check(in_bounds(f.bounds));
  return option;
}

// The option that sets settings field `f`, bound to that field of `values` (which must outlive
// the parse): the options' values gather in a settings struct, and the given ones are copied
// onto the run's settings by copy_given_fields. Integer, unsigned and number fields only.
template <class S>
CLI::Option* add_field_option(CLI::App* app, const SettingField<S>& f, S& values, const std::string& help) {
  switch (f.kind) {
    case FieldKind::Integer: return add_field_option(app, f, f.integer_at(values), help);
    case FieldKind::Unsigned: return add_field_option(app, f, f.unsigned_at(values), help);
    case FieldKind::Number: return add_field_option(app, f, f.number_at(values), help);
    case FieldKind::Boolean:
    case FieldKind::Choice: break;
  }
  throw std::logic_error(std::string("add_field_option: ") + f.name + " is neither a number nor an integer");
}

// Every field of `table` that names an option must have been given one on `app` by
// add_field_option (or a special option of its own): a table row added without its help line
// stops the command from starting, so no field can be left without its option.
template <class S>
void require_field_options(const CLI::App* app, const SettingTable<S>& table, const char* command) {
  for (const SettingField<S>& f : table)
    if (*f.option && !app->get_option_no_throw(f.option))
      throw std::logic_error(std::string(command) + ": no option for the settings field " + f.name);
}

// The options of `table`'s fields that were given (`given(option)`), copied from `values` onto
// `s`: the rest of `s` (a recipe's settings, or the defaults) stays as it was.
template <class S, class Given>
void copy_given_fields(const SettingTable<S>& table, const Given& given, const S& values, S& s) {
  for (const SettingField<S>& f : table)
    if (*f.option && given(f.option)) f.copy(values, s);
}

// With --resume the checkpoint's settings rule, and an option given again that disagrees is
// refused: "CHECKPOINT: settings.FIELD: SAVED in the checkpoint, OPTION GIVEN given (omit it to
// resume)". The one wording for every such refusal (the table's rows and the special options).
inline InputError resume_refusal(const std::string& checkpoint, const std::string& field, const std::string& saved,
                                 const std::string& option, const std::string& given) {
  return InputError(
      input_message(checkpoint, "settings." + field,
                    saved + " in the checkpoint, " + option + " " + given + " given (omit it to resume)"));
}

// Every option of `table` given again, other than `except`, must agree with the saved value
// (resume_refusal).
template <class S, class Given>
void check_given_fields_agree(const SettingTable<S>& table, const Given& given, const S& values, const S& saved,
                              const std::string& checkpoint, const std::vector<std::string>& except = {}) {
  for (const SettingField<S>& f : table) {
    if (!*f.option || !given(f.option) || f.same(values, saved)) continue;
    if (std::find(except.begin(), except.end(), f.option) != except.end()) continue;
    throw resume_refusal(checkpoint, f.name, f.value_text(saved), f.option, f.value_text(values));
  }
}

// The same check for one option that is no table row (a flag, or a word for a boolean field),
// its values as integers.
inline void check_same(const CLI::App* app, const char* option, const std::string& checkpoint, const char* field,
                       long long given, long long saved) {
  if (app->count(option) && given != saved)
    throw resume_refusal(checkpoint, field, std::to_string(saved), option, std::to_string(given));
}

// --drag reactive|paper: the water model a stage-1 run evolves in (SimConfig::drag_model).
// `older` also offers the waters of older files (swim measures those creatures). The help
// lists each water with its description (sim/water.h).
inline void add_drag_option(CLI::App* app, DragModel& drag, bool older = false) {
  std::vector<std::string> names;
  std::string help = "Water model:";
  auto list = [&](DragModel d, const char* note) {
    names.push_back(drag_model_name(d));
    help += std::string("\n") + drag_model_name(d) + note + ": " + drag_model_description(d);
  };
  for (DragModel d : kWaters) list(d, d == SimConfig{}.drag_model ? " (the default)" : "");
  if (older)
    for (DragModel d : kOlderWaters) list(d, " (older files)");
  help += older ? "\nA creature swims in its own unless this is given" : "\nCreatures remember theirs";
  app->add_option_function<std::string>(
         "--drag", [&drag](const std::string& name) { parse_drag_model(name, &drag); }, help)
      ->check(CLI::IsMember(names));
}

}  // namespace evo::cli
