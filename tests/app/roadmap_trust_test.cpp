// A roadmap file is trusted for nothing but what it saves a query: anyone can
// recompute its checksum, so an edge a path uses is steered and checked
// against the scene again before the path is returned.

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/hash.h"
#include "tests/support/run_eugene.h"
#include "tests/support/test_paths.h"

namespace eugene {
namespace {

namespace fs = std::filesystem;
using testing::eugene;
using testing::quoted;
using testing::slurp;

template <class T>
T read_at(const std::string& bytes, std::size_t at) {
  T value{};
  std::memcpy(&value, bytes.data() + at, sizeof value);
  return value;
}

template <class T>
void append(std::string& bytes, T value) {
  bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
}

// The roadmap with a direct edge from its first query node (the start) to its
// second (the goal) — straight through the piano in mariachi — and a valid
// checksum (format: planning/roadmap_file.h).
std::string with_forged_edge(const std::string& file) {
  const std::size_t header = 8 + 4 + 8;
  const auto actors = read_at<std::uint32_t>(file, header);
  const auto nodes = read_at<std::uint32_t>(file, header + 4);
  const auto edges = read_at<std::uint32_t>(file, header + 8);
  const std::size_t node_bytes = 1 + 8 * (3 * std::size_t{actors} + 7);
  const std::size_t first_node = header + 12;
  std::vector<std::uint32_t> queries;
  for (std::uint32_t n = 0; n < nodes; ++n)
    if (file[first_node + n * node_bytes] == 2) queries.push_back(n);
  EXPECT_GE(queries.size(), 2u);
  std::string forged = file.substr(0, file.size() - 8);
  const std::uint32_t more = edges + 1;
  std::memcpy(forged.data() + header + 8, &more, 4);
  append(forged, queries[0]);
  append(forged, queries[1]);
  append(forged, 0.01);  // cheaper than any honest route
  append(forged, core::fnv1a(forged));
  return forged;
}

TEST(RoadmapTrust, AForgedEdgeThroughThePianoIsCheckedAndDropped) {
  const fs::path dir = testing::temp_dir("roadmap_trust");
  const fs::path roadmap = dir / "mariachi.roadmap";
  const std::string plan = " -o " + quoted(dir / "plan.json") + " --quiet";
  ASSERT_EQ(eugene("plan mariachi --roadmap " + quoted(roadmap) + plan, "trust_learn").status, 0);
  const auto honest = nlohmann::json::parse(slurp(dir / "plan.json"));

  const std::string forged = with_forged_edge(slurp(roadmap));
  std::ofstream(roadmap, std::ios::binary) << forged;
  const auto run = eugene("plan mariachi --roadmap " + quoted(roadmap) + plan, "trust_forged");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto checked = nlohmann::json::parse(slurp(dir / "plan.json"));
  EXPECT_NE(checked["roadmap"]["note"].get<std::string>().find("loaded; 1 of its edges failed re-checking"),
            std::string::npos)
      << checked["roadmap"]["note"];
  // The path is the honest one, not the two-waypoint shortcut through the piano.
  EXPECT_GT(checked["path"]["waypoints"].size(), 2u);
  EXPECT_EQ(checked["path"], honest["path"]);
  // The edge is not saved back: the next run loads a roadmap it can trust.
  const auto again = eugene("plan mariachi --roadmap " + quoted(roadmap) + plan, "trust_again");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "plan.json"))["roadmap"]["note"], "loaded");
}

}  // namespace
}  // namespace eugene
