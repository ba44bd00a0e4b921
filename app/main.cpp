// eugene: the command line of the Eugene animation pipeline.

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/commands.h"

namespace {

constexpr const char* kHeader = R"(usage: eugene COMMAND [ARGS]   (eugene COMMAND --help: that command alone)

Commands:
)";

constexpr const char* kFooter = R"(  --help       this text
  --version    the version

Output files are written whole (temporary name, then rename). An output that
would replace a folder, a device, a pipe, a symbolic link or one of the
command's inputs is refused before any work (64 or 73); --roadmap only ever
replaces a roadmap file of Eugene's (or an empty file).

Exit status: 0 ok, 1 some batch jobs failed, 64 usage, 65 bad input data,
66 input file missing, 70 internal error, 73 cannot write output.
Errors are one line on stderr: FILE:LINE: reason.
)";

struct Command {
  std::vector<std::string> words;
  eugene::core::Result<int> (*run)(const eugene::app::Argv&);
  const char* usage;  // its part of the help, synopsis first
};

const Command kCommands[] = {
    {{"mocap", "inspect"},
     eugene::app::run_mocap_inspect,
     R"(  mocap inspect FILE|DIR [--json] [-o FILE] [--unit M] [--up X|Y|Z] [--roles FILE]
        Per clip: skeleton summary, unit and up-axis decisions, frames, fps,
        and the gait cycles found (v [m/s], omega [rad/s], duration [s]).
        --unit M     metres per file unit, instead of guessing it
        --up AXIS    the file's up axis, instead of guessing it
        --roles FILE joint-role mapping (role: JointName per line)
        --json       machine-readable output; -o writes it to FILE atomically
)"},
    {{"mocap", "space"},
     eugene::app::run_mocap_space,
     R"(  mocap space DIR [--png FILE] [--trace PATH_SPEC] [--labels none|id|label]
                  [--size WxH] [--no-mirror]
        The motion library's velocity space: every gait cycle as a point
        (v, omega), its Delaunay triangulation and hull; --png draws it, with
        the (v, omega) a path specification asks for as a trace.
)"},
    {{"robot", "inspect"},
     eugene::app::run_robot_inspect,
     R"(  robot inspect URDF [--search-path DIRS] [--json] [-o FILE]
        What Eugene reads of a URDF file: links, joints, degrees of freedom
        with their position [rad or m], velocity and effort limits, mimic
        joints, geometry and mass. DIRS: folders meshes may come from
        (package://NAME/... is DIR/NAME/... or, without a folder NAME, found
        under the URDF's nearest ancestor inside DIR), separated by ':'.
)"},
    {{"robot", "export"},
     eugene::app::run_robot_export,
     R"(  robot export URDF -o OUT.glb [--search-path DIRS] [--sweep S] [--trajectory FILE.json]
        The robot alone as a GLB: its links nested as its joints are, with
        their visual meshes and the URDF's colours; at rest (each joint at 0,
        or at its limit nearest 0), or with --sweep each degree of freedom in
        turn out to its limits and back (±180° at most), S seconds each or
        longer where the URDF's velocity limit needs it. --trajectory writes
        the joint trajectory (names, times, positions, velocities, the
        largest velocity / limit ratio) as JSON for robot tools to replay.
)"},
    {{"locomotion"},
     eugene::app::run_locomotion,
     R"(  locomotion --library DIR --path PATH_SPEC [--fps N] -o OUT.bvh [--report FILE.json]
        The locomotion controller following a path specification (segments
        straight/arc/scurve/waypoint, see locomotion/path_spec.h); prints foot skate,
        path error, contact height and continuity; --report writes them as JSON.
)"},
    {{"plan"},
     eugene::app::run_plan,
     R"(  plan SCENE [--roadmap FILE] [--search-path DIRS] [--time-budget S] [--seed N]
       -o PLAN.json [--png TOP.png]
        The planning stage: a Visibility PRM roadmap of the reduced model
        (learnt, or loaded from --roadmap FILE when it matches the scene, and
        saved there), the path from start to goal and its trajectory at the
        scene's frame rate. SCENE is a scene file (docs/scene-format.md) or
        a built-in scene name (mariachi). DIRS: folders for package:// and
        model:// meshes, separated by ':'. --png draws a top view. Exit 1
        when there is no path (PLAN.json says why).
)"},
    {{"animate"},
     eugene::app::run_animate,
     R"(  animate [SCENE] -o DIR [--format glb,fbx,bvh] [--roadmap FILE]
          [--search-path DIRS] [--time-budget S] [--seed N] [--quiet]
          [--json-progress] [--full-roadmap]
        The whole pipeline: plan, trajectory, locomotion, arms on the
        object, residual-collision tuning, failure recovery (at most
        planning.max_tries plans). SCENE defaults to the built-in mariachi.
        DIR receives scene.glb (skinned actors, the object, the environment;
        glTF 2, Y up, metres), one BVH per actor, object.json (the object's
        track), plan.json, top.png and report.json (stage timings, quality
        figures, what tuning changed, every output's size and write time);
        it is replaced only when the run is complete, and only when it is
        absent, empty or an earlier run's output (its .eugene-output lists
        every file a run put there; a folder with any other file is refused
        before any work, exit 73). --format picks the
        animation files (default glb,bvh); fbx converts the GLB with headless
        Blender (Debian package blender; scripts/setup.sh installs it) and
        fails at once, exit 64, when Blender is missing.
        When the task is impossible DIR holds only report.json saying which
        stage failed and why, and the exit status is 1. Progress goes to
        stderr: --quiet for none, --json-progress for one JSON object a line.
        --time-budget S replaces the scene's planning time budget [s]: a
        path is the same whatever the budget, as long as learning ends
        before it (start and goal connected). --seed N replaces the scene's
        seed (every random draw derives from it).
)"},
#ifdef EUGENE_WITH_RENDERER
    {{"render"},
     eugene::app::run_render,
     R"(  render INPUT --frames LIST|all --size WxH -o DIR [--camera NAME [--scene SCENE]
         | --eye x,y,z --target x,y,z [--fov DEG]] [--fps N] [--video OUT.mp4 | --contact-sheet]
        Frames of an exported scene (INPUT: a .glb/.gltf, or an animate DIR
        holding scene.glb) drawn offscreen with OpenGL over EGL (Mesa llvmpipe
        without a GPU) as DIR/frame_0000.png ...; LIST is frames and ranges,
        e.g. 0,10,20-30. The camera is a named one of the input (animate
        writes the scene's cameras into scene.glb) or, with --scene, of that
        scene file, the given eye and target [m, world, Z up], or (default,
        --camera auto) framed around everything drawn. --video also writes an MP4 (mp4v) through
        OpenCV. --contact-sheet writes one PNG to -o instead: a row per frame
        of close-ups per actor, the body from the hips up (hands, elbows) and
        the feet, each WxH, seen from the camera's side. The same input gives
        byte-identical PNGs.
)"},
    {{"compare"},
     eugene::app::run_compare,
     R"(  compare A.png B.png [--diff DIFF.png]
        Golden-frame figures: the share of pixels differing by more than
        4/255 in any channel, the largest difference, SSIM of luma. Fails
        (exit 1) when over 1 % of pixels differ, any pixel by over 26/255, or
        SSIM < 0.99; exit 65 when a picture is unreadable or sizes differ,
        66 when one is missing.
)"},
#endif
};

