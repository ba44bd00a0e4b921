#include "mocap/roles.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <optional>
#include <sstream>

#include "core/files.h"

namespace eugene::mocap {
namespace {

char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }
bool is_alnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }
bool is_upper(char c) { return std::isupper(static_cast<unsigned char>(c)) != 0; }
bool is_lower(char c) { return std::islower(static_cast<unsigned char>(c)) != 0; }

std::string lowercase(std::string_view s) {
  std::string out(s);
  std::ranges::transform(out, out.begin(), lower);
  return out;
}

struct Token {
  std::size_t begin = 0, size = 0;  // in the full name
};

struct Marker {
  Side side = Side::kCentre;
  std::size_t begin = 0, size = 0;  // in the full name
};

// Side marker inside one word, by the rules of parse_joint_name, strongest first.
std::optional<Marker> find_marker(std::string_view name, const std::vector<Token>& tokens) {
  auto word = [&](const Token& t) { return name.substr(t.begin, t.size); };
  for (const Token& t : tokens) {
    const std::string w = lowercase(word(t));
    if (w == "l" || w == "left") return Marker{Side::kLeft, t.begin, t.size};
    if (w == "r" || w == "right") return Marker{Side::kRight, t.begin, t.size};
  }
  for (const Token& t : tokens) {
    const std::string w = lowercase(word(t));
    for (auto [text, side] : {std::pair{std::string_view("left"), Side::kLeft}, {"right", Side::kRight}}) {
      if (w.starts_with(text)) return Marker{side, t.begin, text.size()};
      if (w.ends_with(text)) return Marker{side, t.begin + t.size - text.size(), text.size()};
    }
  }
  for (const Token& t : tokens) {
    const std::string_view w = word(t);
    auto side_of = [](char c) { return lower(c) == 'l' ? Side::kLeft : Side::kRight; };
    const bool l_or_r_first = lower(w[0]) == 'l' || lower(w[0]) == 'r';
    if (w.size() >= 2 && l_or_r_first && is_upper(w[1])) return Marker{side_of(w[0]), t.begin, 1};
    const char last = w.back();
    if (w.size() >= 2 && (last == 'L' || last == 'R') && is_lower(w[w.size() - 2])) {
      return Marker{side_of(last), t.begin + t.size - 1, 1};
    }
  }
  return std::nullopt;
}

// Words that tools put before every joint name and that say nothing about the joint.
bool is_tool_prefix(std::string_view word) {
  static constexpr std::array<std::string_view, 10> kPrefixes = {"bip01", "bip001", "bip", "joint", "jnt",
                                                                 "def",   "bn",     "b",   "sk",    "j"};
  const std::string w = lowercase(word);
  return w.starts_with("mixamorig") || std::ranges::find(kPrefixes, w) != kPrefixes.end();
}

}  // namespace

