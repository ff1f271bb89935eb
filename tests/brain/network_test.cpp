#include "brain/network.h"

#include <gtest/gtest.h>
#include <cmath>

#include "core/error.h"

namespace evo {
namespace {

TEST(Network, ChromosomeLengthAgainstThePapers) {
  for (int n : {1, 4, 7}) {
    for (int h : {n, 2 * n}) {
      const NetworkShape s{n, h};
      EXPECT_EQ(s.inputs(), 2 * n + 8);   // v, T, 2N+1 fed back, bias
      EXPECT_EQ(s.outputs(), 2 * n + 1);  // s and p per motor, one duration
      EXPECT_EQ(s.weight_count(), size_t(h * (2 * n + 8) + (2 * n + 1) * (h + 1)));
      EXPECT_EQ(s.paper_weight_count(), size_t((h + 1) * (4 * n + 9)));
      // The paper's count has the 2N+8 input weights of a constant bias unit more.
      EXPECT_EQ(s.paper_weight_count() - s.weight_count(), size_t(2 * n + 8));
    }
  }
}

TEST(Network, BipolarSigmoid) {
  EXPECT_DOUBLE_EQ(bipolar_sigmoid(0.0), 0.0);
  EXPECT_NEAR(bipolar_sigmoid(1.3), std::tanh(0.65), 1e-15);
  EXPECT_NEAR(bipolar_sigmoid(-40), -1.0, 1e-15);
  EXPECT_NEAR(bipolar_sigmoid(40), 1.0, 1e-15);
}

TEST(Network, EvaluatesTheDocumentedLayout) {
  const NetworkShape shape{1, 2};  // 10 inputs, 3 outputs
  std::vector<double> w(shape.weight_count());
  for (size_t i = 0; i < w.size(); ++i) w[i] = 0.01 * double(i + 1) * (i % 2 ? -1 : 1);
  const Network net(shape, w);
  std::vector<double> x;
  const double v[3] = {0.5, -1, 2}, t[3] = {1, 0.25, -0.5};
  network_inputs(v, t, nullptr, {0.1, -0.2, 0.3}, x);
  ASSERT_EQ(x.size(), 10u);
  EXPECT_EQ(x[6], 0.1);
  EXPECT_EQ(x[9], 1.0);
  double h[2];
  for (int j = 0; j < 2; ++j) {
    double s = 0;
    for (int i = 0; i < 10; ++i) s += w[size_t(j * 10 + i)] * x[size_t(i)];
    h[j] = std::tanh(s / 2);
  }
  double out[3];
  net.evaluate(x.data(), out);
  for (int k = 0; k < 3; ++k) {
    const double* r = &w[size_t(20 + k * 3)];
    EXPECT_NEAR(out[k], std::tanh((r[0] * h[0] + r[1] * h[1] + r[2]) / 2), 1e-15);
  }
}

TEST(Network, ZeroOutputsMeanTheStageOneGait) {
  const CycleCommand c = neutral_command(3, 0.7);
  EXPECT_EQ(c.scale, std::vector<double>(3, 1.0));
  EXPECT_EQ(c.warp, std::vector<double>(3, 0.0));
  EXPECT_DOUBLE_EQ(c.period, 0.7);
  const CycleCommand d = decode_outputs({-1, 0.5, 1, -0.5, 1}, 2, 0.7);
  EXPECT_DOUBLE_EQ(d.scale[0], 0.0);
  EXPECT_DOUBLE_EQ(d.scale[1], 1.5);
  EXPECT_DOUBLE_EQ(d.warp[0], kMaxWarp);
  EXPECT_DOUBLE_EQ(d.warp[1], -0.5 * kMaxWarp);
  EXPECT_DOUBLE_EQ(d.period, 1.05);
  EXPECT_DOUBLE_EQ(decode_outputs({0, 0, 1}, 1, 1.0).period, kMaxCyclePeriod);  // clamped
  EXPECT_DOUBLE_EQ(decode_outputs({0, 0, -1}, 1, 0.3).period, kMinCyclePeriod);
}

TEST(Network, BrainRecordValidation) {
  BrainRecord r;
  r.hidden = 2;
  r.weights.assign(NetworkShape{3, 2}.weight_count(), 0.5);
  EXPECT_EQ(validate_brain(r, 3), "");
  EXPECT_EQ(validate_brain(r, 2), "weights: 49 values, 2 motors and 2 hidden units need 39");
  r.weights[4] = NAN;
  EXPECT_EQ(validate_brain(r, 3), "weights[4]: not a finite number within ±1000");
  r.hidden = 0;
  EXPECT_EQ(validate_brain(r, 3), "hidden: 0 is outside [1, 128]");
  try {
    network_from_record(r, 3, "c.creature.json", 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "c.creature.json: brains[1].hidden: 0 is outside [1, 128]");
  }
}

TEST(Network, TheBendLayoutAddsOneOutputPerMotorFedBackLikeTheOthers) {
  for (int n : {1, 2, 5}) {
    const NetworkShape s{n, 3, BrainLayout::Bend};
    EXPECT_EQ(s.outputs(), 3 * n + 1);
    EXPECT_EQ(s.inputs(), 3 * n + 8);
    EXPECT_EQ(s.weight_count(), size_t(3 * (3 * n + 8) + (3 * n + 1) * 4));
  }
  // Bends are the last N outputs; the paper's 2N + 1 decode as before.
  const CycleCommand d = decode_outputs({-1, 0.5, 1, -0.5, 1, 0.25, -0.75}, 2, 0.7);
  EXPECT_DOUBLE_EQ(d.scale[1], 1.5);
  EXPECT_DOUBLE_EQ(d.period, 1.05);
  EXPECT_EQ(d.bend, (std::vector<double>{0.25, -0.75}));
  EXPECT_TRUE(decode_outputs({-1, 0.5, 1, -0.5, 1}, 2, 0.7).bend.empty());
}

TEST(Network, LayoutNamesAndTheRecordsLayoutField) {
  BrainLayout l = BrainLayout::Bend;
  EXPECT_TRUE(layout_from_name("", &l));
  EXPECT_EQ(l, BrainLayout::Paper);  // a brain without the field: the paper's
  EXPECT_TRUE(layout_from_name("bend", &l));
  EXPECT_EQ(l, BrainLayout::Bend);
  EXPECT_STREQ(layout_name(l), "bend");
  EXPECT_FALSE(layout_from_name("wide", &l));
  BrainRecord r;
  r.hidden = 2;
  r.layout = "bend";
  r.weights.assign(NetworkShape{3, 2, BrainLayout::Bend}.weight_count(), 0.5);
  EXPECT_EQ(validate_brain(r, 3), "");
  EXPECT_EQ(network_from_record(r, 3, "c", 0).shape().layout, BrainLayout::Bend);
  r.layout = "";
  EXPECT_EQ(validate_brain(r, 3), "weights: 64 values, 3 motors and 2 hidden units need 49");
  r.layout = "wide";
  EXPECT_EQ(validate_brain(r, 3), "layout: \"wide\" is not \"paper\", \"bend\", \"preview\" or \"rudder\"");
  // The preview layout: the bend layout's outputs, 3 more inputs (P - c after T - c).
  EXPECT_TRUE(layout_from_name("preview", &l));
  EXPECT_EQ(l, BrainLayout::Preview);
  EXPECT_STREQ(layout_name(l), "preview");
  const NetworkShape preview{3, 2, BrainLayout::Preview}, bend{3, 2, BrainLayout::Bend};
  EXPECT_EQ(preview.outputs(), bend.outputs());
  EXPECT_EQ(preview.inputs(), bend.inputs() + 3);
  EXPECT_EQ(preview.inputs(), 3 * 3 + 11);
  r.layout = "preview";
  EXPECT_EQ(validate_brain(r, 3), "weights: 64 values, 3 motors and 2 hidden units need 70 (layout preview)");
  r.weights.assign(preview.weight_count(), 0.5);
  EXPECT_EQ(network_from_record(r, 3, "c", 0).shape().layout, BrainLayout::Preview);
  // The rudder layout: the preview layout's inputs and outputs (only what a bend does on a
  // flat joint differs: tests/brain/follow_test.cpp).
  EXPECT_TRUE(layout_from_name("rudder", &l));
  EXPECT_EQ(l, BrainLayout::Rudder);
  EXPECT_STREQ(layout_name(l), "rudder");
  const NetworkShape rudder{3, 2, BrainLayout::Rudder};
  EXPECT_EQ(rudder.weight_count(), preview.weight_count());
  EXPECT_TRUE(rudder.previews() && rudder.holds_rudders() && !preview.holds_rudders());
  r.layout = "rudder";
  EXPECT_EQ(network_from_record(r, 3, "c", 0).shape().layout, BrainLayout::Rudder);
  r.layout = "preview";
  std::vector<double> x;
  const double v[3] = {0.5, -1, 2}, t[3] = {1, 0.25, -0.5}, p[3] = {3, -2, 0.75};
  network_inputs(v, t, p, std::vector<double>(size_t(preview.outputs()), 0.2), x);
  ASSERT_EQ(x.size(), size_t(preview.inputs()));
  EXPECT_EQ(x[5], -0.5);
  EXPECT_EQ(x[6], 3.0);
  EXPECT_EQ(x[8], 0.75);
  EXPECT_EQ(x[9], 0.2);
  EXPECT_EQ(x.back(), 1.0);
}

}  // namespace
}  // namespace evo
