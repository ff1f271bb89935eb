#pragma once
// Closest points of segments: the capsules' self-collision (sim/swimmer.cpp) and the wake's
// test of what covers an end (sim/drag.h) both measure capsules by their axes.
#include <glm/vec3.hpp>

namespace evo {

// Distance between segments [p0,p1] and [q0,q1]; closest points returned through a and b (either
// may be null). A segment may be a point (p0 == p1).
double segment_distance(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& q0, const glm::dvec3& q1,
                        glm::dvec3* a, glm::dvec3* b);

}  // namespace evo
