#pragma once
// The JSON of a written glTF file, for tests that look inside exports.

#include <cstdint>
#include <cstring>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/files.h"

namespace eugene::testing {

// The JSON of a .glb (its first chunk) or a .gltf; null with a failure when unreadable.
inline nlohmann::json gltf_json(const std::filesystem::path& file) {
  const auto bytes = core::read_file(file, 64u << 20);
  EXPECT_TRUE(bytes.has_value()) << file;
  if (!bytes) return nullptr;
  if (file.extension() == ".gltf") return nlohmann::json::parse(*bytes, nullptr, false);
  std::uint32_t size = 0;
  if (bytes->size() < 20) return nullptr;
  std::memcpy(&size, bytes->data() + 12, 4);
  return nlohmann::json::parse(bytes->substr(20, size), nullptr, false);
}

}  // namespace eugene::testing
