#pragma once
// Training paths generated for stage 2, a deviation from the paper (Shim & Kim 2005 §7 trains
// on one user-drawn path): a brain trained on one path learns that path's few turns, and
// follows paths much gentler than the tightest it met (docs/training.md has the numbers).
// Here every generation trains on `paths` new paths, the same for every individual of the
// generation, made from the run's seed and the generation number alone, so a run is
// deterministic on any thread count and a resumed run sees the paths an unbroken one would.
//
// A path is sized in the creature's body lengths (BL): a lead-in straight of 1.5 BL, then
// pieces until `length_bl`, with straights of 0.5-2.5 BL between them:
//   turn     an arc of radius R in [R_min, R_min + 3] BL through 40-180 degrees, left or
//            right, that may climb or dive at the same time (a helix piece);
//   corner   a sharp change of heading of 30 degrees to the maximum corner, then 1.5 BL
//            straight before the next piece;
//   hairpin  180 degrees at radius R_min..R_min + 0.5 BL;
//   climb    the pitch changes to a new one within ±pitch_max over an arc of radius
//            max(2 BL, R_min).
// The difficulty d rises from 1/ramp at generation 0 to 1 at generation ramp-1 and stays:
//   R_min = 4 - 3d BL (1 BL at full difficulty), maximum corner 45 + 75d degrees (120),
//   pitch_max 15 + 25d degrees (40), hairpins from d >= 0.5.
// Gentle first: a generation-0 population at full difficulty fails almost every path in
// its first seconds and selection sees nothing to choose between.
#include <cstdint>
#include <string>
#include <vector>

#include "brain/path.h"

namespace evo {

// The heading-failure distance can ramp with the difficulty too: from `loose_heading_failure_bl`
// at generation 0 down to the training's own (FollowParams::heading_failure_bl) at full
// difficulty, by the same factor every generation. A fast body's stage-1 gait leaves any generated path
// within 1.5 BL in its first second, so at the tight threshold a whole generation fails and
// selection ranks failures only by how long they lasted; loose at first, the runs stay normal
// long enough for the fitness to teach steering, and the tightening then teaches keeping close
// (docs/training.md, Fast bodies). 0: no ramp, the threshold from the start (the older runs').
struct CurriculumSettings {
  int paths = 0;                          // per generation; 0: the paper's single fixed path
  double length_bl = 10.0;                // each path's length, body lengths
  int ramp_generations = 15;              // generations to reach full difficulty
  double loose_heading_failure_bl = 0.0;  // at generation 0 (above); 0: none
  bool active() const { return paths > 0; }
};

// "" or "FIELD: problem" (fields as in a checkpoint's settings).
std::string validate_curriculum(const CurriculumSettings& c);

// Difficulty in (0, 1] of generation g (0-based).
double curriculum_difficulty(const CurriculumSettings& c, int generation);

// The heading-failure distance of generation g, BL: `final_bl` without a ramp (above) or once
// the ramp is done; loose · (final / loose)^(g / (ramp - 1)) in between.
double curriculum_heading_failure_bl(const CurriculumSettings& c, int generation, double final_bl);

// Points of one generated path in body lengths, starting at the origin heading +z, from the
// stream (seed, generation, index) at difficulty d in [0, 1].
std::vector<glm::dvec3> generated_path_points_bl(uint64_t seed, int generation, int index, double difficulty,
                                                 double length_bl);

// The same as a Path in metres, for a creature `body_length` metres long.
Path generated_path(uint64_t seed, int generation, int index, double difficulty, double length_bl, double body_length);

// The training paths of generation g of a run with seed `seed`.
std::vector<Path> curriculum_paths(const CurriculumSettings& c, uint64_t seed, int generation, double body_length);

}  // namespace evo
