// eugene render: frames of an exported scene (a GLB, or an `eugene animate`
// folder holding scene.glb) as PNG files and optionally an MP4.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "app/args.h"
#include "app/commands.h"
#include "jobs/builtin_scenes.h"
#include "render/contact_sheet.h"
#include "render/frames.h"
#include "render/glb_reader.h"
#include "render/renderer.h"
#include "scenes/scene_loader.h"

namespace eugene::app {
namespace {

namespace fs = std::filesystem;

core::Error usage(const std::string& why) {
  return core::Error{core::ErrorCode::kUsage, why + " (see eugene render --help)", {}, 0};
}

core::Result<std::vector<double>> numbers(const std::string& option, const std::string& text,
                                          char separator) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, separator)) {
    auto value = parse_number(option, part);
    if (!value) return std::unexpected(value.error());
    out.push_back(*value);
  }
  return out;
}

core::Result<core::Vec3> point(const Args& args, const std::string& option) {
  auto values = numbers(option, *args.value(option), ',');
  if (!values) return std::unexpected(values.error());
  if (values->size() != 3) return std::unexpected(usage(option + " needs x,y,z [m, world]"));
  return core::Vec3((*values)[0], (*values)[1], (*values)[2]);
}

// "all", or comma-separated frames and inclusive ranges "a-b".
core::Result<std::vector<int>> frame_list(const std::string& text, int frame_count) {
  std::vector<int> frames;
  if (text == "all") {
    for (int f = 0; f < frame_count; ++f) frames.push_back(f);
    return frames;
  }
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    const std::size_t dash = part.find('-', 1);
    auto first = parse_number("--frames", part.substr(0, dash));
    auto last = dash == std::string::npos ? first : parse_number("--frames", part.substr(dash + 1));
    if (!first || !last) return std::unexpected(usage("--frames: '" + part + "' is not a frame or range"));
    const int a = static_cast<int>(*first), b = static_cast<int>(*last);
    if (a != *first || b != *last || a < 0 || b < a || b >= frame_count)
      return std::unexpected(
          usage("--frames: '" + part + "' is outside frames 0.." + std::to_string(frame_count - 1)));
    for (int f = a; f <= b; ++f) frames.push_back(f);
  }
  if (frames.empty()) return std::unexpected(usage("--frames: no frame given"));
  return frames;
}

// The camera called `name`: from --scene's list when given, else from the
// input's own cameras (a run's scene.glb holds its scene's).
core::Result<scenes::Camera> named_camera(const Args& args, const std::string& name,
                                          const render::RenderScene& input, const fs::path& input_file) {
  const auto scene_arg = args.value("--scene");
  if (!scene_arg) {
    std::string known;
    for (const scenes::Camera& camera : input.cameras) {
      if (camera.name == name) return camera;
      known += (known.empty() ? "" : ", ") + camera.name;
    }
    return core::fail(core::ErrorCode::kBadInput,
                      "no camera named '" + name + "' (" +
                          (known.empty() ? "it has none" : "it has " + known) +
                          "; --scene SCENE takes a scene file's)",
                      input_file.string());
  }
  const fs::path file = jobs::scene_file(*scene_arg);
  auto scene = scenes::load_scene(file);
  if (!scene) return std::unexpected(scene.error());
  for (const scenes::Camera& camera : scene->cameras)
    if (camera.name == name) return camera;
  return core::fail(core::ErrorCode::kBadInput, "no camera named '" + name + "'", file.string());
}

}  // namespace

