#pragma once
// The sandbox's state, shared by the frame loop (gui_app.cpp), the tank (gui_tank.cpp) and
// the panels (gui_panel_*.cpp). Only the render thread touches it; evolution, training,
// export and speed measurement run elsewhere and are only ever polled, never waited for.
#include <atomic>
#include <chrono>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/frame_phases.h"
#include "app/frame_stats.h"
#include "app/live_creature.h"
#include "app/path_editor.h"
#include "app/path_race.h"
#include "app/pointer_swim.h"
#include "app/population_table.h"
#include "app/resolution_governor.h"
#include "app/sim_thread.h"
#include "app/speed_meter.h"
#include "app/tank_generation.h"
#include "brain/path.h"
#include "brain/train_recipe.h"
#include "brain/training_run.h"
#include "evolve/evolution_run.h"
#include "genome/creature.h"
#include "gui.h"
#include "gui_cpus.h"
#include "render/renderer.h"
#include "render/ui_damage.h"
#include "render/ui_layer.h"
#include "scene/drawn_scene.h"
#include "scene/orbit_camera.h"
#include "scene/scene.h"
#include "video/video_writer.h"

struct GLFWwindow;

namespace evo::gui {
class DemoLoop;
}

namespace evo::gui {

// Jobs on their own threads. Unlike std::async, dropping a job's future never blocks the
// render loop; the count lets the app wait for the stragglers when it closes.
std::atomic<int>& running_jobs();
void wait_for_jobs();

// Runs `f` on a short-lived thread `nice` steps lower in CPU priority and off the render
// thread's core (gui_cpus.h), and waits for it (its exceptions come through). Threads that
// `f` starts inherit both (Linux keeps them per thread), so evolution, training and speed
// measurement yield to the render loop when cores are short, and still use every idle
// cycle of the other cores. Elsewhere `f` runs at normal priority.
void start_in_background(const std::function<void()>& f, int nice);
// Measured under Mesa's llvmpipe on 2 busy cores (population 60): frames 100 -> 55 ms median
// at nice 5, evolution ~45 % slower; at nice 10 it nearly stopped (5 evaluations/s).
inline constexpr int kEvolutionNice = 5;  // evolution and training runs
inline constexpr int kMeasureNice = 10;   // the Population table's speed column

template <class F>
auto start_job(F f) -> std::future<decltype(f())> {
  using R = decltype(f());
  std::packaged_task<R()> task(std::move(f));
  std::future<R> result = task.get_future();
  running_jobs().fetch_add(1);
  std::thread([t = std::move(task)]() mutable {
    leave_render_cpu();
    t();
    running_jobs().fetch_sub(1);
  }).detach();
  return result;
}

// A job whose result the render loop picks up when it is ready.
template <class T>
struct Pending {
  std::future<T> future;
  std::string what;
  bool active() const { return future.valid(); }
  bool ready() const { return future.valid() && future.wait_for(std::chrono::seconds(0)) == std::future_status::ready; }
};

// The bundled creatures the sandbox opens on (assets/creatures/<name>.creature.json): an
// honest swimmer (over 1.5 BL/s at any step, cost of transport under 0.3, no roll, no drift;
// README, Bundled creatures), and with --demo the best path follower.
inline constexpr const char* kFeaturedSwimmer = "skipper";
inline constexpr const char* kFeaturedFollower = "skipper-follow";

// The Evolution panel's first settings: the engine's (the paper's sizes scaled to a first
// look), with the phase genes and the fitness in body lengths on. Measured with the command
// line at the same size (evolve --population 60 --generations 40 --steps 600, seeds 1-3, 4-8 s
// each at --threads 2 on this 2-core machine, reactive water): 2.36 / 2.04 / 1.95 BL/s with both,
// 1.86 / 1.10 / 1.05 with neither (the paper's). In the drag-only water before it: 0.24 / 0.60 /
// 0.44 with both, 0.23 / 0.15 / 0.20 with neither.
inline EvolutionSettings sandbox_evolution_defaults() {
  EvolutionSettings s;
  s.phase_offsets = true;
  s.trial.params.in_body_lengths = true;
  return s;
}

// Whether a run of these settings may have a cost-of-transport budget: muscle physics only,
// servo motors report no work (validate_settings refuses a budget there; docs/stage1.md).
inline bool cost_budget_possible(const EvolutionSettings& s) { return s.trial.sim.physics == Physics::Muscle; }

// How often the panels are drawn again when nothing is touched: 10 times a second keeps the
// counters and the plot live; input (a hover, a click, typing) draws them at once.
inline constexpr int kUiRefreshMs = 100;

// The phases of a frame in the frame loop, in order; the render passes sit in the middle in
// Renderer::Pass order (kScene is the renderer's CPU side, or all of it without EVQ_PROFILE).
enum FramePhase {
  kPhaseUi,
  kPhaseTank,
  kPhaseScene,
  kPhaseFirstPass,
  kPhaseImgui = kPhaseFirstPass + Renderer::kPassCount,
  kPhaseRecord,
  kPhaseSwap
};
std::vector<std::string> frame_phase_names();

struct App {
  Options options;
  GLFWwindow* window = nullptr;
  std::unique_ptr<Renderer> renderer;
  OrbitCamera camera;
  bool follow_camera = true;
  bool framed = false;  // the camera has been framed on a creature once
  RenderScene scene;
  DrawnScene drawn;    // what the renderer draws of `scene` this frame (its storage kept)
  double clock = 0.0;  // wall seconds since start
  double frame_dt = 0.0;
  // The tank's clock: what the creatures swim and the water moves by. Each frame advances it by
  // the frame's wall time (at most 0.1 s), or, while recording, by exactly 1 / fps (tank_step).
  double tank_clock = 0.0;
  int frame = 0;
  FrameTimes frame_times;
  // Each frame's wall time by phase (frame_phase_names()); with EVQ_PROFILE the render
  // passes are timed apart (each waits for the renderer: for measuring only).
  FramePhases phases{frame_phase_names()};
  // The panels are drawn into ui_layer and reused until input comes or ui_refresh_ms have
  // passed (docs/decisions.md, Where a frame goes); 0: drawn every frame, straight into the
  // window (automated runs, unless a script sets ui_refresh_ms, and recordings without them).
  int ui_refresh_ms = kUiRefreshMs;
  std::unique_ptr<UiLayer> ui_layer;
  double ui_drawn_at = -1e9;                          // app clock, s
  int ui_draws = 0;                                   // times the layer was drawn (whole or in part)
  UiPicture ui_picture;                               // what the layer shows, to find what changed (render/ui_damage.h)
  double ui_pixels_drawn = 0, ui_pixels_offered = 0;  // drawn again, and the layer's size, summed
  bool ui_check = false;                              // scripts: compare every partial update with a whole drawing
  std::unique_ptr<UiLayer> ui_check_layer;
  int ui_checked = 0;
  long ui_mismatched = 0;  // pixels where a partial update and the whole drawing differed
  // Sets renderer->settings.render_scale from the frame times; empty: the scale is pinned
  // (EVQ_RENDER_SCALE, or an automated run that did not ask for it: see adapt_resolution).
  std::optional<ResolutionGovernor> governor;
  float sim_speed = 1.0f;  // playback rate of the live creature
  bool hide_ui = false;    // H: only the tank and the overlay (for the stage)