void print_usage(std::FILE* out, const std::string& group) {
  if (group.empty()) std::fputs(kHeader, out);
  for (const Command& command : kCommands) {
    if (!group.empty() && command.words.front() != group) continue;
    std::fputs(command.usage, out);
    std::fputc('\n', out);
  }
  if (group.empty()) std::fputs(kFooter, out);
}

bool asks_for_help(const std::vector<std::string>& words) {
  return std::any_of(words.begin(), words.end(),
                     [](const std::string& w) { return w == "--help" || w == "-h"; });
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty()) {
    print_usage(stderr, "");
    return 64;
  }
  if (words[0] == "--help" || words[0] == "-h" || words[0] == "help") {
    print_usage(stdout, "");
    return 0;
  }
  if (words[0] == "--version") {
    std::printf("eugene %s\n", EUGENE_VERSION);
    return 0;
  }
  for (const Command& command : kCommands) {
    if (words.size() < command.words.size()) continue;
    if (!std::equal(command.words.begin(), command.words.end(), words.begin())) continue;
    const eugene::app::Argv rest(words.begin() + static_cast<long>(command.words.size()), words.end());
    if (asks_for_help(rest)) {
      std::fputs(command.usage, stdout);
      return 0;
    }
    try {
      const auto status = command.run(rest);
      if (!status) {
        std::fprintf(stderr, "%s\n", status.error().what().c_str());
        return static_cast<int>(status.error().code);
      }
      return *status;
    } catch (const std::bad_alloc&) {
      std::fputs("eugene: out of memory\n", stderr);
      return 70;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "eugene: internal error: %s\n", e.what());
      return 70;
    }
  }
  // A group word alone ("eugene mocap") or with --help lists the group's commands.
  const bool group = std::any_of(std::begin(kCommands), std::end(kCommands), [&](const Command& c) {
    return c.words.size() > 1 && c.words.front() == words[0];
  });
  if (group) {
    if (asks_for_help(words) || words.size() == 1) {
      print_usage(words.size() == 1 ? stderr : stdout, words[0]);
      return words.size() == 1 ? 64 : 0;
    }
    std::fprintf(stderr, "eugene: unknown command '%s %s' (see eugene %s --help)\n", words[0].c_str(),
                 words[1].c_str(), words[0].c_str());
    return 64;
  }
  std::fprintf(stderr, "eugene: unknown command '%s' (see eugene --help)\n", words[0].c_str());
  return 64;
}