core::Result<int> run_render(const Argv& argv) {
  auto args = parse_args(
      argv,
      {"-o", "--frames", "--size", "--camera", "--scene", "--eye", "--target", "--fov", "--fps", "--video"},
      {"--contact-sheet"});
  if (!args) return std::unexpected(args.error());
  const auto output = args->value("-o");
  if (args->positional.size() != 1 || !output || !args->value("--frames") || !args->value("--size"))
    return std::unexpected(usage("render needs INPUT, --frames, --size and -o"));

  render::RenderSettings settings;
  {
    const std::string size = *args->value("--size");
    const std::size_t x = size.find('x');
    auto w =
        x == std::string::npos ? parse_number("--size", size) : parse_number("--size", size.substr(0, x));
    auto h = x == std::string::npos ? w : parse_number("--size", size.substr(x + 1));
    if (x == std::string::npos || !w || !h || *w != static_cast<int>(*w) || *h != static_cast<int>(*h))
      return std::unexpected(usage("--size: expected WxH in pixels, e.g. 1280x720"));
    if (*w < 16 || *w > 8192 || *h < 16 || *h > 8192)
      return std::unexpected(usage("--size: width and height must be 16..8192 px"));
    settings.width = static_cast<int>(*w);
    settings.height = static_cast<int>(*h);
  }
  std::optional<double> fps;
  if (const auto text = args->value("--fps")) {
    auto value = parse_number("--fps", *text);
    if (!value || !(*value > 0.0)) return std::unexpected(usage("--fps: expected a positive frame rate"));
    fps = *value;
  }

  // The command line's camera, before any file is read: its mistakes are usage errors.
  scenes::Camera camera;
  const auto camera_name = args->value("--camera");
  const bool eye_and_target = args->value("--eye") || args->value("--target");
  if (eye_and_target) {
    if (camera_name) return std::unexpected(usage("--camera and --eye/--target exclude each other"));
    if (!args->value("--eye") || !args->value("--target"))
      return std::unexpected(usage("--eye and --target go together"));
    auto eye = point(*args, "--eye");
    if (!eye) return std::unexpected(eye.error());
    auto target = point(*args, "--target");
    if (!target) return std::unexpected(target.error());
    camera.name = "command line";
    camera.eye = *eye;
    camera.target = *target;
    if ((camera.target - camera.eye).norm() < 1e-6)
      return std::unexpected(usage("--eye and --target are the same point: nothing to look at"));
    if (const auto fov = args->value("--fov")) {
      auto degrees = parse_number("--fov", *fov);
      if (!degrees || !(*degrees > 0.0 && *degrees < 180.0))
        return std::unexpected(usage("--fov: expected degrees in (0, 180)"));
      camera.fov = core::deg_to_rad(*degrees);
    }
  }

  fs::path input = args->positional[0];
  if (fs::is_directory(input)) input /= "scene.glb";
  const bool sheet = args->flag("--contact-sheet");
  if (sheet && args->value("--video"))
    return std::unexpected(usage("--contact-sheet and --video exclude each other"));
  // Before any work: frames go into a folder, a contact sheet and the video into files.
  std::error_code ec;
  if (sheet) {
    if (auto usable = check_output_files({*output}, {input.string()}); !usable)
      return std::unexpected(usable.error());
  } else if (const auto type = fs::status(*output, ec).type();
             output->empty() || (type != fs::file_type::not_found && type != fs::file_type::directory)) {
    return core::fail(output->empty() ? core::ErrorCode::kUsage : core::ErrorCode::kCannotWrite,
                      "-o needs a folder for the frames; this is not one", *output);
  }
  if (const auto video = args->value("--video"))
    if (auto usable = check_output_files({*video}, {input}); !usable) return std::unexpected(usable.error());
  if (!fs::exists(input)) return core::fail(core::ErrorCode::kMissingInput, "no such file", input.string());
  auto scene = render::read_gltf_scene(input, fps);
  if (!scene) return std::unexpected(scene.error());
  auto frames = frame_list(*args->value("--frames"), scene->frame_count);
  if (!frames) return std::unexpected(frames.error());

  if (!eye_and_target && camera_name && *camera_name != "auto") {
    auto named = named_camera(*args, *camera_name, *scene, input);
    if (!named) return std::unexpected(named.error());
    camera = *named;
  } else if (!eye_and_target) {
    camera = render::auto_camera(scene->bounds(), static_cast<double>(settings.width) / settings.height);
  }

  const auto start = std::chrono::steady_clock::now();
  if (sheet) {
    auto image = render::contact_sheet(*scene, {*frames, settings, camera});
    if (!image) return std::unexpected(image.error());
    if (auto written = render::write_png(*output, *image); !written) return std::unexpected(written.error());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("contact sheet of %zu frame(s), %dx%d px, to %s in %.2f s\n", frames->size(), image->width,
                image->height, output->c_str(), seconds);
    return 0;
  }
  render::FramesRequest request{*frames, camera, settings, *output, std::nullopt};
  if (const auto video = args->value("--video")) request.video = *video;
  if (auto written = render::write_frames(*scene, request); !written) return std::unexpected(written.error());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("rendered %zu frame(s) %dx%d to %s in %.2f s (%.1f ms/frame, PNG included)\n", frames->size(),
              settings.width, settings.height, output->c_str(), seconds, 1000.0 * seconds / frames->size());
  return 0;
}

}  // namespace eugene::app