  // Evolution (Evolution and Population panels).
  EvolutionSettings settings = sandbox_evolution_defaults();
  int threads = 1;
  std::unique_ptr<EvolutionRun> run;
  EvolutionSettings run_settings;  // what `run` was started or continued with (settings may change after)
  std::shared_ptr<const EvolutionSnapshot> snapshot;      // shown (edited after a run ends)
  std::shared_ptr<const EvolutionSnapshot> run_snapshot;  // the run's, as last polled
  int snapshot_generation = -2;                           // of the rows below
  std::vector<PopulationRow> rows;
  int sort_column = 0;
  bool sort_ascending = true;
  std::unique_ptr<SpeedMeter> speed_meter;
  bool watch_best = true;  // the best of each generation swims, until one is picked
  // Where stage-1 runs are saved: each Start makes <out-dir>/evolution-NNN and the run writes its
  // checkpoint there after every generation (nothing is lost when the sandbox closes);
  // Continue reads the folder named here.
  char run_dir[512] = "";
  int stage = 1;          // which stage the Evolution panel shows and runs
  bool breed_on = false;  // Start breeds on from the creature on stage (evolve --from), not random genomes

  // The generation in the tank (gui_tank_generation.cpp): while a stage-1 run's creature is
  // on stage, the best tank_count of the generation shown swim together in lanes.
  int tank_count = 16;
  std::unique_ptr<TankGeneration> tank;
  std::vector<uint64_t> tank_ids;               // the entrants last handed to it, in lane order
  std::shared_ptr<const TankFrame> tank_frame;  // its poses as drawn this frame
  bool tank_shown = false;                      // the last frame showed the generation
  bool tank_following = false;                  // follow_camera as it was last frame
  float tank_framed_radius = 0.0f;              // of the group when the camera last framed it
  int tank_hovered = -1;                        // member under the pointer (-1: none)

