// The windowed sandbox end to end, under a virtual X display (xvfb-run, Mesa's llvmpipe):
// screenshots checked pixel by pixel, and a scripted session that clicks through the whole
// workflow. Each test starts the real evoquarium binary; xvfb-run -a picks a free display, so
// tests can run in parallel.

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "brain/torso.h"
#include "brain/train_files.h"
#include "brain/train_run.h"
#include "brain/training_run.h"
#include "core/atomic_file.h"
#include "evolve/checkpoint.h"
#include "evolve/evaluator.h"
#include "evolve/evolution.h"
#include "genome/creature_file.h"
#include "genome/expand.h"
#include "picture.h"
#include "scratch_dir.h"
#include "window_run.h"

namespace {

namespace fs = std::filesystem;

using evo::test::CommandResult;
using evo::test::load_png;
using evo::test::Picture;
using evo::test::Rgb;
using evo::test::run_in_window;
using evo::test::under_xvfb;

// Hue (turns) and saturation of a colour.
void hue_sat(const Rgb& c, double* hue, double* sat) {
  const double mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b}), d = mx - mn;
  *sat = mx > 0 ? d / mx : 0;
  double h = 0;
  if (d > 1e-9) {
    if (mx == c.r) h = std::fmod((c.g - c.b) / d + 6.0, 6.0);
    else if (mx == c.g) h = (c.b - c.r) / d + 2.0;
    else h = (c.r - c.g) / d + 4.0;
  }
  *hue = h / 6.0;
}

// The names of a binary glTF's animations, from its JSON chunk (the glTF 2.0 binary layout: a 12-byte
// header "glTF", version, length; then chunk length, chunk type "JSON", the JSON text). Empty
// if the file is not a binary glTF.
std::vector<std::string> glb_animation_names(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char header[20] = {};
  if (!in.read(header, sizeof header) || std::string(header, 4) != "glTF" || std::string(header + 16, 4) != "JSON")
    return {};
  uint32_t json_length = 0;
  std::memcpy(&json_length, header + 12, 4);
  std::string text(json_length, '\0');
  if (!in.read(text.data(), std::streamsize(json_length))) return {};
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  std::vector<std::string> names;
  if (doc.is_object() && doc.contains("animations"))
    for (const auto& a : doc["animations"]) names.push_back(a.value("name", ""));
  return names;
}

TEST(Gui, TheDemoOpensOnTheBundledBrainFollowingTheSCurve) {
  // The README's caption and screenshot: the demo follows the S-curve, a path the bundled
  // brain never saw (it was trained on train-turns).
  const evo::test::ScratchDir scratch("gui_demo");
  const CommandResult r = run_in_window(under_xvfb("--demo --frames 3 --out-dir " + scratch.path().string()));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("path \"S-curve:"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("path \"circle"), std::string::npos) << r.out;
}

