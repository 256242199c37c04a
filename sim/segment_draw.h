#pragma once

#include <span>

#include <mujoco/mujoco.h>

namespace tgrsim::sim {

// Draws MuJoCo scene geoms in their id colours (the segmentation pass) with the OpenGL commands
// MuJoCo 2.2.2's mjr_render issues with mjRND_SEGMENT and mjRND_IDCOLOR set, on the same GL state,
// so every pixel it draws holds the colour and depth mjr_render leaves there; but it clears and
// draws only inside `scissor` (a part of `viewport`, both in the current buffer's pixels, bottom-up)
// and only `geoms`, leaving every pixel outside the scissor as it was. The GL context that made
// `context` must be current; the scene's cameras and flags are read, not changed. Only for what
// CanDrawSegmentIds accepts.
void DrawSegmentIds(const mjrRect& viewport, const mjrRect& scissor, const mjvScene& scene, std::span<const mjvGeom> geoms,
                    const mjrContext& context);

// Whether DrawSegmentIds draws these geoms of this scene: not when one is of a type it does not
// draw (height fields, skins, lines, arrows) or the scene has a model transform; then use mjr_render.
bool CanDrawSegmentIds(const mjvScene& scene, std::span<const mjvGeom> geoms);

}  // namespace tgrsim::sim