JointNameParts parse_joint_name(std::string_view name) {
  const std::size_t ns = name.find_last_of(":|");
  const std::size_t start = ns == std::string_view::npos ? 0 : ns + 1;
  std::vector<Token> tokens;
  for (std::size_t i = start; i < name.size();) {
    if (!is_alnum(name[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < name.size() && is_alnum(name[j])) ++j;
    tokens.push_back({i, j - i});
    i = j;
  }
  JointNameParts parts;
  std::string stripped(name);  // the name with the marker cut out, for the base
  if (const std::optional<Marker> marker = find_marker(name, tokens)) {
    parts.side = marker->side;
    parts.pattern = std::string(name.substr(0, marker->begin)) + "*";
    parts.pattern += name.substr(marker->begin + marker->size);
    for (std::size_t k = 0; k < marker->size; ++k) stripped[marker->begin + k] = ' ';
  }
  std::vector<std::string> words;
  for (const Token& t : tokens) {
    std::string w;
    for (char c : stripped.substr(t.begin, t.size)) {
      if (is_alnum(c)) w += lower(c);
    }
    if (!w.empty()) words.push_back(std::move(w));
  }
  std::size_t first = 0;
  while (words.size() - first > 1 && is_tool_prefix(words[first])) ++first;
  for (std::size_t i = first; i < words.size(); ++i) parts.base += words[i];
  return parts;
}

namespace {

// Base names of the joints each scheme uses for a role (CMU, Bandai Namco,
// Mixamo, UE mannequin, Eugene, Kinect, Poser/DAZ, 3ds Max Biped).
constexpr std::array<std::string_view, 2> kAnkleNames = {"ankle", "foot"};
constexpr std::array<std::string_view, 7> kKneeNames = {"knee", "leg",  "lowerleg", "lowleg",
                                                        "calf", "shin", "leglower"};
constexpr std::array<std::string_view, 6> kToeNames = {"toe", "toes", "toebase", "ball", "toe0", "toe1"};
constexpr std::array<std::string_view, 2> kWristNames = {"wrist", "hand"};
constexpr std::array<std::string_view, 5> kElbowNames = {"elbow", "forearm", "lowerarm", "lowarm",
                                                         "armlower"};
constexpr std::array<std::string_view, 3> kPelvisNames = {"pelvis", "hips", "hip"};

template <std::size_t N>
bool in(const std::array<std::string_view, N>& names, std::string_view base) {
  return std::ranges::find(names, base) != names.end();
}

constexpr std::array<std::string_view, 20> kRoleKeys = {
    "pelvis",      "spine",          "neck",           "head",          "left_hip",
    "left_knee",   "left_ankle",     "left_toe",       "right_hip",     "right_knee",
    "right_ankle", "right_toe",      "left_clavicle",  "left_shoulder", "left_elbow",
    "left_wrist",  "right_clavicle", "right_shoulder", "right_elbow",   "right_wrist"};

bool is_role_key(std::string_view key) { return in(kRoleKeys, key); }

std::string_view trim(std::string_view s) {
  const auto not_space = [](char c) { return !std::isspace(static_cast<unsigned char>(c)); };
  const auto b = std::ranges::find_if(s, not_space);
  const auto e = std::find_if(s.rbegin(), s.rend(), not_space).base();
  return b < e ? std::string_view(b, e) : std::string_view();
}

class RoleFinder {
 public:
  RoleFinder(const Skeleton& skeleton, const RoleMapping& overrides)
      : skeleton_(skeleton), overrides_(overrides) {
    for (const Joint& joint : skeleton.joints) names_.push_back(parse_joint_name(joint.name));
    depth_.resize(names_.size());
    for (int j = 0; j < skeleton.size(); ++j) {
      const int parent = skeleton.joints[j].parent;
      depth_[j] = parent < 0 ? 0 : depth_[parent] + 1;
    }
  }

  core::Result<JointRoles> run() {
    auto found = search();
    if (!found) return std::unexpected(found.error());
    if (!found->missing.empty()) {
      std::string list;
      for (const std::string& role : found->missing) list += (list.empty() ? "" : ", ") + role;
      return core::fail(core::ErrorCode::kBadInput,
                        "cannot find the joints for roles: " + list + " (name them in a role mapping)");
    }
    if (std::string reason = check_distinct(found->roles); !reason.empty()) {
      return core::fail(core::ErrorCode::kBadInput, reason);
    }
    return found->roles;
  }

  core::Result<PartialRoles> search() {
    for (const auto& [key, value] : overrides_) {
      if (!is_role_key(key))
        return core::fail(core::ErrorCode::kBadInput, "unknown joint role '" + key + "'");
    }
    JointRoles roles;
    if (auto left = leg(Side::kLeft))
      roles.left_leg = *left;
    else
      return std::unexpected(left.error());
    if (auto right = leg(Side::kRight))
      roles.right_leg = *right;
    else
      return std::unexpected(right.error());
    if (auto left = arm(Side::kLeft))
      roles.left_arm = *left;
    else
      return std::unexpected(left.error());
    if (auto right = arm(Side::kRight))
      roles.right_arm = *right;
    else
      return std::unexpected(right.error());
    if (auto status = trunk(roles); !status) return std::unexpected(status.error());

    std::vector<std::string> missing;
    auto require = [&](int joint, const std::string& role) {
      if (joint < 0) missing.push_back(role);
    };
    require(roles.pelvis, "pelvis");
    // A head on the chest, without a neck joint, needs none.
    const bool head_on_chest =
        roles.head >= 0 && !roles.spine.empty() && parent_of(roles.head) == roles.spine.back();
    if (!head_on_chest) require(roles.neck, "neck");
    require(roles.head, "head");
    for (auto [leg_roles, side] : {std::pair{&roles.left_leg, "left"}, {&roles.right_leg, "right"}}) {
      require(leg_roles->hip, std::string(side) + "_hip");
      require(leg_roles->knee, std::string(side) + "_knee");
      require(leg_roles->ankle, std::string(side) + "_ankle");
    }
    for (auto [arm_roles, side] : {std::pair{&roles.left_arm, "left"}, {&roles.right_arm, "right"}}) {
      require(arm_roles->shoulder, std::string(side) + "_shoulder");
      require(arm_roles->elbow, std::string(side) + "_elbow");
      require(arm_roles->wrist, std::string(side) + "_wrist");
    }
    return PartialRoles{roles, missing};
  }

 private:
  // The overriding joint for a role: nullopt when not overridden, an error when
  // the named joint does not exist.
  core::Result<std::optional<int>> given(const std::string& role) const {
    const auto it = overrides_.find(role);
    if (it == overrides_.end()) return std::optional<int>();
    const int joint = skeleton_.find(it->second);
    if (joint < 0) {
      return core::fail(core::ErrorCode::kBadInput, "role mapping gives joint '" + it->second + "' for " +
                                                        role + ", the skeleton has none");
    }
    return std::optional<int>(joint);
  }

  // The shallowest joint of the side whose base is one of `names`.
  template <std::size_t N>
  int shallowest(Side side, const std::array<std::string_view, N>& names) const {
    int best = -1;
    for (int j = 0; j < skeleton_.size(); ++j) {
      if (names_[j].side == side && in(names, names_[j].base) && (best < 0 || depth_[j] < depth_[best])) {
        best = j;
      }
    }
    return best;
  }

  // The nearest ancestor of `joint` on the same side named as in `names`,
  // otherwise its parent: chains may hold helper joints between the named ones.
  template <std::size_t N>
  int named_parent(int joint, const std::array<std::string_view, N>& names) const {
    const Side side = names_[joint].side;
    for (int j = skeleton_.joints[joint].parent; j >= 0 && names_[j].side == side;
         j = skeleton_.joints[j].parent) {
      if (in(names, names_[j].base)) return j;
    }
    return skeleton_.joints[joint].parent;
  }

  int parent_of(int joint) const { return joint < 0 ? -1 : skeleton_.joints[joint].parent; }

  // Sets `slot` from the override of `role`, or from `automatic()` when not overridden.
  template <class F>
  core::Result<void> assign(int& slot, const std::string& role, F automatic) const {
    auto fixed = given(role);
    if (!fixed) return std::unexpected(fixed.error());
    slot = fixed->has_value() ? **fixed : automatic();
    return {};
  }

  core::Result<LegRoles> leg(Side side) const {
    const std::string prefix = side == Side::kLeft ? "left_" : "right_";
    LegRoles r;
    core::Result<void> ok = assign(r.ankle, prefix + "ankle", [&] { return shallowest(side, kAnkleNames); });
    if (ok)
      ok = assign(r.knee, prefix + "knee",
                  [&] { return r.ankle < 0 ? -1 : named_parent(r.ankle, kKneeNames); });
    // The hip ball joint is the knee's parent: CMU's LHipJoint sits between
    // the pelvis and LeftUpLeg and is not it.
    if (ok) ok = assign(r.hip, prefix + "hip", [&] { return parent_of(r.knee); });
    if (ok)
      ok = assign(r.toe, prefix + "toe", [&] { return r.ankle < 0 ? -1 : child_like(r.ankle, kToeNames); });
    if (!ok) return std::unexpected(ok.error());
    return r;
  }

  core::Result<ArmRoles> arm(Side side) const {
    const std::string prefix = side == Side::kLeft ? "left_" : "right_";
    ArmRoles r;
    core::Result<void> ok = assign(r.wrist, prefix + "wrist", [&] { return shallowest(side, kWristNames); });
    if (ok)
      ok = assign(r.elbow, prefix + "elbow",
                  [&] { return r.wrist < 0 ? -1 : named_parent(r.wrist, kElbowNames); });
    if (ok) ok = assign(r.shoulder, prefix + "shoulder", [&] { return parent_of(r.elbow); });
    // The clavicle is the shoulder's parent when it still belongs to this
    // side; otherwise the arm hangs from the spine directly.
    if (ok) {
      ok = assign(r.clavicle, prefix + "clavicle", [&] {
        const int parent = parent_of(r.shoulder);
        return parent >= 0 && names_[parent].side == side ? parent : -1;
      });
    }
    if (!ok) return std::unexpected(ok.error());
    return r;
  }

  // The child of `joint` named as in `names`, otherwise its only child when
  // that is not on the other side; -1 when neither.
  template <std::size_t N>
  int child_like(int joint, const std::array<std::string_view, N>& names) const {
    const std::vector<int> children = skeleton_.children(joint);
    for (int c : children) {
      if (in(names, names_[c].base)) return c;
    }
    if (children.size() == 1) {
      const Side side = names_[children[0]].side;
      if (side == Side::kCentre || side == names_[joint].side) return children[0];
    }
    return -1;
  }

  bool is_ancestor(int ancestor, int joint) const {
    for (int j = joint; j >= 0; j = skeleton_.joints[j].parent) {
      if (j == ancestor) return true;
    }
    return false;
  }

  int common_ancestor(int a, int b) const {
    for (int j = skeleton_.joints[a].parent; j >= 0; j = skeleton_.joints[j].parent) {
      if (is_ancestor(j, b)) return j;
    }
    return -1;
  }

  // Whether both arms (clavicle, or shoulder without one) hang from `joint`.
  bool holds_the_arms(const JointRoles& roles, int joint) const {
    const auto root = [](const ArmRoles& arm) { return arm.clavicle >= 0 ? arm.clavicle : arm.shoulder; };
    const int left = root(roles.left_arm), right = root(roles.right_arm);
    return left >= 0 && right >= 0 && parent_of(left) == joint && parent_of(right) == joint;
  }

  core::Result<void> trunk(JointRoles& roles) const {
    // The pelvis is where the legs meet; names only decide when a leg is missing.
    core::Result<void> ok = assign(roles.pelvis, "pelvis", [&] {
      if (roles.left_leg.hip >= 0 && roles.right_leg.hip >= 0) {
        return common_ancestor(roles.left_leg.hip, roles.right_leg.hip);
      }
      return shallowest(Side::kCentre, kPelvisNames);
    });
    if (ok) {
      ok = assign(roles.head, "head", [&] {
        int best = -1;
        for (int j = 0; j < skeleton_.size(); ++j) {
          const bool below_pelvis = roles.pelvis < 0 || (j != roles.pelvis && is_ancestor(roles.pelvis, j));
          if (names_[j].side == Side::kCentre && names_[j].base == "head" && below_pelvis &&
              (best < 0 || depth_[j] < depth_[best])) {
            best = j;
          }
        }
        return best;
      });
    }
    // The chain from the pelvis up to the head: the neck is its lowest joint
    // named neck (CMU has Neck and Neck1), or the head's parent; the spine is
    // what lies between the pelvis and the neck.
    std::vector<int> chain;  // pelvis child ... head parent
    if (roles.pelvis >= 0 && roles.head >= 0 && is_ancestor(roles.pelvis, roles.head)) {
      for (int j = parent_of(roles.head); j != roles.pelvis; j = parent_of(j)) chain.insert(chain.begin(), j);
    }
    if (ok) {
      ok = assign(roles.neck, "neck", [&] {
        for (int j : chain) {
          if (names_[j].side == Side::kCentre && names_[j].base.starts_with("neck")) return j;
        }
        // No joint named neck: the head's parent is the neck, unless the arms
        // hang from it too; then it is the chest and the head sits on it.
        if (chain.empty() || holds_the_arms(roles, chain.back())) return -1;
        return chain.back();
      });
    }
    if (!ok) return ok;
    if (const auto it = overrides_.find("spine"); it != overrides_.end()) {
      std::stringstream list(it->second);
      for (std::string item; std::getline(list, item, ',');) {
        const std::string name(trim(item));
        const int joint = skeleton_.find(name);
        if (joint < 0) {
          return core::fail(core::ErrorCode::kBadInput,
                            "role mapping gives joint '" + name + "' for spine, the skeleton has none");
        }
        roles.spine.push_back(joint);
      }
    } else {
      for (int j : chain) {
        if (j == roles.neck) break;
        roles.spine.push_back(j);
      }
    }
    return {};
  }

  // Two roles on one joint mean the names misled the search.
  std::string check_distinct(const JointRoles& roles) const {
    std::vector<std::pair<int, std::string>> all = {
        {roles.pelvis, "pelvis"}, {roles.neck, "neck"}, {roles.head, "head"}};
    for (auto [leg_roles, side] : {std::pair{&roles.left_leg, "left_"}, {&roles.right_leg, "right_"}}) {
      all.emplace_back(leg_roles->hip, std::string(side) + "hip");
      all.emplace_back(leg_roles->knee, std::string(side) + "knee");
      all.emplace_back(leg_roles->ankle, std::string(side) + "ankle");
      all.emplace_back(leg_roles->toe, std::string(side) + "toe");
    }
    for (auto [arm_roles, side] : {std::pair{&roles.left_arm, "left_"}, {&roles.right_arm, "right_"}}) {
      all.emplace_back(arm_roles->clavicle, std::string(side) + "clavicle");
      all.emplace_back(arm_roles->shoulder, std::string(side) + "shoulder");
      all.emplace_back(arm_roles->elbow, std::string(side) + "elbow");
      all.emplace_back(arm_roles->wrist, std::string(side) + "wrist");
    }
    for (int j : roles.spine) all.emplace_back(j, "spine");
    for (std::size_t a = 0; a < all.size(); ++a) {
      for (std::size_t b = a + 1; b < all.size(); ++b) {
        if (all[a].first >= 0 && all[a].first == all[b].first) {
          return "joint '" + skeleton_.joints[all[a].first].name + "' found for both " + all[a].second +
                 " and " + all[b].second;
        }
      }
    }
    return {};
  }

  const Skeleton& skeleton_;
  const RoleMapping& overrides_;
  std::vector<JointNameParts> names_;
  std::vector<int> depth_;
};

}  // namespace

core::Result<RoleMapping> read_role_mapping(const std::filesystem::path& path) {
  constexpr std::size_t kMaxBytes = 1u << 20;
  auto text = core::read_file(path, kMaxBytes);
  if (!text) return std::unexpected(text.error());
  const std::string file = path.string();
  RoleMapping mapping;
  std::stringstream lines(*text);
  int number = 0;
  for (std::string raw; std::getline(lines, raw);) {
    ++number;
    std::string_view line(raw);
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) continue;
    // The first colon separates: Mixamo joint names contain colons, roles do not.
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos) return core::bad_input(file, number, "expected 'role: JointName'");
    const std::string role = lowercase(trim(line.substr(0, colon)));
    std::string_view joint = trim(line.substr(colon + 1));
    if (joint.size() >= 2 && (joint.front() == '"' || joint.front() == '\'') &&
        joint.back() == joint.front()) {
      joint = joint.substr(1, joint.size() - 2);
    }
    if (!is_role_key(role)) return core::bad_input(file, number, "unknown joint role '" + role + "'");
    if (joint.empty()) return core::bad_input(file, number, "no joint name for role '" + role + "'");
    if (!mapping.emplace(role, std::string(joint)).second) {
      return core::bad_input(file, number, "role '" + role + "' given twice");
    }
  }
  return mapping;
}

core::Result<JointRoles> find_roles(const Skeleton& skeleton, const RoleMapping& overrides) {
  if (std::string reason = skeleton.validate(); !reason.empty()) {
    return core::fail(core::ErrorCode::kBadInput, "unusable skeleton: " + reason);
  }
  return RoleFinder(skeleton, overrides).run();
}

core::Result<PartialRoles> find_available_roles(const Skeleton& skeleton, const RoleMapping& overrides) {
  if (std::string reason = skeleton.validate(); !reason.empty()) {
    return core::fail(core::ErrorCode::kBadInput, "unusable skeleton: " + reason);
  }
  return RoleFinder(skeleton, overrides).search();
}

}  // namespace eugene::mocap