TEST(Gui, TheTankLooksLikeWaterWithSandAndACreatureInTheMiddle) {
  const evo::test::ScratchDir scratch("gui_shot");
  const fs::path& dir = scratch.path();
  const fs::path shot = dir / "tank.png";
  // No --demo: the bundled creature swims straight, with no path (whose yellow would count
  // as creature below). Its colour is creature_colour(0), a coral.
  const CommandResult r =
      run_in_window(under_xvfb("--frames 45 --out-dir " + dir.string() + " --screenshot " + shot.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("frame time median"), std::string::npos) << r.out;
  const Picture img = load_png(shot);
  ASSERT_EQ(img.w, 1280);
  ASSERT_EQ(img.h, 720);

  // Between the side panels: water above (blue over red), sand below (warm: red over blue).
  const Rgb water = img.mean(440, 80, 840, 110);
  EXPECT_GT(water.b, water.r + 25) << water.r << " " << water.g << " " << water.b;
  const Rgb sand = img.mean(440, 600, 840, 660);
  EXPECT_GT(sand.r, sand.b + 15) << sand.r << " " << sand.g << " " << sand.b;
  EXPECT_GT(sand.r, 90);

  // Not one flat colour: the tank has structure everywhere.
  double sum = 0, sum2 = 0;
  for (int y = 80; y < 660; y += 2)
    for (int x = 440; x < 840; x += 2) {
      const Rgb c = img.at(x, y);
      const double l = 0.3 * c.r + 0.6 * c.g + 0.1 * c.b;
      sum += l;
      sum2 += l * l;
    }
  const double n = (580.0 / 2) * (400.0 / 2);
  EXPECT_GT(std::sqrt(sum2 / n - (sum / n) * (sum / n)), 12.0);

  // The creature: saturated coral pixels, which neither water nor sand nor scenery has,
  // gathered near the middle where the camera follows it.
  int count = 0;
  double cx = 0, cy = 0;
  for (int y = 80; y < 660; ++y)
    for (int x = 400; x < 880; ++x) {
      double h, s;
      hue_sat(img.at(x, y), &h, &s);
      if (s > 0.5 && (h < 0.08 || h > 0.93)) {
        ++count;
        cx += x;
        cy += y;
      }
    }
  ASSERT_GT(count, 400);
  cx /= count;
  cy /= count;
  EXPECT_NEAR(cx, 640.0, 200.0);
  EXPECT_NEAR(cy, 360.0, 160.0);
}

TEST(Gui, ThePanelsDrawnOnceIntoTheirLayerLookAsDrawnStraightIntoTheWindow) {
  const evo::test::ScratchDir scratch("gui_ui_layer");
  const fs::path& dir = scratch.path();
  // No input and a refresh longer than the run: the layer is drawn in the first frame and
  // for the screenshot (which draws it anew), and reused in every frame between.
  const fs::path layered = dir / "layered.png", direct = dir / "direct.png";
  {
    std::ofstream(dir / "layer.script") << "set ui_refresh_ms 1000000\nframes 30\nexpect ui_draws == 1\n"
                                        << "screenshot " << layered.string() << "\nframes 2\nexpect ui_draws == 2\n";
    std::ofstream(dir / "direct.script") << "frames 31\nexpect ui_draws == 0\nscreenshot " << direct.string()
                                         << "\nframes 2\n";
  }
  for (const char* script : {"layer.script", "direct.script"}) {
    const CommandResult r =
        run_in_window(under_xvfb("--script " + (dir / script).string() + " --out-dir " + dir.string()));
    ASSERT_EQ(r.code, 0) << script << ": " << r.out;
  }
  const Picture a = load_png(layered), b = load_png(direct);
  ASSERT_EQ(a.w, 1280);
  ASSERT_EQ(b.w, 1280);
  // Inside the panels (the Evolution and Stages panels' text and buttons; the tank shows
  // through their 80 % background, and swims on between the two runs): the same colours.
  for (const auto& box : {std::vector<int>{20, 40, 370, 260}, std::vector<int>{930, 40, 1250, 320}}) {
    const Rgb pa = a.mean(box[0], box[1], box[2], box[3]), pb = b.mean(box[0], box[1], box[2], box[3]);
    EXPECT_NEAR(pa.r, pb.r, 3.0) << box[0];
    EXPECT_NEAR(pa.g, pb.g, 3.0) << box[0];
    EXPECT_NEAR(pa.b, pb.b, 3.0) << box[0];
    // Text: bright pixels, in both.
    int bright_a = 0, bright_b = 0;
    for (int y = box[1]; y < box[3]; ++y)
      for (int x = box[0]; x < box[2]; ++x) {
        bright_a += a.at(x, y).r > 180 && a.at(x, y).g > 180;
        bright_b += b.at(x, y).r > 180 && b.at(x, y).g > 180;
      }
    EXPECT_GT(bright_b, 200) << box[0];
    EXPECT_NEAR(double(bright_a), double(bright_b), 0.1 * bright_b) << box[0];
  }
}

TEST(Gui, ThePanelsDrawnAgainOnlyWhereTheyChangedLookAsAWholeDrawing) {
  const evo::test::ScratchDir scratch("gui_ui_partial");
  const std::string script = std::string(EVQ_SOURCE_DIR) + "/tests/render/ui_partial.script";
  const CommandResult r = run_in_window(under_xvfb("--script " + script + " --out-dir " + scratch.path().string()));
  // The script's expects: every partial update (evolution running, the pointer moving) has
  // the same pixels as the whole drawing, and together they drew under half the layer.
  ASSERT_EQ(r.code, 0) << r.out;
}

TEST(Gui, TheRenderThreadKeepsACoreThatNoBackgroundThreadRunsOn) {
  if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "one core: nothing to reserve";
  const evo::test::ScratchDir scratch("gui_cpus");
  const std::string script = std::string(EVQ_SOURCE_DIR) + "/tests/render/cpus.script";
  const CommandResult r = run_in_window(under_xvfb("--script " + script + " --out-dir " + scratch.str()));
  ASSERT_EQ(r.code, 0) << r.out;  // the script's expects: a core reserved, 3+ background threads off it
  // EVQ_RENDER_CPU=any leaves every thread on every core.
  const fs::path any = scratch.path() / "any.script";
  std::ofstream(any) << "frames 3\nexpect render_cpu == -1\n";
  const CommandResult a =
      run_in_window("EVQ_RENDER_CPU=any " + under_xvfb("--script " + any.string() + " --out-dir " + scratch.str()));
  ASSERT_EQ(a.code, 0) << a.out;
}

TEST(Gui, TheTankShowsTheGenerationAndAClickOnOnePutsItOnStage) {
  const evo::test::ScratchDir scratch("gui_tank");
  const fs::path& dir = scratch.path();
  const fs::path shot = dir / "tank.png";
  const std::string script = std::string(EVQ_SOURCE_DIR) + "/tests/render/tank.script";
  const CommandResult r =
      run_in_window(under_xvfb("--script " + script + " --out-dir " + dir.string() + " --screenshot " + shot.string()));
  // The script's expects hold: 16 swim, hovering rank 5 finds it, a click on it puts it on
  // stage (its Population row selected) and Keep applies to it.
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("kept rank 5 of generation"), std::string::npos) << r.out;

  // Many creatures, told apart by their saturated colours (the water is blue-green and dim,
  // the sand pale): count separate blobs of such pixels between the side panels.
  const Picture img = load_png(shot);
  ASSERT_EQ(img.w, 1280);
  ASSERT_EQ(img.h, 720);
  const int x0 = 400, x1 = 910, y0 = 80, y1 = 660, w = x1 - x0, h = y1 - y0;
  std::vector<int> label(size_t(w) * size_t(h), 0);
  auto creature_like = [&](int x, int y) {
    double hue, sat;
    const Rgb c = img.at(x, y);
    hue_sat(c, &hue, &sat);
    return sat > 0.45 && std::max({c.r, c.g, c.b}) > 60;
  };
  int blobs = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (label[size_t(y * w + x)] || !creature_like(x0 + x, y0 + y)) continue;
      // Flood fill, 8-connected; a blob of a few pixels is noise.
      std::vector<std::pair<int, int>> stack{{x, y}};
      label[size_t(y * w + x)] = -1;
      int size = 0;
      while (!stack.empty()) {
        const auto [px, py] = stack.back();
        stack.pop_back();
        ++size;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int qx = px + dx, qy = py + dy;
            if (qx < 0 || qy < 0 || qx >= w || qy >= h || label[size_t(qy * w + qx)]) continue;
            if (!creature_like(x0 + qx, y0 + qy)) continue;
            label[size_t(qy * w + qx)] = -1;
            stack.emplace_back(qx, qy);
          }
      }
      blobs += size >= 12;
    }
  EXPECT_GE(blobs, 6) << "creature-coloured blobs between the panels";
}

