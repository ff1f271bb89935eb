#pragma once
// The part of the screen a patch of sand covers, so the costly near-sand pass is scissored to
// it. Pure maths, no GL.
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace evo {

// The pixel rectangle (x, y, width, height; y up from the bottom, as glScissor takes it) of a
// width x height viewport that holds the circles (x, z centre, radius) on the plane
// y = floor_y as view_proj sees them; false if it is empty. Each circle is taken as a 16-gon
// around it, whose projection holds the circle's; one reaching behind the camera gives the
// whole viewport.
bool screen_rect(const std::vector<glm::vec3>& circles, float floor_y, const glm::mat4& view_proj, int width,
                 int height, glm::ivec4* rect);

}  // namespace evo
