#include "brain/path.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <numeric>

#include <nlohmann/json.hpp>

#include "brain_fixtures.h"
#include "core/atomic_file.h"
#include "core/error.h"

namespace evo {
namespace {

std::string load_error(const std::string& text) {
  try {
    path_from_json_text(text, "p.path.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PathFile, ValidationNamesFileAndField) {
  EXPECT_EQ(load_error("nope").rfind("p.path.json: ", 0), 0u) << load_error("nope");
  EXPECT_EQ(load_error("[1, 2]"), "p.path.json: must be an object, not an array");
  EXPECT_EQ(load_error("{}"), "p.path.json: points: missing");
  EXPECT_EQ(load_error(R"({"points": 3})"), "p.path.json: points: must be an array, not a number");
  EXPECT_EQ(load_error(R"({"points": [[0,0,0]]})"),
            "p.path.json: points: a path needs at least 2 distinct points, got 1");
  EXPECT_EQ(load_error(R"({"points": [[1,2,3],[1,2,3]]})"),
            "p.path.json: points: a path needs at least 2 distinct points, got 1");
  EXPECT_EQ(load_error(R"({"points": [[0,0,0],[1,"a",0]]})"),
            "p.path.json: points[1][1]: must be a number, not a string");
  EXPECT_EQ(load_error(R"({"points": [[0,0,0],[1,0]]})"), "p.path.json: points[1]: 2 values, need 3");
  EXPECT_EQ(load_error(R"({"points": [[0,0,0],[1,0,0,0]]})"), "p.path.json: points[1]: 4 values, need 3");
  EXPECT_EQ(load_error(R"({"points": [[0,0,0],5]})"), "p.path.json: points[1]: must be an array, not a number");
  EXPECT_EQ(load_error(R"({"points": [[0,0,0],[1e999,0,0]]})"),
            "p.path.json: points[1][0]: syntax error at line 1, column 26: number overflow parsing '1e999'");
  try {
    make_path({{0, 0, 0}, {0, NAN, 1}}, "p.path.json");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "p.path.json: points[1][1]: must be a finite number");
  }
  EXPECT_EQ(load_error(R"({"points": [[0,0,0],[0,0,5000]]})"), "p.path.json: points[1][2]: beyond ±1000 m");
  EXPECT_EQ(load_error(R"({"name": 1, "points": [[0,0,0],[1,0,0]]})"),
            "p.path.json: name: must be a string, not a number");
  std::string many = R"({"points": [)";
  for (size_t i = 0; i <= kMaxPathPoints; ++i) many += (i ? ",[" : "[") + std::to_string(i % 1000) + ",0,0]";
  EXPECT_EQ(load_error(many + "]}"), "p.path.json: points: 100001 points, at most 100000");
  EXPECT_NE(load_error(std::string(100000, '[')), "");  // deep nesting: refused, no crash
  for (const std::string& e : {load_error("nope"), load_error(std::string(100000, '['))})
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(PathFile, MissingFileIsAnInputError) { EXPECT_THROW(load_path("/nonexistent/x.path.json"), InputError); }

TEST(PathFile, RoundTripAndDuplicateMerging) {
  const Path p = make_path({{0, 0, 0}, {0, 0, 0}, {0.1, 1.0 / 3.0, 2}, {3, 4, 2}}, "t", "my path");
  ASSERT_EQ(p.points.size(), 3u);  // the repeated first point merged
  const Path q = path_from_json_text(path_to_json_text(p), "t");
  EXPECT_EQ(q.name, "my path");
  ASSERT_EQ(q.points.size(), p.points.size());
  for (size_t i = 0; i < p.points.size(); ++i) EXPECT_EQ(q.points[i], p.points[i]);  // bit for bit
}

TEST(PathUnits, MetresByDefaultBodyLengthsWhenTheFileSaysSo) {
  const std::string pts = R"("points": [[0,0,0],[3,0,4]])";
  const Path plain = path_from_json_text("{" + pts + "}", "p");
  EXPECT_EQ(plain.units, PathUnits::Metres);
  EXPECT_EQ(path_from_json_text(R"({"units": "metres", )" + pts + "}", "p").units, PathUnits::Metres);
  const Path bl = path_from_json_text(R"({"units": "body_lengths", )" + pts + "}", "p");
  EXPECT_EQ(bl.units, PathUnits::BodyLengths);
  EXPECT_EQ(bl.unit_m, 1.0);           // not scaled to a creature yet
  EXPECT_DOUBLE_EQ(bl.length(), 5.0);  // body lengths
  EXPECT_STREQ(path_units_name(bl.units), "body_lengths");
  EXPECT_EQ(load_error(R"({"units": "feet", )" + pts + "}"),
            R"(p.path.json: units: "feet" is not "metres" or "body_lengths")");
  EXPECT_EQ(load_error(R"({"units": 2, )" + pts + "}"), "p.path.json: units: must be a string, not a number");
  EXPECT_EQ(load_error(R"({"units": "Metres", )" + pts + "}"),
            R"(p.path.json: units: "Metres" is not "metres" or "body_lengths")");  // exact spelling
}

TEST(PathUnits, ABodyLengthsPathIsScaledToTheBodyThatFollowsIt) {
  const Path bl = path_from_json_text(R"({"units": "body_lengths", "points": [[0,0,0],[3,0,4],[3,1,4]]})", "p");
  const Path big = scale_to_body(bl, 2.0, "p");
  EXPECT_EQ(big.units, PathUnits::BodyLengths);
  EXPECT_EQ(big.unit_m, 2.0);
  EXPECT_EQ(big.points[1], glm::dvec3(6, 0, 8));
  EXPECT_DOUBLE_EQ(big.length(), 12.0);
  EXPECT_EQ(big.arc[1], 10.0);
  // Rescaled to another body: from body lengths again, not from the first scale.
  const Path small = scale_to_body(big, 0.5, "p");
  EXPECT_EQ(small.unit_m, 0.5);
  EXPECT_DOUBLE_EQ(small.points[1].x, 1.5);
  EXPECT_DOUBLE_EQ(small.points[1].z, 2.0);
  EXPECT_EQ(scale_to_body(big, 2.0, "p").points, big.points);  // the same body: unchanged
  // A path in metres is every creature's.
  const Path m = make_path({{0, 0, 0}, {3, 0, 4}});
  const Path same = scale_to_body(m, 2.0, "p");
  EXPECT_EQ(same.points, m.points);
  EXPECT_EQ(same.unit_m, 1.0);
}

TEST(PathUnits, ABodyLengthsPathSavesInBodyLengths) {
  const Path bl = path_from_json_text(
      R"({"name": "loop", "units": "body_lengths", "points": [[0,0,0],[0.1,0.3333333333333333,2],[3,4,2]]})", "t");
  const Path unscaled = path_from_json_text(path_to_json_text(bl), "t");
  EXPECT_EQ(unscaled.units, PathUnits::BodyLengths);
  EXPECT_EQ(unscaled.name, "loop");
  EXPECT_EQ(unscaled.points, bl.points);  // bit for bit
  const Path scaled = scale_to_body(bl, 1.68, "t");
  const std::string text = path_to_json_text(scaled);
  EXPECT_NE(text.find(R"("units": "body_lengths")"), std::string::npos) << text;
  const Path back = path_from_json_text(text, "t");
  EXPECT_EQ(back.unit_m, 1.0);
  ASSERT_EQ(back.points.size(), bl.points.size());
  for (size_t i = 0; i < bl.points.size(); ++i)
    EXPECT_LT(glm::length(back.points[i] - bl.points[i]), 1e-14) << i;  // within a rounding
  EXPECT_EQ(path_to_json_text(make_path({{0, 0, 0}, {1, 0, 0}})).find("units"), std::string::npos);
}

TEST(PathUnits, APathDegenerateOnceScaledIsAnErrorNamingFileAndField) {
  const Path tiny = path_from_json_text(R"({"units": "body_lengths", "points": [[0,0,0],[1e-4,0,0]]})", "f.path.json");
  const auto scale_error = [](const Path& p, double bl) -> std::string {
    try {
      scale_to_body(p, bl, "f.path.json");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(scale_error(tiny, 1e-3),
            "f.path.json: points: a path needs at least 2 distinct points, got 1 (scaled to a body length of 0.001 m)");
  const Path wide = path_from_json_text(R"({"units": "body_lengths", "points": [[0,0,0],[0,600,0]]})", "f.path.json");
  EXPECT_EQ(scale_error(wide, 2.0), "f.path.json: points[1][1]: beyond ±1000 m (scaled to a body length of 2 m)");
  EXPECT_EQ(scale_error(wide, 1.5), "");
  EXPECT_EQ(scale_error(wide, NAN), "f.path.json: units: body_lengths needs a creature's body length, got nan");
  EXPECT_EQ(scale_error(wide, 0.0), "f.path.json: units: body_lengths needs a creature's body length, got 0");
}

TEST(PathGeometry, ArcLengthClosestPointProgress) {
  const Path p = make_path({{0, 0, 0}, {0, 0, 10}, {10, 0, 10}});
  EXPECT_DOUBLE_EQ(p.length(), 20.0);
  const PathPoint a = closest_point(p, {1, 0, 4});
  EXPECT_EQ(a.segment, 0);
  EXPECT_DOUBLE_EQ(a.arc, 4.0);
  EXPECT_DOUBLE_EQ(a.distance, 1.0);
  const PathPoint b = closest_point(p, {6, 2, 12});
  EXPECT_EQ(b.segment, 1);
  EXPECT_DOUBLE_EQ(b.arc, 16.0);
  EXPECT_DOUBLE_EQ(b.distance, std::sqrt(8.0));
  EXPECT_DOUBLE_EQ(path_progress(p, b.arc), 0.8);
  const PathPoint c = closest_point(p, {20, 0, 20});  // beyond the end: the end point
  EXPECT_EQ(c.segment, 1);
  EXPECT_EQ(c.t, 1.0);
  const PathPoint m = point_at_arc(p, 15.0);
  EXPECT_EQ(m.point, glm::dvec3(5, 0, 10));
}

TEST(PathGeometry, ArcRangeKeepsToOnePass) {
  // A hairpin: the two legs are 1 m apart; a point near the second leg's start is globally
  // closest to the second leg, but a search limited to the first leg's arcs stays there.
  const Path p = make_path({{0, 0, 0}, {0, 0, 10}, {1, 0, 10}, {1, 0, 0}});
  const glm::dvec3 q(0.8, 0, 2);
  EXPECT_EQ(closest_point(p, q).segment, 2);
  const PathPoint r = closest_point_in_arc_range(p, q, 0.0, 5.0);
  EXPECT_EQ(r.segment, 0);
  EXPECT_DOUBLE_EQ(r.arc, 2.0);
  EXPECT_DOUBLE_EQ(closest_point_in_arc_range(p, {0, 0, 9}, 0.0, 5.0).arc, 5.0);  // clamped to the range
}

// Radius of the circle through three points (infinite for collinear ones): exact for points
// on an arc, so it measures the tightest bend of a sampled path.
double circumradius(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const double ab = glm::length(b - a), bc = glm::length(c - b), ca = glm::length(a - c);
  const double twice_area = glm::length(glm::cross(b - a, c - a));
  return twice_area < 1e-12 ? 1e300 : ab * bc * ca / (2.0 * twice_area);
}

double tightest_bend(const Path& p) {
  double r = 1e300;
  for (size_t i = 1; i + 1 < p.points.size(); ++i)
    r = std::min(r, circumradius(p.points[i - 1], p.points[i], p.points[i + 1]));
  return r;
}

// Every bundled path reads to the values its file holds: written back, its name, units and
// points equal the file's, coordinate for coordinate.
TEST(PathPresets, EveryBundledPathReadsToTheValuesInItsFile) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::asset("paths"))) {
    const std::string file = e.path().string();
    if (file.find(".path.json") == std::string::npos) continue;
    const nlohmann::json written = nlohmann::json::parse(path_to_json_text(load_path(file)));
    nlohmann::json original = nlohmann::json::parse(read_file(file));
    if (original.value("units", "") == "metres") original.erase("units");  // the default, not written
    for (const char* key : {"name", "units", "points"})
      EXPECT_EQ(written.contains(key) ? written[key] : nullptr, original.contains(key) ? original[key] : nullptr)
          << file << ": " << key;
    ++count;
  }
  EXPECT_GE(count, 13);
}

TEST(PathPresets, AllLoadAndAreSizedForMetreLongCreatures) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::asset("paths"))) {
    if (e.path().string().find(".path.json") == std::string::npos) continue;
    const Path p = load_path(e.path().string());
    if (p.units == PathUnits::BodyLengths) {
      // 30-90 s at 1 BL/s.
      EXPECT_GE(p.length(), 30.0) << e.path();
      EXPECT_LE(p.length(), 90.0) << e.path();
    } else {
      // At least a few body lengths; at most about a minute at 2-3 m/s.
      EXPECT_GE(p.length(), 20.0) << e.path();
      EXPECT_LE(p.length(), 150.0) << e.path();
    }
    ++count;
  }
  EXPECT_GE(count, 13);
  for (const char* name :
       {"straight", "train-wave", "train-turns", "s-curve", "spiral", "heart", "circle", "lane-change", "zigzag"})
    EXPECT_NO_THROW(test::preset(name));
  // The training path turns both ways, by well over a right angle each (left and right
  // about +Y: the sign of the turn between consecutive segments).
  const Path w = test::preset("train-turns");
  double left = 0.0, right = 0.0;
  for (int k = 1; k < w.segments(); ++k) {
    const glm::dvec3 a = w.direction(k - 1), b = w.direction(k);
    const double turn = std::atan2(glm::cross(a, b).y, glm::dot(a, b)) * 180.0 / M_PI;
    (turn > 0.0 ? left : right) += turn;
  }
  EXPECT_GT(left, 180.0);    // 70 + 80 + 120 degrees
  EXPECT_LT(right, -180.0);  // 110 + 90 degrees
}

