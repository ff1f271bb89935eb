// The "follow" clip: a stage-2 run sampled in world (path) coordinates, with root motion.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "brain/placement.h"
#include "export/gltf_writer.h"
#include "export/sample.h"
#include "export/sample_follow.h"
#include "export_fixtures.h"

namespace evo::exporter {
namespace {

struct FollowFixture {
  Creature creature = test::finned_with_brain();
  BodyPlan plan = expand(creature.genome);
  Network brain{NetworkShape{plan.dof(), creature.brains[0].hidden}, creature.brains[0].weights};
  Path path = make_path({{0, 0, 0}, {3, 0, 0}, {5, 1, 2}}, "test");
  FollowCourse course = make_course(plan, path);
};

TEST(FollowSample, KeysAreTheFollowersPosesInWorldCoordinates) {
  const FollowFixture f;
  FollowSampling opt;
  opt.fps = 25.0;  // 4 steps per key at dt 0.01
  opt.seconds = 3.0;
  const FollowSample s = sample_follow(f.course, &f.brain, FollowParams{}, opt);
  const Clip& c = s.clip;
  EXPECT_EQ(c.name, "follow");
  ASSERT_EQ(c.times.size(), 76u);  // t = 0, 0.04, ..., 3.0
  EXPECT_EQ(c.times.front(), 0.0);
  EXPECT_NEAR(c.times.back(), 3.0, 1e-9);
  ASSERT_EQ(s.steps.size(), c.times.size());
  PathFollower replay(f.course, &f.brain);
  for (size_t k = 0; k < c.times.size(); ++k) {
    EXPECT_EQ(s.steps[k], int(4 * k));
    while (replay.swimmer().steps() < s.steps[k]) ASSERT_TRUE(replay.step());
    const std::vector<PartPose> world = part_poses(replay.swimmer());
    for (size_t i = 0; i < world.size(); ++i) {
      EXPECT_EQ(c.poses[k][i].translation, world[i].translation);
      EXPECT_EQ(c.poses[k][i].rotation, world[i].rotation);
    }
    EXPECT_EQ(c.to_clip[k].translation, glm::dvec3(0.0));
  }
  // Root motion: it starts with its centre of mass on the path's first point and moves on.
  const Swimmer start(f.course.plan);
  EXPECT_LT(glm::length(start.centre_of_mass() - f.path.points[0]), 1e-9);
  EXPECT_GT(glm::length(replay.swimmer().centre_of_mass() - f.path.points[0]), 0.05);
  EXPECT_GT(s.progress, 0.0);
  EXPECT_FALSE(s.reached_end);
}

TEST(FollowSample, StopsAtThePathsEnd) {
  const FollowFixture f;
  const Path short_path = make_path({{0, 0, 0}, {0.3, 0, 0}}, "short");
  const FollowCourse course = make_course(f.plan, short_path);
  FollowSampling opt;
  opt.seconds = 60.0;
  const FollowSample s = sample_follow(course, &f.brain, FollowParams{}, opt);
  EXPECT_TRUE(s.reached_end);
  EXPECT_LT(s.clip.duration(), 30.0);
  EXPECT_DOUBLE_EQ(s.progress, 1.0);
}

}  // namespace
}  // namespace evo::exporter
