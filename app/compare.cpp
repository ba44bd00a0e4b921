// eugene compare: the golden-frame figures of two pictures (issue 6), for
// users' own golden tests.

#include <cstdio>
#include <filesystem>
#include <string>

#include "app/args.h"
#include "app/commands.h"
#include "render/image_compare.h"

namespace eugene::app {
namespace {

// An unreadable picture is bad input data (65), a missing one a missing input (66).
core::Result<render::Image> read_picture(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    return core::fail(core::ErrorCode::kMissingInput, "no such file", path);
  auto image = render::read_png(path);
  if (!image) {
    core::Error error = image.error();
    error.code = core::ErrorCode::kBadInput;
    if (error.file.empty()) error.file = path;
    return std::unexpected(error);
  }
  return image;
}

}  // namespace

core::Result<int> run_compare(const Argv& argv) {
  auto args = parse_args(argv, {"--diff"}, {});
  if (!args) return std::unexpected(args.error());
  if (args->positional.size() != 2)
    return core::fail(core::ErrorCode::kUsage, "usage: eugene compare A.png B.png [--diff DIFF.png]");
  const std::string& a_path = args->positional[0];
  const std::string& b_path = args->positional[1];
  if (const auto diff = args->value("--diff"))
    if (auto usable = check_output_files({*diff}, {a_path, b_path}); !usable)
      return std::unexpected(usable.error());
  auto a = read_picture(a_path);
  if (!a) return std::unexpected(a.error());
  auto b = read_picture(b_path);
  if (!b) return std::unexpected(b.error());
  auto result = render::compare_images(*a, *b);
  if (!result) return core::bad_input(b_path, 0, result.error().message + " (" + a_path + ")");
  if (const auto diff = args->value("--diff"))
    if (auto written = render::write_png(*diff, render::diff_image(*a, *b)); !written)
      return std::unexpected(written.error());
  const render::CompareThresholds limits;
  std::printf("pixels differing by more than %.0f/255: %.4f %% (limit %.2f %%)\n",
              limits.pixel_tolerance * 255.0, 100.0 * result->differing, 100.0 * limits.max_differing);
  std::printf("largest difference: %.0f/255 (limit %.0f/255)\n", result->max_difference * 255.0,
              limits.max_difference * 255.0);
  std::printf("SSIM: %.6f (limit %.2f)\n", result->ssim, limits.min_ssim);
  if (result->pass)
    std::printf("pass\n");
  else
    std::printf("FAIL: %s\n", result->reason.c_str());
  return result->pass ? 0 : 1;
}

}  // namespace eugene::app