  // Stage 2 (Stages panel; its run shows in the Evolution panel as stage 2). The settings start
  // from a recipe as `train`'s do (brain/train_recipe.h), the same default.
  TrainRecipe train_recipe = TrainRecipe::Paths;
  TrainSettings train_settings = recipe_settings(TrainRecipe::Paths);
  bool train_settings_of_run = false;  // Continue loaded a run's own settings: no recipe names them
  std::unique_ptr<TrainingRun> training;
  std::shared_ptr<const TrainingSnapshot> training_snapshot;
  Creature training_creature;  // the body being trained, as it was at the start
  uint64_t training_creature_id = 0;
  std::string training_brain_name = "follow";
  bool training_collected = false;  // its brain was added to the creature
  // The stage-2 twin of run_dir: each Train makes <out-dir>/training-NNN, which the run writes
  // after every generation as `evoquarium train --out` does; Continue reads the folder named here.
  char train_dir[512] = "";

  // The creature on stage: what swims in the tank, what Stages trains and Export writes.
  Creature creature;
  bool has_creature = false;
  std::string stage_body;    // body_key(creature): which racer is the one on stage
  uint64_t creature_id = 0;  // individual id (0: not from the current run)
  // The speed meter's key for the creature on stage: its id, or for a file (id 0) a hash of its
  // body (stage_body: the speed does not depend on name or brains) with the top bit set, so it
  // never meets a generation's ids.
  uint64_t stage_speed_key = 0;
  std::string creature_label;
  int brain_index = -1;      // -1: stage-1 gait, else creature.brains[i]
  bool follow_path = false;  // swim along the path (stage 2) or straight (stage 1)
  std::shared_ptr<LiveCreature> live;
  Pending<std::shared_ptr<LiveCreature>> pending_live;

  // Follow the pointer and the race (gui_pointer.cpp): each simulated on its own thread; while
  // either is on, `live` is empty and the frames below are what the tank shows.
  bool follow_pointer = false;
  bool racing = false;
  std::shared_ptr<SimThread<PointerSwim>> pointer;
  std::shared_ptr<const PointerSwim::Frame> pointer_frame;  // the latest read
  std::shared_ptr<SimThread<PathRace>> race;
  std::shared_ptr<const PathRace::Frame> race_frame;
  // Creatures with brains that came on stage from a file (opened, dropped, bundled) or got a
  // brain trained here, one per body (a later one of the same body replaces it; bodies that
  // share a name are told apart by a number): they race beside the one on stage, each brain
  // in a lane of its own, while `races` is on.
  struct Racer {
    Creature creature;
    std::string body;  // body_key(creature)
    bool races = true;
  };
  std::vector<Racer> racers;
  std::string pending_mode;  // what is being set up, if anything

  // The unattended demo loop (gui_demo_loop.cpp; --demo without --script).
  std::shared_ptr<DemoLoop> demo;

