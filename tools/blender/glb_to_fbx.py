# GLB -> binary FBX through Blender's own glTF importer and FBX exporter (the
# route DESIGN §6 found to work: assimp 5.2.5 writes corrupt FBX).
#
#   blender -b --factory-startup --python-exit-code 1 --python glb_to_fbx.py -- IN.glb OUT.fbx FPS
#
# Every frame of every animated node is baked (no curve simplification), so
# the FBX holds one key per frame at FPS, frame 0 at time 0, as the GLB does.
# Prints "glb_to_fbx: frames FIRST LAST fps FPS" on success; any failure is a
# Python exception, which --python-exit-code turns into a non-zero exit.
#
# The same GLB gives the same bytes when Blender runs with PYTHONHASHSEED=0
# (the exporter derives object ids from Python's string hash) and the header
# time is fixed, as below.
import datetime
import sys

import bpy
import numpy
from io_scene_fbx import export_fbx_bin

# Blender 3.4's glTF importer still uses numpy.bool, gone from Debian's numpy 1.24.
numpy.bool = bool

_write_header = export_fbx_bin.fbx_header_elements
export_fbx_bin.fbx_header_elements = lambda root, scene_data, time=None: _write_header(
    root, scene_data, datetime.datetime(1970, 1, 1)
)


def main(argv):
    if len(argv) != 3:
        raise SystemExit("usage: glb_to_fbx.py -- IN.glb OUT.fbx FPS")
    source, target, fps = argv[0], argv[1], float(argv[2])
    if not fps > 0:
        raise ValueError(f"fps must be positive, got {argv[2]}")

    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    # The importer turns key times into frames at the scene's rate: set it first.
    # Blender's rate is fps / fps_base with an integer fps.
    scene.render.fps = max(1, round(fps))
    scene.render.fps_base = scene.render.fps / fps
    bpy.ops.import_scene.gltf(filepath=source)

    ranges = [action.frame_range for action in bpy.data.actions]
    if not ranges:
        raise ValueError(f"{source}: no animation to export")
    first = round(min(r[0] for r in ranges))
    last = round(max(r[1] for r in ranges))
    scene.frame_start, scene.frame_end = first, last

    bpy.ops.export_scene.fbx(
        filepath=target,
        check_existing=False,
        add_leaf_bones=False,
        bake_anim=True,
        bake_anim_use_all_bones=True,
        # One take of the whole scene as it plays, not one per action.
        bake_anim_use_nla_strips=False,
        bake_anim_use_all_actions=False,
        bake_anim_force_startend_keying=True,
        bake_anim_step=1.0,
        bake_anim_simplify_factor=0.0,
    )
    print(f"glb_to_fbx: frames {first} {last} fps {fps:.17g}")


main(sys.argv[sys.argv.index("--") + 1 :] if "--" in sys.argv else [])
