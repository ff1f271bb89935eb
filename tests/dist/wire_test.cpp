// What travels between ranks arrives bit for bit: genomes as creature JSON, scores, weights
// and results as their bytes; and a worker's evaluation of an item is the threaded one.
#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "assets.h"
#include "brain/train_files.h"
#include "brain/trainer.h"
#include "core/rng.h"
#include "dist/follow_job.h"
#include "dist/swim_job.h"
#include "dist/wire.h"
#include "evolve/score_reuse.h"
#include "evolve/selection.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace {

using namespace evo;
using namespace evo::dist;

using evo::test::asset;

// Bit-for-bit equality of doubles (NaN equal to the same NaN, 0.0 unequal to -0.0).
bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bytes(const SwimScore& a, const SwimScore& b) {
  return same(a.fitness, b.fitness) && a.blew_up == b.blew_up && a.cut_off == b.cut_off && a.steps == b.steps &&
         same(a.check_fitness, b.check_fitness);
}
bool same_bytes(const FollowResult& a, const FollowResult& b) {
  return same(a.fitness, b.fitness) && a.group == b.group && same(a.seconds, b.seconds) && a.steps == b.steps &&
         same(a.mean_distance, b.mean_distance) && same(a.max_distance, b.max_distance) &&
         same(a.progress, b.progress) && a.reached_end == b.reached_end && a.strayed == b.strayed;
}

TEST(Wire, ReadsBackWhatWasWrittenAndRefusesAShortMessage) {
  const std::string bytes = WireWriter().pod(42).text("hello").pod(-0.0).take();
  WireReader in(bytes);
  EXPECT_EQ(in.pod<int>(), 42);
  EXPECT_EQ(in.text(), "hello");
  EXPECT_TRUE(std::signbit(in.pod<double>()));
  EXPECT_TRUE(in.done());
  const std::string cut = bytes.substr(0, bytes.size() - 1);
  WireReader short_in(cut);
  short_in.pod<int>();
  short_in.text();
  EXPECT_THROW(short_in.pod<double>(), std::runtime_error);
  // A length prefix that claims more than there is.
  const std::string lying = WireWriter().pod(uint64_t(1000)).take() + "abc";
  WireReader lie(lying);
  EXPECT_THROW(lie.text(), std::runtime_error);
}

TEST(SwimJob, AGenomeSentAsCreatureJsonGrowsTheSameBodyAndSwimsTheSameBits) {
  // A generation-0 population and its offspring: the shapes evolution sends.
  std::vector<Individual> pop = initial_population(10, 7, false);
  std::vector<Individual> next = initial_population(10, 8, true);
  pop.insert(pop.end(), next.begin(), next.end());
  SwimTrial trial;
  trial.steps = 60;
  trial.cutoff_threshold = 0.05;
  const std::string context = WireWriter().pod(trial).take();
  for (const Individual& ind : pop) {
    const std::string item = encode_genome(ind.genome);
    const Genome back = decode_genome(item);
    EXPECT_EQ(phenotype_key(expand(back)), phenotype_key(expand(ind.genome)));
    const SwimScore here = evaluate_genome(ind.genome, trial);
    const SwimScore there = decode_swim_score(evaluate_swim_item(context, item));
    EXPECT_TRUE(same_bytes(here, there)) << here.fitness << " vs " << there.fitness;
  }
}

TEST(SwimJob, AScoreTravelsBitForBitIncludingNaN) {
  SwimScore s;
  s.fitness = 0.1 + 0.2;
  s.cut_off = true;
  s.steps = 17;
  s.check_fitness = std::nan("");
  const SwimScore back = decode_swim_score(encode_swim_score(s));
  EXPECT_TRUE(same_bytes(s, back));
  EXPECT_TRUE(std::isnan(back.check_fitness));
  EXPECT_THROW(decode_swim_score(encode_swim_score(s) + "x"), std::runtime_error);
}

TEST(FollowJob, AWorkerMakesTheCourseFromItsRecipeAndRunsTheSameBits) {
  const Creature creature = test::darter_creature();
  const Path path = load_path(asset("paths/s-curve.path.json"));
  const FollowCourse course = course_from_recipe(creature, path);
  TrainSettings s;
  s.steps = 150;
  const int hidden = course.dof;
  const double check_time = 0.7;
  const std::string context = WireWriter()
                                  .text(creature_to_json_text(creature))
                                  .text(path_to_json_text(path))
                                  .pod(course_hash(course))
                                  .pod(hidden)
                                  .pod(s)
                                  .pod(check_time)
                                  .take();
  FollowJobMaker maker;
  const auto evaluate = maker(context);
  const std::vector<BrainIndividual> brains = initial_brains(s, NetworkShape{course.dof, hidden}.weight_count());
  for (size_t i = 0; i < 4; ++i) {
    const std::vector<double>& w = brains[i].weights;
    EXPECT_EQ(decode_weights(encode_weights(w)), w);
    const FollowResult here = evaluate_brain(w, hidden, course, s, check_time);
    const FollowResult there = decode_follow_result((*evaluate)(encode_weights(w)));
    EXPECT_TRUE(same_bytes(here, there)) << i;
  }
}

TEST(FollowJob, AWorkerRefusesACourseThatIsNotRankZeros) {
  const Creature creature = test::darter_creature();
  const Path path = load_path(asset("paths/s-curve.path.json"));
  const FollowCourse other = course_from_recipe(creature, load_path(asset("paths/zigzag.path.json")));
  const std::string context = WireWriter()
                                  .text(creature_to_json_text(creature))
                                  .text(path_to_json_text(path))
                                  .pod(course_hash(other))
                                  .pod(2)
                                  .pod(TrainSettings{})
                                  .pod(1.0)
                                  .take();
  FollowJobMaker maker;
  EXPECT_THROW(maker(context), std::runtime_error);
}

}  // namespace