  // Path editor.
  PathEditor path;
  bool editing_path = false;
  std::string path_name = "sketch";
  // A path loaded in body lengths stays one: its points are scaled to the creature on stage
  // (and again when another comes on stage), and it is saved in body lengths.
  PathUnits path_units = PathUnits::Metres;
  double path_unit_m = 1.0;               // Path::unit_m of the points in the editor
  std::vector<std::string> path_presets;  // files in assets/paths/
  std::vector<std::string> bundled;       // files in assets/creatures/

  // Export.
  std::string export_file;
  bool export_skinned = false;
  Pending<std::string> pending_export;  // the written path, or throws

  // Recording (gui_record.cpp): the video being written, one frame per frame drawn.
  std::unique_ptr<VideoWriter> recorder;
  bool recorder_ui = false;                          // the recording being made shows the panels
  bool record_ui = false;                            // the checkbox: the next recording shows the panels
  std::vector<uint8_t> record_pixels;                // read-back buffer, kept between frames
  std::chrono::steady_clock::time_point record_due;  // when the next frame is due (pace_recording)

  // Files dropped on the window, given on the command line or by a script's drop: opened at
  // the start of the next frame (gui_open.cpp), never inside GLFW's callback.
  std::vector<std::string> dropped;

  // Messages for the status line (the last one, with the time it appeared).
  std::string message;
  bool message_error = false;
  double message_time = -1e9;
  std::vector<std::string> log;  // every message, for scripts and tests
  int errors = 0;                // how many of them were errors

