#include "render/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "render/frames.h"

namespace eugene::render {
namespace {

constexpr double kUpperFrom = 0.45, kUpperTo = 1.0;  // of the height: hips to the top of the head
constexpr double kFeetFrom = 0.0, kFeetTo = 0.3;     // soles to mid-shin
const double kUpperElevation = core::deg_to_rad(15.0);
const double kFeetElevation = core::deg_to_rad(30.0);  // looking down on the feet and the floor
const double kFov = core::deg_to_rad(40.0);            // [rad] vertical

}  // namespace

scenes::Camera close_up(const RenderMesh& mesh, double z_from, double z_to, const scenes::Camera& side,
                        double elevation, double aspect) {
  double lowest = 1e300, highest = -1e300;
  for (const core::Vec3& p : mesh.positions)
    lowest = std::min(lowest, p.z()), highest = std::max(highest, p.z());
  const double height = std::max(highest - lowest, 1e-3);
  const double lo = lowest + z_from * height, hi = lowest + z_to * height;
  Bounds part;
  for (const core::Vec3& p : mesh.positions)
    if (p.z() >= lo && p.z() <= hi) part.add(p);
  if (part.empty) part.add(core::Vec3(0.0, 0.0, lo)), part.add(core::Vec3(0.0, 0.0, hi));
  const core::Vec3 centre = 0.5 * (part.min + part.max);
  const double radius = std::max(0.5 * (part.max - part.min).norm(), 0.05);
  core::Vec2 away = (side.eye - centre).head<2>();
  // Straight above the part, or no side given: ahead of and to the right of +X, as auto_camera.
  if (away.norm() < 1e-6) away = core::Vec2(std::cos(-core::kPi / 3), std::sin(-core::kPi / 3));
  away.normalize();
  const double fov = std::min(kFov, 2.0 * std::atan(aspect * std::tan(kFov / 2)));
  const double distance = 1.15 * radius / std::sin(fov / 2);
  scenes::Camera camera;
  camera.name = "close-up";
  camera.target = centre;
  camera.eye = centre + distance * core::Vec3(std::cos(elevation) * away.x(), std::cos(elevation) * away.y(),
                                              std::sin(elevation));
  camera.fov = kFov;
  return camera;
}

core::Result<Image> contact_sheet(const RenderScene& scene, const ContactSheetRequest& request) {
  if (scene.skinned.empty())
    return core::fail(core::ErrorCode::kBadInput,
                      "render: the contact sheet needs an actor; the scene has none");
  if (request.frames.empty()) return core::fail(core::ErrorCode::kBadInput, "render: no frame given");
  if (auto checked = check_frames(scene, request.frames); !checked) return std::unexpected(checked.error());
  auto renderer = Renderer::create(request.tile);
  if (!renderer) return std::unexpected(renderer.error());
  const int w = request.tile.width, h = request.tile.height;
  const int columns = 2 * static_cast<int>(scene.skinned.size());
  Image sheet(w * columns, h * static_cast<int>(request.frames.size()));
  const double aspect = static_cast<double>(w) / h;
  for (std::size_t row = 0; row < request.frames.size(); ++row) {
    const int frame = request.frames[row];
    const std::vector<RenderMesh> posed = scene.posed(frame);  // the skinned meshes first
    for (std::size_t actor = 0; actor < scene.skinned.size(); ++actor) {
      const std::array<scenes::Camera, 2> cameras = {
          close_up(posed[actor], kUpperFrom, kUpperTo, request.side, kUpperElevation, aspect),
          close_up(posed[actor], kFeetFrom, kFeetTo, request.side, kFeetElevation, aspect)};
      for (int part = 0; part < 2; ++part) {
        auto tile = renderer->render(scene, frame, cameras[part]);
        if (!tile) return std::unexpected(tile.error());
        const int x0 = (2 * static_cast<int>(actor) + part) * w, y0 = static_cast<int>(row) * h;
        for (int y = 0; y < h; ++y)
          std::memcpy(sheet.at(x0, y0 + y), tile->at(0, y), static_cast<std::size_t>(w) * 3);
      }
    }
  }
  return sheet;
}

}  // namespace eugene::render
