#include "scenes/resource_path.h"

#include <algorithm>
#include <system_error>

#include "scenes/mesh_check.h"

namespace eugene::scenes {

namespace fs = std::filesystem;

namespace {

// An existing file, or why not; never throws (a symbolic-link loop is a reason).
std::string file_problem(const fs::path& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory) return ec.message();
  if (!fs::exists(status)) return "does not exist";
  if (!fs::is_regular_file(status)) return "is not a regular file";
  return {};
}

// base_dir and its ancestors that still lie in a search-path folder, nearest first.
std::vector<fs::path> ancestors_in_search_path(const ResourceRoots& roots) {
  std::vector<fs::path> found;
  std::error_code ec;
  fs::path dir = fs::absolute(roots.base_dir, ec).lexically_normal();
  if (ec) return found;
  while (true) {
    if (std::any_of(roots.search_path.begin(), roots.search_path.end(),
                    [&](const fs::path& root) { return lies_in(dir, root); }))
      found.push_back(dir);
    const fs::path parent = dir.has_relative_path() ? dir.parent_path() : dir;
    if (parent == dir) break;
    dir = parent;
  }
  return found;
}

std::expected<fs::path, std::string> resolve_package(const std::string& uri, const std::string& rest,
                                                     const ResourceRoots& roots) {
  if (!reference_inside(rest)) return std::unexpected("'" + uri + "' leaves the search path");
  const auto candidate_in = [&](const fs::path& candidate,
                                const fs::path& dir) -> std::expected<fs::path, std::string> {
    const std::string problem = file_problem(candidate);
    if (problem.empty() && !lies_in(candidate, dir))
      return std::unexpected("'" + uri + "' leads out of the search path (a symbolic link)");
    if (problem.empty()) return candidate;
    if (problem != "does not exist") return std::unexpected("'" + candidate.string() + "' " + problem);
    return fs::path{};
  };
  for (const fs::path& dir : roots.search_path) {
    auto found = candidate_in(dir / rest, dir);
    if (!found || !found->empty()) return found;
  }
  if (roots.package_from_ancestors) {
    const std::size_t slash = rest.find('/');
    const std::string inside = slash == std::string::npos ? std::string{} : rest.substr(slash + 1);
    for (const fs::path& dir : ancestors_in_search_path(roots)) {
      if (inside.empty() || !reference_inside(inside)) break;
      auto found = candidate_in(dir / inside, dir);
      if (!found || !found->empty()) return found;
    }
  }
  return std::unexpected("'" + uri + "' not found in the search path (" +
                         std::to_string(roots.search_path.size()) + " folders)");
}

}  // namespace

std::expected<fs::path, std::string> resolve_resource(const std::string& uri, const ResourceRoots& roots,
                                                      const std::string& what) {
  for (const std::string scheme : {"package://", "model://"}) {
    if (uri.starts_with(scheme)) return resolve_package(uri, uri.substr(scheme.size()), roots);
  }
  if (uri.find("://") != std::string::npos) return std::unexpected("unsupported URI scheme in '" + uri + "'");
  std::error_code ec;
  const fs::path path =
      fs::absolute(fs::path(uri).is_absolute() ? fs::path(uri) : roots.base_dir / uri, ec).lexically_normal();
  // Named inside first, then a file, then inside once links are resolved:
  // each failure gets its own reason.
  const auto inside = [&](const auto& test) {
    bool found = test(path, roots.base_dir);
    for (const fs::path& dir : roots.search_path) found = found || test(path, dir);
    return found;
  };
  if (!inside(lies_in_lexically)) {
    return std::unexpected(what + " '" + uri + "' lies outside the " + roots.owner +
                           "'s folder and the search path (give its folder "
                           "with --search-path)");
  }
  if (const std::string problem = file_problem(path); !problem.empty())
    return std::unexpected(what + " '" + path.string() + "' " + problem);
  if (!inside(lies_in))
    return std::unexpected(what + " '" + uri + "' leads out of the " + roots.owner +
                           "'s folder and the search path (a symbolic link)");
  return path;
}

bool lies_in_lexically(const fs::path& path, const fs::path& dir) {
  std::error_code ec;
  const fs::path root = fs::absolute(dir, ec).lexically_normal();
  const fs::path normal = fs::absolute(path, ec).lexically_normal();
  const auto [r, p] = std::mismatch(root.begin(), root.end(), normal.begin(), normal.end());
  return !ec && (r == root.end() || (std::next(r) == root.end() && r->empty()));
}

bool lies_in(const fs::path& path, const fs::path& dir) {
  std::error_code ec, ec_root;
  const fs::path resolved = fs::weakly_canonical(fs::absolute(path, ec), ec);
  const fs::path root = fs::weakly_canonical(fs::absolute(dir, ec_root), ec_root);
  if (ec || ec_root) return false;
  const auto [r, p] = std::mismatch(root.begin(), root.end(), resolved.begin(), resolved.end());
  return r == root.end() || (std::next(r) == root.end() && r->empty());
}

}  // namespace eugene::scenes