TEST(Gui, AFileBringsBackTheSingleCreatureAndAPopulationRowTheGeneration) {
  const evo::test::ScratchDir scratch("gui_tank_modes");
  const std::string script = std::string(EVQ_SOURCE_DIR) + "/tests/render/tank_modes.script";
  const CommandResult r = run_in_window(under_xvfb("--script " + script + " --out-dir " + scratch.str()));
  ASSERT_EQ(r.code, 0) << r.out;  // the script's expects hold
  EXPECT_NE(r.out.find("opened "), std::string::npos) << r.out;
}

TEST(Gui, AScriptedSessionClicksThroughTheWholeWorkflow) {
  const evo::test::ScratchDir scratch("gui_workflow");
  const fs::path& dir = scratch.path();
  const fs::path shot = dir / "end.png";
  const std::string script = std::string(EVQ_SOURCE_DIR) + "/tests/render/workflow.script";
  // A quarter-resolution scene (the UI stays full size): the session is about the clicks, and
  // the software renderer's time goes to evolution and training instead.
  const CommandResult r =
      run_in_window("EVQ_RENDER_SCALE=0.25 " +
                    under_xvfb("--script " + script + " --out-dir " + dir.string() + " --screenshot " + shot.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  // What the clicks did, as the sandbox reported it.
  EXPECT_NE(r.out.find("evolution started: population 16"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("kept rank 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("unkept rank 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("saved 1 kept creature to"), std::string::npos) << r.out;
  int saved = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir / "kept", ec))
    saved += e.path().string().find(".creature.json") != std::string::npos;
  EXPECT_EQ(saved, 1);
  // The stopped run is on disk up to its last whole generation, the kept creature pinned.
  const evo::EvolutionState run = evo::load_checkpoint((dir / "evolution-001" / "checkpoint.json").string());
  EXPECT_GE(run.generation, 1);
  EXPECT_EQ(run.settings.trial.sim.drag_model, evo::DragModel::Paper);
  EXPECT_EQ(run.settings.trial.sim.physics, evo::Physics::Muscle);
  EXPECT_EQ(
      std::count_if(run.population.begin(), run.population.end(), [](const evo::Individual& i) { return i.pinned; }),
      1);
  EXPECT_NE(r.out.find("training a brain"), std::string::npos) << r.out;
  // The default recipe trains on generated paths (as `train`); the brain then follows the sketch.
  EXPECT_NE(r.out.find("brain \"follow\" trained on curriculum: 3 generated paths"), std::string::npos) << r.out;
  // The trained creature was saved as soon as training ended, with the run's statistics.
  const evo::Creature trained = evo::load_creature((dir / "training-001" / "best.creature.json").string());
  ASSERT_EQ(trained.brains.size(), 1u);
  EXPECT_EQ(trained.brains[0].name, "follow");
  EXPECT_EQ(trained.brains[0].trained_on, "curriculum: 3 generated paths of 10 BL a generation, seed 1");
  EXPECT_EQ(trained.brains[0].layout, "bend");
  EXPECT_TRUE(fs::exists(dir / "training-001" / "generations.csv"));
  // The export is a real binary glTF and holds both clips: the creature follows the sketch
  // with its new brain, so "follow" comes after "swim".
  const fs::path glb = dir / "creature.glb";
  ASSERT_TRUE(fs::exists(glb)) << r.out;
  EXPECT_EQ(glb_animation_names(glb), (std::vector<std::string>{"swim", "follow"}));
  EXPECT_TRUE(fs::exists(dir / "creature.path.json"));  // the sketch the follow clip used
  const Picture img = load_png(shot);
  EXPECT_EQ(img.w, 1280);
}

TEST(Gui, TheEvolutionPanelKeepsEveryValueTheEngineTakes) {
  const evo::test::ScratchDir scratch("gui_setting_bounds");
  const std::string script = std::string(EVQ_SOURCE_DIR) + "/tests/render/setting_bounds.script";
  const CommandResult r = run_in_window("EVQ_RENDER_SCALE=0.25 " +
                                        under_xvfb("--script " + script + " --out-dir " + scratch.path().string()));
  ASSERT_EQ(r.code, 0) << r.out;  // the script's expects hold: both bounds kept, beyond them clamped
}

TEST(Gui, TheSteeringTermSetInTheEvolutionPanelIsTheRunsFitness) {
  const evo::test::ScratchDir scratch("gui_steering");
  const fs::path& dir = scratch.path();
  const std::string script = std::string(EVQ_SOURCE_DIR) + "/tests/render/steering.script";
  const CommandResult r =
      run_in_window("EVQ_RENDER_SCALE=0.25 " + under_xvfb("--script " + script + " --out-dir " + dir.string()));
  ASSERT_EQ(r.code, 0) << r.out;  // the script's expects hold: off, then the run's own aim
  EXPECT_NE(r.out.find("steering aim 2 BL at 1 BL/s over 2 commands, power 1, saved to "), std::string::npos) << r.out;
  const evo::EvolutionState st = evo::load_checkpoint((dir / "evolution-001" / "checkpoint.json").string());
  EXPECT_EQ(st.settings.trial.steer.radius_bl, 2.0);
  EXPECT_EQ(st.settings.trial.steer.samples, 2);
  EXPECT_EQ(st.settings.trial.steer.power, 1.0);
  EXPECT_EQ(st.generation, 1);
  // The engine's run for the same settings is the panel's, bit for bit.
  evo::EvolutionState unbroken = evo::start_evolution(st.settings);
  evo::ThreadEvaluator ev(2);
  while (!unbroken.finished()) evo::run_generation(unbroken, ev);
  EXPECT_EQ(evo::population_hash(unbroken.population), evo::population_hash(st.population));
}

// "from the stage": the run's generation 0 holds the creature on stage and its mutants, as
// `evolve --from` would; a servo-era creature is refused (the script's expects).
TEST(Gui, StartFromTheStageBreedsOnFromTheCreatureOnStage) {
  const evo::test::ScratchDir scratch("gui_breed_on");
  const fs::path& dir = scratch.path();
  const std::string script = std::string(EVQ_SOURCE_DIR) + "/tests/render/breed_on.script";
  const CommandResult r = run_in_window(std::string("cd ") + EVQ_SOURCE_DIR + " && EVQ_RENDER_SCALE=0.25 " +
                                        under_xvfb("--script " + script + " --out-dir " + dir.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find(", bred on from skipper, saved to "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cannot breed on from darter: physics: servo, the run breeds in muscle"), std::string::npos)
      << r.out;
  const evo::EvolutionState st = evo::load_checkpoint((dir / "evolution-001" / "checkpoint.json").string());
  ASSERT_EQ(st.population.size(), 6u);
  const evo::Creature skipper =
      evo::load_creature(std::string(EVQ_SOURCE_DIR) + "/assets/creatures/skipper.creature.json");
  evo::Creature founder = skipper;
  int founders = 0;
  for (const evo::Individual& ind : st.population) founders += ind.origin == evo::Origin::Founder;
  EXPECT_EQ(founders, 6);
  // One of them is the creature itself, unchanged.
  bool holds_it = false;
  for (const evo::Individual& ind : st.population) {
    founder.genome = ind.genome;
    holds_it = holds_it || evo::creature_to_json_text(founder) == evo::creature_to_json_text(skipper);
  }
  EXPECT_TRUE(holds_it);
}

TEST(Gui, TheFastRecipeChosenInTheTrainingPanelTrainsWhatTrainRecipeFastTrains) {
  const evo::test::ScratchDir scratch("gui_recipe");
  const fs::path& dir = scratch.path();
  const std::string script = std::string(EVQ_SOURCE_DIR) + "/tests/render/recipe.script";
  // From the repository's root: the script drops swift by its path there.
  const CommandResult r = run_in_window(std::string("cd ") + EVQ_SOURCE_DIR + " && EVQ_RENDER_SCALE=0.25 " +
                                        under_xvfb("--script " + script + " --out-dir " + dir.string()));
  ASSERT_EQ(r.code, 0) << r.out;  // the script's expects hold: the combo chose fast, no error
  EXPECT_NE(r.out.find("on generated paths (recipe fast)"), std::string::npos) << r.out;
  const fs::path run_dir = dir / "training-001";
  const evo::TrainState st = evo::load_train_checkpoint((run_dir / "checkpoint.json").string(), nullptr);
  EXPECT_EQ(st.settings.layout, evo::BrainLayout::Rudder);
  EXPECT_TRUE(st.settings.follow.fitness.relative);
  EXPECT_EQ(st.settings.follow.min_pace, 0.33);
  EXPECT_EQ(st.settings.hidden, 8);                            // two per motor with bends
  EXPECT_FALSE(fs::exists(run_dir / evo::kTrainingPathFile));  // the curriculum makes its own paths
  // The command line's run of the same recipe writes the same files, byte for byte.
  const std::string cli = (dir / "cli").string();
  const CommandResult t = evo::test::run_command(std::string(EVQ_BINARY) + " train --creature " + EVQ_SOURCE_DIR +
                                                 "/assets/creatures/swift.creature.json --recipe fast --population 6"
                                                 " --generations 1 --steps 150 --threads 2 --out " +
                                                 cli);
  ASSERT_EQ(t.code, 0) << t.out;
  for (const char* f : {"checkpoint.json", "generations.csv", "best.creature.json"})
    EXPECT_EQ(evo::read_file((run_dir / f).string()), evo::read_file(cli + "/" + f)) << f;
}

TEST(Gui, ACostBudgetSetInTheEvolutionPanelIsTheRunsFitness) {
  const evo::test::ScratchDir scratch("gui_cost_budget");
  const fs::path& dir = scratch.path();
  const std::string script = std::string(EVQ_SOURCE_DIR) + "/tests/render/cost_budget.script";
  const CommandResult r =
      run_in_window("EVQ_RENDER_SCALE=0.25 " + under_xvfb("--script " + script + " --out-dir " + dir.string()));
  ASSERT_EQ(r.code, 0) << r.out;  // the script's expects hold: off, then 0.3 for the run and after Continue
  EXPECT_NE(r.out.find("evolution started: population 10, 3 generations, seed 1, reactive water, cost of transport "
                       "budget 0.3, saved to "),
            std::string::npos)
      << r.out;
  // The run's own record: its checkpoint carries the budget, and its population is the
  // engine's for the same settings, budget included.
  const evo::EvolutionState st = evo::load_checkpoint((dir / "evolution-001" / "checkpoint.json").string());
  EXPECT_EQ(st.settings.trial.params.max_cost_of_transport, 0.3);
  EXPECT_EQ(st.generation, 3);  // three generations, then one more after Continue
  evo::EvolutionSettings same = st.settings;
  evo::EvolutionState unbroken = evo::start_evolution(same);
  evo::ThreadEvaluator ev(2);
  while (!unbroken.finished()) evo::run_generation(unbroken, ev);
  EXPECT_EQ(evo::population_hash(unbroken.population), evo::population_hash(st.population));
  // and the budget made a difference: without it the same seed breeds another population.
  same.trial.params.max_cost_of_transport = 0.0;
  evo::EvolutionState free = evo::start_evolution(same);
  while (!free.finished()) evo::run_generation(free, ev);
  EXPECT_NE(evo::population_hash(free.population), evo::population_hash(st.population));
}

TEST(Gui, TheCostBudgetIsGreyedForAServoRunItCannotApplyTo) {
  const evo::test::ScratchDir scratch("gui_cost_budget_servo");
  const fs::path& dir = scratch.path();
  // A servo-era run (a checkpoint written before muscles), one generation done.
  evo::EvolutionSettings servo;
  servo.population = 6;
  servo.generations = 1;
  servo.trial.steps = 100;
  servo.trial.sim.physics = evo::Physics::Servo;
  servo.trial.sim.drag_model = evo::DragModel::CrossFlow;  // the servo era's water
  evo::EvolutionState st = evo::start_evolution(servo);
  evo::ThreadEvaluator ev(2);
  evo::run_generation(st, ev);
  fs::create_directories(dir / "servo-run");
  evo::save_checkpoint((dir / "servo-run" / "checkpoint.json").string(), st);
  const fs::path shot = dir / "servo.png";
  std::ofstream(dir / "servo.script")
      << "set run_dir " << (dir / "servo-run").string() << "\n"
      << "set generations 2\nframes 3\nexpect cost_budget_possible == 1\n"
      << "click Evolution/Continue\nexpect errors == 0\nwait_until generations >= 2 60\n"
      << "expect cost_budget_possible == 0\nexpect cost_budget == 0\n"
      << "hover Evolution/max CoT\nframes 3\nscreenshot " << shot.string() << "\n"
      << "wait_until running == 0 60\nexpect errors == 0\n";
  const CommandResult r =
      run_in_window("EVQ_RENDER_SCALE=0.25 " +
                    under_xvfb("--script " + (dir / "servo.script").string() + " --out-dir " + dir.string()));
  ASSERT_EQ(r.code, 0) << r.out;  // muscle first; greyed once the servo run is continued
  EXPECT_NE(r.out.find("evolution continued after generation 0 of"), std::string::npos) << r.out;
  EXPECT_EQ(load_png(shot).w, 1280);
}

TEST(Gui, FInTheTanksGenerationFollowsTheSelectedCreatureAndFAgainFramesTheGroup) {
  const evo::test::ScratchDir scratch("gui_follow_camera");
  const std::string script = std::string(EVQ_SOURCE_DIR) + "/tests/render/follow_camera.script";
  const CommandResult r = run_in_window(under_xvfb("--script " + script + " --out-dir " + scratch.str()));
  // The script's expects hold: the group framed, then after F the camera's target on the
  // selected creature (inside the sphere that holds it), then the group again.
  ASSERT_EQ(r.code, 0) << r.out;
}

TEST(Gui, AScriptPressingAKeyItCannotNameIsAOneLineErrorNamingTheLine) {
  const evo::test::ScratchDir scratch("gui_bad_key");
  const fs::path script = scratch.path() / "bad_key.script";
  std::ofstream(script) << "frames 1\nkey F\nkey F1\n";
  const CommandResult r = run_in_window(under_xvfb("--script " + script.string() + " --out-dir " + scratch.str()));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(script.string() + ": line 3: unknown key F1 (a letter, a digit or space)"), std::string::npos)
      << r.out;
}

TEST(Gui, CreaturesDroppedFromFilesRaceTheirBrainsSideBySide) {
  const evo::test::ScratchDir scratch("gui_race_files");
  const fs::path shot = scratch.path() / "race.png";
  const std::string script = std::string(EVQ_SOURCE_DIR) + "/tests/render/race_files.script";
  // From the repository's root: the script drops files by their paths there.
  const CommandResult r = run_in_window(
      std::string("cd ") + EVQ_SOURCE_DIR + " && " +
      under_xvfb("--script " + script + " --out-dir " + scratch.str() + " --screenshot " + shot.string()));
  ASSERT_EQ(r.code, 0) << r.out;  // the script's expects hold: 4 racers of 2 creatures
  EXPECT_NE(r.out.find("race: 3 brain(s) of 2 creature(s) and the stage-1 gait of swift-follow on path"),
            std::string::npos)
      << r.out;
  // The darter races in the fourth lane's colour, a pink (creature_colour(4)) that neither
  // swift-follow's three lanes (coral, yellow, green) nor the blue-green water has.
  const Picture img = load_png(shot);
  ASSERT_EQ(img.w, 1280);
  int pink = 0;
  for (int y = 80; y < 660; ++y)
    for (int x = 400; x < 910; ++x) {
      double hue, sat;
      const Rgb c = img.at(x, y);
      hue_sat(c, &hue, &sat);
      pink += sat > 0.45 && std::max({c.r, c.g, c.b}) > 60 && hue > 0.8 && hue < 0.97;
    }
  EXPECT_GT(pink, 400);
}

TEST(Gui, TwoBodiesOfOneNameBothRaceAndTheSecondIsNumbered) {
  // swift-follow's body under the darter's name: another creature, not the darter again.
  const evo::test::ScratchDir scratch("gui_race_names");
  const fs::path dir = scratch.path();
  const std::string src = EVQ_SOURCE_DIR;
  nlohmann::json swift = nlohmann::json::parse(std::ifstream(src + "/assets/creatures/swift-follow.creature.json"));
  swift["name"] = "darter";
  std::ofstream(dir / "other-darter.creature.json") << swift.dump(2);
  std::ofstream(dir / "names.script") << "frames 3\ndrop " << src << "/assets/creatures/darter-follow.creature.json\n"
                                      << "frames 2\ndrop " << (dir / "other-darter.creature.json").string() << " "
                                      << src << "/assets/paths/hairpin.path.json\nframes 2\n"
                                      << "expect race_roster == 2\n"    // one per body, not one per name
                                      << "click Stages/racer darter\n"  // the first darter, beside the one on stage
                                      << "click Stages/racer darter\n"  // ticked again
                                      << "click Stages/Race\nwait_until race_creatures == 2 120\n"
                                      << "expect errors == 0\n";
  const CommandResult r =
      run_in_window(under_xvfb("--script " + (dir / "names.script").string() + " --out-dir " + dir.string()));
  ASSERT_EQ(r.code, 0) << r.out;
}

TEST(Gui, AKeptCreatureTrainedHereRacesBesideAnotherAndComesBackWithItsBrain) {
  const evo::test::ScratchDir scratch("gui_race_kept");
  const std::string script = std::string(EVQ_SOURCE_DIR) + "/tests/render/race_kept.script";
  // A quarter-resolution scene: the time goes to evolution and training (as the workflow's).
  const CommandResult r =
      run_in_window("EVQ_RENDER_SCALE=0.25 " + under_xvfb("--script " + script + " --out-dir " + scratch.str() +
                                                          " --screenshot " + (scratch.path() / "race.png").string()));
  ASSERT_EQ(r.code, 0) << r.out;  // the script's expects hold: two bodies in the race, then the kept one's brain
  EXPECT_NE(r.out.find("race: 1 brain(s) of 2 creature(s) and the stage-1 gait of gen"), std::string::npos) << r.out;
  // Save kept wrote the kept creature with the brain trained for it.
  std::vector<evo::Creature> kept;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(scratch.path() / "kept", ec))
    kept.push_back(evo::load_creature(e.path().string()));
  ASSERT_EQ(kept.size(), 1u);
  ASSERT_EQ(kept[0].brains.size(), 1u);
  EXPECT_EQ(kept[0].brains[0].name, "follow");
}

TEST(Gui, AnEvolutionIsSavedAsItGoesAndContinuesWhereItStopped) {
  const evo::test::ScratchDir scratch("gui_continue");
  const fs::path& dir = scratch.path();
  const std::string script = std::string(EVQ_SOURCE_DIR) + "/tests/render/continue.script";
  const CommandResult r =
      run_in_window("EVQ_RENDER_SCALE=0.25 " + under_xvfb("--script " + script + " --out-dir " + dir.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  const fs::path run_dir = dir / "evolution-001";
  EXPECT_NE(r.out.find("saved to " + run_dir.string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("evolution continued after generation 2 of " + run_dir.string() + ", up to 5"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("no-such-run/checkpoint.json: cannot read"), std::string::npos) << r.out;
  // The saved run is the five generations: three, then two more on the same state.
  const evo::EvolutionState st = evo::load_checkpoint((run_dir / "checkpoint.json").string());
  EXPECT_EQ(st.generation, 4);
  EXPECT_EQ(st.history.size(), 5u);
  EXPECT_EQ(st.settings.population, 10);
  EXPECT_TRUE(fs::exists(run_dir / "best.creature.json"));
  EXPECT_TRUE(fs::exists(run_dir / "generations.csv"));
  // The same five generations as an unbroken run of the command line's engine.
  evo::EvolutionSettings s = st.settings;
  evo::EvolutionState unbroken = evo::start_evolution(s);
  evo::ThreadEvaluator ev(2);
  while (!unbroken.finished()) evo::run_generation(unbroken, ev);
  EXPECT_EQ(evo::population_hash(unbroken.population), evo::population_hash(st.population));
  EXPECT_FALSE(fs::exists(dir / "evolution-002"));
}

TEST(Gui, AStageTwoRunIsSavedAsItGoesAndContinuesWhereItStopped) {
  const evo::test::ScratchDir scratch("gui_continue_training");
  const fs::path& dir = scratch.path();
  const fs::path shot = dir / "end.png";
  const std::string script = std::string(EVQ_SOURCE_DIR) + "/tests/render/continue_training.script";
  const CommandResult r =
      run_in_window("EVQ_RENDER_SCALE=0.25 " +
                    under_xvfb("--script " + script + " --out-dir " + dir.string() + " --screenshot " + shot.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  const fs::path run_dir = dir / "training-001";
  EXPECT_NE(r.out.find("brain \"follow\" trained on circle"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("training continued after generation 1 of " + run_dir.string() + ", up to 4"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("no-such-run/checkpoint.json: cannot read"), std::string::npos) << r.out;
  // The saved run is the four generations: two, then two more on the same state.
  const evo::TrainState st = evo::load_train_checkpoint((run_dir / "checkpoint.json").string(), nullptr);
  EXPECT_EQ(st.generation, 3);
  EXPECT_EQ(st.settings.population, 6);
  const evo::Creature trained = evo::load_creature((run_dir / "best.creature.json").string());
  ASSERT_EQ(trained.brains.size(), 1u);  // replaced, not added beside the bundled one
  EXPECT_EQ(trained.brains[0].name, "follow");
  EXPECT_EQ(trained.brains[0].trained_on.rfind("circle", 0), 0u) << trained.brains[0].trained_on;  // the preset's name
  // The same files as an unbroken run of the command line's loop on the path the run saved.
  const evo::Creature darter =
      evo::load_creature(std::string(EVQ_SOURCE_DIR) + "/assets/creatures/darter-follow.creature.json");
  const evo::Path path = evo::load_path((run_dir / evo::kTrainingPathFile).string());
  const evo::BodyPlan plan = evo::expand(darter.genome);
  const evo::FollowCourse course = evo::make_course(plan, evo::probe_creature(plan, evo::creature_sim(darter)), path);
  evo::TrainSettings s = st.settings;
  s.follow.sim = evo::creature_sim(darter);
  evo::TrainState unbroken = evo::start_training(s, course.dof);
  evo::TrainRunOptions o;
  o.out_dir = (dir / "unbroken").string();
  o.trained_on = path.name;  // saved with the path
  o.threads = 2;
  o.show_progress = false;
  evo::run_training(unbroken, course, darter, o);
  for (const char* f : {"checkpoint.json", "generations.csv", "best.creature.json"})
    EXPECT_EQ(evo::read_file((run_dir / f).string()), evo::read_file(o.out_dir + "/" + f)) << f;
  EXPECT_FALSE(fs::exists(dir / "training-002"));
  EXPECT_EQ(load_png(shot).w, 1280);
}

TEST(Gui, APresetInBodyLengthsTakesTheSizeOfTheCreatureOnStage) {
  const evo::test::ScratchDir scratch("gui_path_units");
  const std::string script = std::string(EVQ_SOURCE_DIR) + "/tests/render/path_units.script";
  const CommandResult r = run_in_window(under_xvfb("--script " + script + " --out-dir " + scratch.str()));
  ASSERT_EQ(r.code, 0) << r.out;  // the script's expects hold (40 BL square, metres circle)
  EXPECT_NE(r.out.find("81 points, in body lengths"), std::string::npos) << r.out;
}

TEST(Gui, ABrokenShaderIsAOneLineErrorNamingTheFile) {
  const evo::test::ScratchDir scratch("gui_shader");
  const fs::path& dir = scratch.path();
  for (const auto& e : fs::directory_iterator(std::string(EVQ_SOURCE_DIR) + "/shaders"))
    fs::copy_file(e.path(), dir / e.path().filename());
  std::ofstream(dir / "capsule_fs.glsl") << "#version 330 core\nvoid main() { this is not glsl }\n";
  const CommandResult r = run_in_window("EVQ_SHADER_DIR=" + dir.string() + " " + under_xvfb("--frames 2"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("capsule_fs.glsl: "), std::string::npos) << r.out;
}

TEST(Gui, WithoutADisplayItSaysSoInOneLineAndStartsTheHeadlessDemo) {
  // The headless demo itself runs for minutes (cmd_demo.cpp, tested there): two seconds are
  // enough to see which way main() went.
  const CommandResult r = run_in_window(std::string("timeout 2 env -u DISPLAY ") + EVQ_BINARY + " --frames 5");
  const std::string first = r.out.substr(0, r.out.find('\n'));
  EXPECT_NE(first.find("no display"), std::string::npos) << r.out;
  EXPECT_NE(first.find("headless demo"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("frame time"), std::string::npos);  // no window ran
}

}  // namespace