TEST(PathPresets, UnseenPathsBendNoTighterThanTheDarterTurns) {
  // A bend tighter than a creature's turning circle cannot be followed by steering, only by
  // leaving the path. The paths a brain is tested on bend no tighter than 10 m (the heart's
  // tip is rounded to 10 m for that reason, the other bends are 12 m): several body lengths
  // for the bundled darters (1.27 m and, now, 1.68 m). The training path has tighter bends
  // (4-8 m) so that a short run meets turns both ways.
  EXPECT_NEAR(circumradius({0, 0, 0}, {1, 1, 0}, {2, 0, 0}), 1.0, 1e-12);
  for (const char* name : {"s-curve", "spiral", "heart", "circle", "lane-change", "zigzag"})
    EXPECT_GE(tightest_bend(test::preset(name)), 9.9) << name;
  EXPECT_GT(tightest_bend(test::preset("spiral")), 11.5);  // radius 12 m
  EXPECT_NEAR(tightest_bend(test::preset("heart")), 10.0, 0.1);
}

// Turn between consecutive segments at every interior point, degrees.
std::vector<double> turns_deg(const Path& p) {
  std::vector<double> t;
  for (int k = 1; k < p.segments(); ++k)
    t.push_back(std::acos(std::clamp(glm::dot(p.direction(k - 1), p.direction(k)), -1.0, 1.0)) * 180.0 / M_PI);
  return t;
}

