#pragma once
// glTF 2.0 export (binary .glb or .gltf + .bin) of an animated scene: every
// actor as a joint hierarchy with a skinned body and one animation channel
// per joint, the carried object as an animated node, the environment as
// static meshes. Written through assimp's glTF2 exporter; checked by the
// Khronos validator and re-imported by assimp in the tests.
//
// Frames: Eugene's world is Z up; glTF is Y up. The file holds converted
// coordinates, no extra root rotation: a point (x, y, z) [m, Eugene world] is
// (x, z, -y) in the file (the -90° rotation about X that Blender's glTF
// exporter also applies), and every node transform T becomes C T C^-1 with C
// that rotation, so joint-local frames are the converted Eugene frames.
//
// Robots: a node named after each robot holding one node per link,
// "<robot>:<link>", nested as the URDF's joints nest them, each link's node
// animated by its joint (the root link's by the robot's track), no skin; the
// visual shapes are static children "<robot>:<link>:visual<i>" in the URDF's
// colours.
//
// Names: the root node is ExportScene::name, the animation
// "<ExportScene::name>:animation"; each actor is a node named after
// it holding "<actor>:<joint>" nodes (so two actors with one skeleton do not
// clash) and the skinned mesh node "<actor>:body"; the object is a node named
// after it with "<object>:<part>" children; the environment is the node
// "environment" with one child per body, named after it; each camera is a
// node named after it under the root. All names must be unique. Metadata go to asset.extras as {"generator",
// "seed", "scene_hash"}.
//
// Skins: one per actor ("<actor>:body", that actor's joints only), so that
// importers make one armature per actor (assimp 5.2 writes one skin for all:
// gltf_files splits it). The joint nodes' own transforms are the bind pose
// the body was fitted in (BodyMesh::bind_pose), which importers that build
// the rest pose from nodes (Blender) need to keep the mesh in place; the
// animation starts at frame 0 regardless. The skinned mesh nodes sit under
// the root, which the validator reports as a warning
// (NODE_SKINNED_MESH_NON_ROOT): harmless, every node above them is identity.

#include <filesystem>

#include "core/error.h"
#include "core/geometry.h"
#include "exporters/export_scene.h"

namespace eugene::exporters {

enum class GltfFormat { kGlb, kGltf };

// Why the description cannot be exported (duplicate or empty names, missing
// or non-finite frames, frame rates, shapes), or empty when it can.
std::string export_problem(const ExportScene& scene);

// Writes `out` (and, for kGltf, the buffer "<stem>.bin" beside it) through a
// temporary file and a rename, so a failure leaves no file at `out`.
// kInternal when the description is inconsistent (missing clip, frame sizes,
// duplicate names, fps mismatch) or assimp fails; kCannotWrite when the
// file cannot be written. Messages name the output file.
core::Result<void> write_gltf(const ExportScene& scene, const std::filesystem::path& out, GltfFormat format);

}  // namespace eugene::exporters