  void say(const std::string& text, bool error = false);
};

// Lets the scene's render scale follow the frame times, from the renderer's default down to
// a third of the window (on), or puts it back to the default and keeps it there (off).
// EVQ_RENDER_SCALE wins: with it set, this only says so.
void adapt_resolution(App& app, bool on);
// Whether the panels' layer must be drawn again this frame (window size, input, a
// screenshot, or ui_refresh_ms since the last drawing).
bool ui_due(const App& app, const struct ImGuiIO& io, int width, int height, bool screenshot);
// gui_ui_layer.cpp: draws the panels into the layer again, only where they changed since the
// last drawing (whole: all of it, as for a screenshot).
void draw_ui_layer(App& app, int width, int height, bool whole);

// A new <out-dir>/<stem>-NNN for a run to save into (core/numbered_dir.h). Empty, with the
// one-line reason in *why, when it cannot be made: the run then goes on unsaved.
std::string new_run_folder(const App& app, const std::string& stem, std::string* why);

// gui_tank.cpp
void update_tank(App& app);        // live creature, camera follow, scene
void handle_tank_mouse(App& app);  // orbit, zoom, path sketching (when ImGui lets go)
// Puts `c` on stage (stage 1, or following the path when follow_path is set).
void set_creature(App& app, const Creature& c, uint64_t id, const std::string& label);
// Loads a path file into the editor (and onto the follower); false (and said) on bad input.
// A path in body lengths is scaled to the creature on stage.
bool load_path_file(App& app, const std::string& file);
// Loads a creature file onto the stage; one with brains follows the path with its first.
void open_creature_file(App& app, const std::string& file);
void restart_live(App& app);  // rebuilds the live creature from the current state
std::optional<Path> current_path(const App& app);

// gui_tank_generation.cpp
// Whether the tank shows the generation: a stage-1 run's creature is on stage (not a file),
// swimming straight, and no stage-2 run is under way.
bool tank_shows_generation(const App& app);
// Hands the tank the best tank_count of the generation shown (and the one on stage if it
// is not among them) and draws its latest poses into app.scene; frames the camera on the
// group, or follows the one on stage while follow_camera is on (F).
void update_tank_generation(App& app, float dt);
// Hover (a tooltip: rank, fitness, BL/s) and click (selects it as its Population row does)
// for the ray under the pointer; over_ui: the pointer is on a panel.
void tank_generation_pointer(App& app, const Ray& ray, bool over_ui);
// The member of the tank's frame with this rank (0 = best), or -1.
int tank_member_of_rank(const App& app, int rank);

// gui_record.cpp
// Starts recording the window into `file` (an .mp4), the panels too when with_ui; false (and
// said) when it cannot.
bool start_recording(App& app, const std::string& file, bool with_ui);
void stop_recording(App& app);  // finishes the file and says where it went
// How far the tank advances this frame: 1 / fps while recording, else the frame's wall time.
double tank_step(const App& app);
// Called after the scene is drawn (before_ui) and after the panels: adds the frame to the
// recording that wants that layer.
void record_frame(App& app, bool with_ui);
// Keeps a recording made by hand at real time on screen when frames come faster than its rate.
void pace_recording(App& app);
std::string next_recording_file(const App& app);  // <out-dir>/recording-NNN.mp4, the first free
void record_controls(App& app);                   // the Record / Stop button and its checkbox

// gui_open.cpp
// Opens creature (*.creature.json) and path (*.path.json) files, in order: a creature onto the
// stage, a path into the editor. A bad file is one error line; what the tank had stays.
void open_files(App& app, const std::vector<std::string>& files);
void open_dropped(App& app);           // the queue in app.dropped
void install_drop_callback(App& app);  // GLFW's drop callback queues into app.dropped

// gui_pointer.cpp: follow the pointer and the race.
bool can_follow_pointer(const App& app);  // a creature with a brain on stage
// A path, and a brain to race: on the creature on stage or on a creature of `racers` that races.
bool can_race(const App& app);
// What makes two creatures the same body: the genome in the same physics and water, as the
// creature file writes them (brains and name aside).
std::string body_key(const Creature& c);
// Adds `c` to app.racers if it has brains (replacing the racer of the same body; a name
// another body has already gets " (2)", " (3)" ..., so lanes and checkboxes are told apart).
void remember_racer(App& app, const Creature& c);
// A brainless `c` (a Population row's creature) becomes the racer of the same body (genome and
// water) if there is one: its brains, and its name, which a later generation's row does not
// share. So a creature trained here comes back on stage with its brain, and races once.
void add_trained_brains(const App& app, Creature& c);
// Whether `r` is the body on stage (it races anyway, in the first lane).
bool racer_on_stage(const App& app, const App::Racer& r);
// The racers that join the one on stage: those that race, other than its body.
std::vector<const Creature*> other_racers(const App& app);
// Switch the behaviour on (false, and said as an error, when it cannot be).
bool start_pointer_mode(App& app);
bool start_race(App& app);
void leave_tank_modes(App& app);  // stops both (restart_live then shows the live creature)
void restart_tank_sim(App& app);  // (re)starts the pointer or race thread for the stage
void stop_tank_sims(App& app);    // retires both threads, off the render thread
// The target: where the pointer touches the water at the creature's depth (app/pointer_pick.h).
double pointer_depth(const App& app);
void set_pointer_target(App& app, const glm::dvec3& target);
bool pointer_mouse(App& app, bool over_ui);  // true when it took the left button
void fill_tank_modes(App& app, RenderScene& scene);
void race_labels(const App& app);     // each racer's name and progress over it
void frame_race(RenderScene& scene);  // the camera hint takes in every racer
void tank_modes_panel(App& app);      // the Stages panel's lines about them

// gui_demo_loop.cpp: with --demo (and no --script), advances the loop and draws its caption.
void demo_loop_frame(App& app);

// gui_panel_*.cpp
// Puts the row's creature on stage, as a click on its Population row does (Keep and Discard
// then apply to it).
void select_population_row(App& app, const PopulationRow& row);
void evolution_panel(App& app);
void population_panel(App& app);
void poll_evolution(App& app);
void stages_panel(App& app);
void start_training_run(App& app);  // stage 2 on the creature on stage (and the path, in the paper's form)
void choose_train_recipe(App& app, TrainRecipe recipe);  // the stage-2 settings start again from it
// The recipe the Training panel points to for the body on stage once its speed is measured
// (brain/train_recipe.h better_recipe, as `train` hints), nullopt for none or after Continue.
std::optional<TrainRecipe> suggested_train_recipe(const App& app);
bool training_needs_path(const App& app);  // the settings train on the path drawn
void continue_training_run(App& app);      // stage 2 carried on from the folder in train_dir
void poll_stages(App& app);
void path_panel(App& app);
void export_panel(App& app);
void poll_export(App& app);
void status_overlay(App& app);

// gui_style.cpp
void apply_style(float scale);

}  // namespace evo::gui
