#pragma once
// Small hand-built bodies shared by the sim, evolve, scene and app tests.
#include "sim/body_plan.h"

namespace evo {

// The fish (assets/creatures/fish.creature.json, tests/assets.h) as the body it expands to, for
// tests that read no creature file (tests/genome Expand.TheBundledFishIsTheSimTestsFish checks
// it): body 0.6 m, two tail segments beating side to side with a quarter-period lag.
inline BodyPlan test_fish() {
  BodyPlan plan;
  plan.period = 0.4;
  plan.phase_offsets = true;
  PartPlan body;
  body.length = 0.6;
  body.radius = 0.15;
  body.start = {0, 0, -0.3};
  plan.parts.push_back(body);
  for (int i = 1; i <= 2; ++i) {
    PartPlan t;
    t.parent = i - 1;
    t.depth = i;
    t.length = i == 1 ? 0.4 : 0.32;
    t.radius = i == 1 ? 0.12 : 0.1;
    t.start = plan.parts[size_t(i - 1)].end();
    t.range = {0.8, 0.8};
    t.motor[0].curve.count = 2;
    t.motor[0].curve.points[0] = 1.0;
    t.motor[0].curve.points[1] = -1.0;
    t.motor[0].phase = 0.25 * (i - 1);
    plan.parts.push_back(t);
  }
  assign_motor_strength(plan);
  return plan;
}

// An eel: five equal links (L 0.2 m, R 0.1 m) in a row, every hinge beating ±0.7 rad at
// 0.3 s with a fifth of a period between neighbours, a travelling wave one body long.
inline BodyPlan test_eel() {
  BodyPlan plan;
  plan.period = 0.3;
  plan.phase_offsets = true;
  for (int i = 0; i < 5; ++i) {
    PartPlan p;
    p.parent = i - 1;
    p.depth = i;
    p.length = 0.2;
    p.radius = 0.1;
    p.start = i == 0 ? glm::dvec3(0.0) : plan.parts[size_t(i - 1)].end();
    p.range = {0.7, 0.7};
    p.motor[0].curve.count = 2;
    p.motor[0].curve.points[0] = 1.0;
    p.motor[0].curve.points[1] = -1.0;
    p.motor[0].phase = 0.2 * i;
    plan.parts.push_back(p);
  }
  assign_motor_strength(plan);
  return plan;
}

// Body along z with two paddles along ±y (the second a mirror image) rowing about ∓x.
inline BodyPlan test_rower() {
  BodyPlan plan;
  plan.period = 0.5;
  PartPlan body;
  body.length = 0.7;
  body.radius = 0.12;
  body.start = {0, 0, -0.35};
  plan.parts.push_back(body);
  for (int side : {1, -1}) {
    PartPlan p;
    p.parent = 0;
    p.depth = 1;
    p.length = 0.5;
    p.radius = 0.1;
    p.start = {0, 0, 0};
    // Paddle axis z' = ±y; hinge axis x' = -x on both sides (proper rotations).
    p.rotation = glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, side), glm::dvec3(0, side, 0));
    p.range = {1.0, 1.0};
    p.motor[0].curve.count = 3;
    p.motor[0].curve.points[0] = 1.0;
    p.motor[0].curve.points[1] = -0.5;
    p.motor[0].curve.points[2] = -0.5;
    p.mirror_sign = side;
    plan.parts.push_back(p);
  }
  assign_motor_strength(plan);
  return plan;
}

// Two arms on either end of a root that can swing into each other.
inline BodyPlan test_pincer() {
  BodyPlan plan;
  PartPlan root;
  root.length = 1.0;
  root.radius = 0.1;
  root.start = {0, 0, -0.5};
  plan.parts.push_back(root);
  for (int side : {1, -1}) {
    PartPlan p;
    p.parent = 0;
    p.depth = 1;
    p.length = 0.8;
    p.radius = 0.1;
    p.start = {0, 0, 0.5 * side};
    // Arm along +y from each end; hinge about x swings it towards the middle.
    p.rotation = glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0));
    p.range = {1.5, 1.5};
    p.motor[0].curve.count = 2;
    plan.parts.push_back(p);
  }
  assign_motor_strength(plan);
  return plan;
}

}  // namespace evo
