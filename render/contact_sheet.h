#pragma once
// A contact sheet: the close-ups an animator checks a shot with, in one
// picture. A row per frame; per actor (skinned mesh) two tiles: the body
// from the hips up (hands, elbows and what they hold) and the feet, each
// framed on that part of the posed mesh and seen from the side of `side`
// (a camera whose eye gives the direction; the scene's overview, typically).

#include <vector>

#include "core/error.h"
#include "render/image.h"
#include "render/render_scene.h"
#include "render/renderer.h"
#include "scenes/scene.h"

namespace eugene::render {

struct ContactSheetRequest {
  std::vector<int> frames;  // scene frames, one row each, in this order
  RenderSettings tile;      // one close-up [px]
  scenes::Camera side;      // the close-ups look from its eye's side [m, world]
};

// kBadInput for a frame out of range or a scene without a skinned mesh; the
// renderer's errors (kInternal when EGL is unusable).
core::Result<Image> contact_sheet(const RenderScene& scene, const ContactSheetRequest& request);

// The close-up camera of the part of `mesh` [m, world] between heights
// z_from and z_to (fractions of its height above its lowest point), looked
// at from `side`'s direction, `elevation` [rad] above the horizontal, at the
// distance that fits it in `aspect` (width / height) with a 15 % margin.
scenes::Camera close_up(const RenderMesh& mesh, double z_from, double z_to, const scenes::Camera& side,
                        double elevation, double aspect);

}  // namespace eugene::render