TEST(PathPresets, TheTightOnesAreInBodyLengthsWithRealCornersAndTurns) {
  for (const char* name : {"square", "hairpin", "slalom-tight", "figure-eight"}) {
    const Path p = test::preset(name);
    EXPECT_EQ(p.units, PathUnits::BodyLengths) << name;
    EXPECT_EQ(p.points.front().y, 0.0) << name;  // on one level
  }
  // The metre presets stay metres: the bundled brains were trained and measured on them.
  for (const char* name :
       {"straight", "train-wave", "train-turns", "s-curve", "spiral", "heart", "circle", "lane-change", "zigzag"})
    EXPECT_EQ(test::preset(name).units, PathUnits::Metres) << name;
  // The square: four sharp right angles, nothing else bends.
  const std::vector<double> square = turns_deg(test::preset("square"));
  EXPECT_EQ(std::count_if(square.begin(), square.end(), [](double a) { return std::abs(a - 90.0) < 1e-6; }), 4);
  EXPECT_EQ(std::count_if(square.begin(), square.end(), [](double a) { return a > 1e-6; }), 4);
  // The others bend on arcs of 1.5 BL (to the 4 decimals of the file), by 180 degrees one way
  // and back (hairpin), 180 each way (slalom), 360 each way (figure-eight): the heading about
  // +Y, summed.
  for (const char* name : {"hairpin", "slalom-tight", "figure-eight"})
    EXPECT_NEAR(tightest_bend(test::preset(name)), 1.5, 0.01) << name;
  const auto heading_range = [](const Path& p) {
    double h = 0.0, lo = 0.0, hi = 0.0;
    for (int k = 1; k < p.segments(); ++k) {
      const glm::dvec3 a = p.direction(k - 1), b = p.direction(k);
      h += std::atan2(glm::cross(a, b).y, glm::dot(a, b)) * 180.0 / M_PI;
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
    return std::array<double, 3>{lo, hi, h};
  };
  const std::array<double, 3> hairpin = heading_range(test::preset("hairpin"));
  EXPECT_NEAR(hairpin[1] - hairpin[0], 180.0, 0.1);
  EXPECT_NEAR(hairpin[2], 0.0, 0.1);  // it ends heading as it started
  const std::array<double, 3> eight = heading_range(test::preset("figure-eight"));
  // (Chords: at a change from one loop to the other the heading is half a 9.5 degree step short.)
  EXPECT_NEAR(eight[1] - eight[0], 360.0 - 9.47 / 2, 0.1);
  const std::array<double, 3> slalom = heading_range(test::preset("slalom-tight"));
  EXPECT_NEAR(slalom[1] - slalom[0], 180.0 - 9.5, 0.5);  // short by half a 9.5 degree step at each end
  EXPECT_NEAR(slalom[2], 0.0, 0.1);
}

}  // namespace
}  // namespace evo
