# What Blender makes of an animated .glb or .fbx, as one JSON line for tests:
#
#   blender -b --factory-startup --python-exit-code 1 --python inspect_animation.py -- FILE FPS FRAME...
#
# FPS is set before a glTF import (the importer turns key times into frames
# at the scene's rate); the FBX importer takes the rate from the file. FRAME
# counts from the first animated frame (0 = the first key), so callers need
# not know where each importer starts its timeline. Prints
#   inspect_animation: {"fps", "frame_range": [first, last], "frames": [...],
#     "armatures": [{"name", "bones": [...]}],
#     "skins": [{"name", "vertices", "groups", "rest_bounds": [[min x, y, z], [max x, y, z]]}],
#     "heads": {BONE: [[x, y, z] per frame]},
#     "objects": {OBJECT: [[x, y, z] per frame]}}
# heads are posed bone heads [m, Blender world: Z up, as Eugene's]; objects
# the origins of every object that is not an armature or a skinned mesh (a
# robot's link nodes), in the same frame; rest_bounds the box of the skinned
# mesh before posing.
import json
import sys

import bpy
import numpy

# Blender 3.4's glTF importer still uses numpy.bool, gone from Debian's numpy 1.24.
numpy.bool = bool


def main(argv):
    if len(argv) < 3:
        raise SystemExit("usage: inspect_animation.py -- FILE FPS FRAME...")
    source, fps, offsets = argv[0], float(argv[1]), [int(a) for a in argv[2:]]

    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = max(1, round(fps))
    scene.render.fps_base = scene.render.fps / fps
    if source.lower().endswith(".fbx"):
        bpy.ops.import_scene.fbx(filepath=source)
    else:
        bpy.ops.import_scene.gltf(filepath=source)

    ranges = [action.frame_range for action in bpy.data.actions]
    if not ranges:
        raise ValueError(f"{source}: no animation")
    first = min(r[0] for r in ranges)
    last = max(r[1] for r in ranges)
    frames = [first + offset for offset in offsets]

    armatures = sorted((o for o in scene.objects if o.type == "ARMATURE"), key=lambda o: o.name)
    skins = sorted(
        (o for o in scene.objects if o.type == "MESH" and any(m.type == "ARMATURE" for m in o.modifiers)),
        key=lambda o: o.name,
    )
    # The unposed mesh where the importer put it [m, world]: the body as bound.
    rest_bounds = {}
    for s in skins:
        points = numpy.array([list(s.matrix_world @ v.co) for v in s.data.vertices])
        rest_bounds[s.name] = [points.min(axis=0).tolist(), points.max(axis=0).tolist()]
    plain = [o for o in scene.objects if o.type != "ARMATURE" and o not in skins]
    heads = {}
    objects = {}
    for frame in frames:
        scene.frame_set(int(frame), subframe=frame - int(frame))
        for armature in armatures:
            for bone in armature.pose.bones:
                head = armature.matrix_world @ bone.head
                heads.setdefault(bone.name, []).append([head.x, head.y, head.z])
        for o in plain:
            origin = o.matrix_world.translation
            objects.setdefault(o.name, []).append([origin.x, origin.y, origin.z])

    report = {
        "fps": scene.render.fps / scene.render.fps_base,
        "frame_range": [first, last],
        "frames": frames,
        "armatures": [{"name": a.name, "bones": [b.name for b in a.data.bones]} for a in armatures],
        "skins": [
            {
                "name": s.name,
                "vertices": len(s.data.vertices),
                "groups": len(s.vertex_groups),
                "rest_bounds": rest_bounds[s.name],
            }
            for s in skins
        ],
        "heads": heads,
        "objects": objects,
    }
    print("inspect_animation: " + json.dumps(report))


main(sys.argv[sys.argv.index("--") + 1 :] if "--" in sys.argv else [])
