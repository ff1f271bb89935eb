#include "brain/curriculum.h"

#include <algorithm>
#include <cmath>

#include "brain/train_settings_fields.h"
#include "core/number_text.h"
#include "core/rng.h"

namespace evo {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kSpacingBl = 0.2;  // point spacing along arcs, as the presets (0.13-0.2 BL)
// Keeps the curriculum's streams apart from the genetic algorithm's stream_seed(seed, g, slot).
constexpr uint64_t kCurriculumStream = 0x6375727269636b6cull;

// Heading by yaw (about +y, 0 = +z) and pitch (up from the horizontal).
struct Heading {
  double yaw = 0.0, pitch = 0.0;
  glm::dvec3 direction() const {
    return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw)};
  }
};

class PathBuilder {
 public:
  explicit PathBuilder(double length) : length_(length) { points_.push_back(glm::dvec3(0.0)); }
  bool done() const { return travelled_ >= length_; }
  void straight(double l) {
    l = std::min(l, length_ - travelled_);
    if (l <= 0.0) return;
    const int n = std::max(1, int(std::ceil(l / kSpacingBl)));
    for (int i = 0; i < n; ++i) advance(l / n);
  }
  // Yaw by dyaw and move the pitch to `pitch` along an arc of radius r.
  void arc(double r, double dyaw, double pitch) {
    const double dpitch = pitch - h_.pitch;
    // The yaw turns the heading fastest where the pitch is nearest level: sized there, the
    // radius is at least r all along.
    const double level_cos = pitch * h_.pitch <= 0.0 ? 1.0 : std::max(std::cos(pitch), std::cos(h_.pitch));
    const double angle = std::hypot(dyaw * level_cos, dpitch);
    const double l = r * angle;
    const int n = std::max(1, int(std::ceil(l / kSpacingBl)));
    for (int i = 0; i < n && !done(); ++i) {
      // The heading at the middle of each chord: the chords stay tangent to the arc on average.
      h_.yaw += 0.5 * dyaw / n;
      h_.pitch += 0.5 * dpitch / n;
      advance(l / n);
      h_.yaw += 0.5 * dyaw / n;
      h_.pitch += 0.5 * dpitch / n;
    }
  }
  void corner(double dyaw) { h_.yaw += dyaw; }
  double pitch() const { return h_.pitch; }
  std::vector<glm::dvec3> points() const { return points_; }

 private:
  void advance(double l) {
    l = std::min(l, length_ - travelled_);  // the path ends at its length, mid-piece if need be
    points_.push_back(points_.back() + l * h_.direction());
    travelled_ += l;
  }
  double length_;
  double travelled_ = 0.0;
  Heading h_;
  std::vector<glm::dvec3> points_;
};

}  // namespace

std::string validate_curriculum(const CurriculumSettings& c) {
  // The bounds are the rows of stage 2's settings table (brain/train_settings_fields.h).
  TrainSettings s;
  s.curriculum = c;
  for (const char* field :
       {"curriculum_paths", "curriculum_length_bl", "curriculum_ramp", "curriculum_loose_heading_failure_bl"})
    if (std::string problem = train_field(field).check(s); !problem.empty()) return problem;
  // A start below the tightest final distance could only loosen as the paths get harder.
  if (c.loose_heading_failure_bl > 0.0 && c.loose_heading_failure_bl < kMinHeadingFailureBl)
    return std::string("curriculum_loose_heading_failure_bl: must be 0 (none) or at least ")
        .append(shortest_decimal(kMinHeadingFailureBl));
  return "";
}

double curriculum_heading_failure_bl(const CurriculumSettings& c, int generation, double final_bl) {
  if (!c.active() || c.loose_heading_failure_bl <= 0.0 || c.ramp_generations <= 1) return final_bl;
  const double t = std::clamp(double(generation) / double(c.ramp_generations - 1), 0.0, 1.0);
  // Geometric: each generation tightens by the same factor (a distance is a scale).
  return final_bl * std::pow(c.loose_heading_failure_bl / final_bl, 1.0 - t);
}

double curriculum_difficulty(const CurriculumSettings& c, int generation) {
  return std::clamp(double(generation + 1) / double(std::max(1, c.ramp_generations)), 0.0, 1.0);
}

std::vector<glm::dvec3> generated_path_points_bl(uint64_t seed, int generation, int index, double d, double length_bl) {
  d = std::clamp(d, 0.0, 1.0);
  Rng rng(stream_seed(seed ^ kCurriculumStream, uint64_t(generation), uint64_t(index)));
  const double r_min = 4.0 - 3.0 * d;
  const double max_corner = (45.0 + 75.0 * d) * kDeg;
  const double max_pitch = (15.0 + 25.0 * d) * kDeg;
  PathBuilder b(length_bl);
  b.straight(1.5);
  while (!b.done()) {
    const double side = rng.chance(0.5) ? 1.0 : -1.0;
    const double pick = rng.uniform();
    double after = rng.uniform(0.5, 2.5);
    if (pick < 0.4) {  // turn, perhaps climbing or diving
      const double pitch = rng.chance(0.3) ? rng.uniform(-max_pitch, max_pitch) : b.pitch();
      b.arc(rng.uniform(r_min, r_min + 3.0), side * rng.uniform(40.0, 180.0) * kDeg, pitch);
    } else if (pick < 0.65) {  // corner
      b.corner(side * rng.uniform(30.0 * kDeg, max_corner));
      after = std::max(after, 1.5);
    } else if (pick < 0.8 && d >= 0.5) {  // hairpin
      b.arc(rng.uniform(r_min, r_min + 0.5), side * kPi, b.pitch());
    } else {  // climb or dive (or level out)
      const double pitch =
          std::abs(b.pitch()) > 0.5 * max_pitch && rng.chance(0.5) ? 0.0 : rng.uniform(-max_pitch, max_pitch);
      b.arc(std::max(2.0, r_min), 0.0, pitch);
    }
    b.straight(after);
  }
  return b.points();
}

Path generated_path(uint64_t seed, int generation, int index, double difficulty, double length_bl, double body_length) {
  std::vector<glm::dvec3> p = generated_path_points_bl(seed, generation, index, difficulty, length_bl);
  for (glm::dvec3& q : p) q *= body_length;
  return make_path(p, "generated path",
                   "generated: seed " + std::to_string(seed) + ", generation " + std::to_string(generation) +
                       ", path " + std::to_string(index));
}

std::vector<Path> curriculum_paths(const CurriculumSettings& c, uint64_t seed, int generation, double body_length) {
  std::vector<Path> out;
  const double d = curriculum_difficulty(c, generation);
  for (int i = 0; i < c.paths; ++i) out.push_back(generated_path(seed, generation, i, d, c.length_bl, body_length));
  return out;
}

}  // namespace evo
