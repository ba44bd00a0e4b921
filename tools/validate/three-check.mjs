#!/usr/bin/env node
// Loads a .glb with three.js's GLTFLoader (no browser: GLTFLoader.parse on the
// file's bytes), plays every animation clip with an AnimationMixer and prints
// one JSON line with the world position of one node at the given frames:
//   {"file", "node", "fps", "animations": [{"name", "duration", "tracks"}],
//    "bones": N, "positions": [[x, y, z], ...]}
// positions in the file's frame (glTF: metres, Y up); bones counts the joints
// of every skinned mesh's skeleton. Exits 1 on a load failure or a missing
// node, 2 when three.js is not installed.
//
//   three-check.mjs FILE.glb NODE FPS FRAME [FRAME...]
import { readFile } from "node:fs/promises";

const [file, node, fpsText, ...frameTexts] = process.argv.slice(2);
const fps = Number(fpsText);
const frames = frameTexts.map(Number);
if (!file || !node || !(fps > 0) || frames.length === 0 || frames.some((f) => !Number.isFinite(f))) {
  console.error("usage: three-check.mjs FILE.glb NODE FPS FRAME [FRAME...]");
  process.exit(2);
}

let THREE, GLTFLoader;
try {
  THREE = await import("three");
  ({ GLTFLoader } = await import("three/examples/jsm/loaders/GLTFLoader.js"));
} catch {
  console.error("three is not installed: run scripts/setup.sh");
  process.exit(2);
}

let gltf;
try {
  const bytes = await readFile(file);
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  gltf = await new GLTFLoader().parseAsync(buffer, "");
} catch (error) {
  console.error(`${file}: GLTFLoader failed: ${error?.stack ?? error}`);
  process.exit(1);
}

// three.js strips ':' and '.' from node names (they are animation-path
// syntax), so find the node by its index in the file instead of its name.
const index = gltf.parser.json.nodes.findIndex((n) => n.name === node);
let target = null;
gltf.scene.traverse((object) => {
  if (gltf.parser.associations.get(object)?.nodes === index && !object.isSkinnedMesh) target ??= object;
});
if (index < 0 || target === null) {
  console.error(`${file}: no node named ${node}`);
  process.exit(1);
}

const bones = new Set();
gltf.scene.traverse((object) => {
  if (object.isSkinnedMesh) for (const bone of object.skeleton.bones) bones.add(bone);
});

const mixer = new THREE.AnimationMixer(gltf.scene);
for (const clip of gltf.animations) {
  // Held at the last key, not wrapped to the first, at the clip's end.
  const action = mixer.clipAction(clip).setLoop(THREE.LoopOnce);
  action.clampWhenFinished = true;
  action.play();
}
const positions = frames.map((frame) => {
  mixer.setTime(frame / fps);
  gltf.scene.updateMatrixWorld(true);
  return target.getWorldPosition(new THREE.Vector3()).toArray();
});

console.log(
  JSON.stringify({
    file,
    node,
    fps,
    animations: gltf.animations.map((clip) => ({ name: clip.name, duration: clip.duration, tracks: clip.tracks.length })),
    bones: bones.size,
    positions,
  })
);
