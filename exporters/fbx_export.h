#pragma once
// FBX export by converting a written GLB with headless Blender (Debian
// package `blender`): its glTF importer reads the GLB, its FBX exporter
// writes binary FBX 7.4 with every frame baked (tools/blender/glb_to_fbx.py).
// Debian's assimp 5.2.5 cannot be used: its binary FBX is corrupt and its
// ASCII FBX loses the frame rate (DESIGN §6).
//
// What the FBX holds: the GLB's nodes under their names ("<actor>:<joint>",
// "<actor>:body" skinned to them, the object and environment nodes) and one
// take "Scene" with one key per frame at `fps`, the GLB's frame 0 at time 0.
// Blender makes one armature per glTF skin, named after the skin's common
// ancestor: write_gltf writes a skin per actor, so an armature per actor,
// named after it. Frames are Blender's FBX conventions: Y up, centimetre
// units with the ×100 on the top nodes (UnitScaleFactor 1), so importers
// that honour the file's axes and units (Blender; assimp with the unit factor
// applied) get Eugene's poses back in metres. Blender turns bones to point
// along their local Y axis, so joint-local frames differ from the GLB's;
// posed joints and vertices, and the unposed body (the GLB's nodes carry the
// bind pose), do not.
//
// Deterministic: the same GLB gives the same FBX bytes (Blender runs with a
// fixed Python hash seed and a fixed header time).

#include <filesystem>
#include <string>

#include "core/error.h"

namespace eugene::exporters {

// True when `blender` is on PATH and the conversion script is in place.
bool fbx_export_available();
// Why FBX cannot be written, one line saying what to do, or empty when it can.
std::string fbx_export_missing();

// Converts `glb` (written by write_gltf at `fps` [frames/s]) to `out_fbx`,
// through a temporary file beside it and a rename: a failure leaves no file
// at `out_fbx` and an existing one unchanged. Blender takes a few seconds to
// start. Errors: kUsage when Blender is not installed (the message says to
// install it or choose --format glb), kMissingInput when `glb` is absent,
// kCannotWrite when the output folder cannot be written, kInternal when fps
// is not positive or Blender fails (the message quotes Blender's error).
core::Result<void> write_fbx(const std::filesystem::path& glb, const std::filesystem::path& out_fbx,
                             double fps);

}  // namespace eugene::exporters
