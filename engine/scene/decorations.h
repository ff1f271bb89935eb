#pragma once
// The path, its handles and the target marker as glowing capsules, so the renderer draws
// them with the same instanced capsules as the creatures.
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace evo {

inline constexpr float kPathRadius = 0.045f;
inline constexpr float kHandleRadius = 0.09f;
inline constexpr float kTargetRadius = 0.13f;
inline const glm::vec3 kPathColour{1.0f, 0.80f, 0.35f};
inline const glm::vec3 kHandleColour{1.0f, 0.93f, 0.75f};
inline const glm::vec3 kHighlightColour{1.0f, 0.45f, 0.20f};
inline const glm::vec3 kTargetColour{1.0f, 0.30f, 0.55f};

// A rotation whose z column points along `axis` (unit): any x, y completing the frame.
glm::mat3 frame_along(const glm::vec3& axis);

// One capsule from a to b (a sphere when they coincide).
SceneCapsule segment_capsule(const glm::vec3& a, const glm::vec3& b, float radius, const glm::vec3& colour,
                             float emissive);

// Appends the path (one thin capsule per segment), a handle per point when editing (the
// highlighted one larger and orange), and the target: a pulsing sphere with a faint line
// down to the sand.
void append_decorations(const RenderScene& scene, std::vector<SceneCapsule>* out);

}  // namespace evo
