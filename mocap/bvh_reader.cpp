// BVH reading: hierarchy and motion on top of the tokenizer, then the unit and
// up-axis conversion (mocap/units.h).

#include <cmath>
#include <cstdio>
#include <set>

#include "core/files.h"
#include "mocap/bvh.h"
#include "mocap/bvh_format.h"
#include "mocap/bvh_tokenizer.h"

namespace eugene::mocap {

namespace {

using bvh_format::Token;
using bvh_format::Tokenizer;

bool keyword_is(const Token& token, std::string_view keyword) {
  if (token.text.size() != keyword.size()) return false;
  for (std::size_t i = 0; i < keyword.size(); ++i) {
    const char c = token.text[i];
    const char lower = c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
    const char k = keyword[i];
    const char k_lower = k >= 'A' && k <= 'Z' ? static_cast<char>(k - 'A' + 'a') : k;
    if (lower != k_lower) return false;
  }
  return true;
}

// A limit as a message shows it: "1e+07", "0.0001".
std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

std::string quoted(const Token& token) {
  return token.at_end() ? std::string("the end of the file") : "'" + std::string(token.text) + "'";
}

// Frame times are printed rounded (0.0333333, .0083333); a rate that is an
// integer to that precision is taken as the integer, so 30 fps stays 30.
double frame_rate(double frame_time) {
  const double rate = 1.0 / frame_time;
  const double nearest = std::round(rate);
  return nearest >= 1.0 && std::abs(frame_time * nearest - 1.0) < 1e-5 ? nearest : rate;
}

class Reader {
 public:
  Reader(std::string_view text, const std::string& file, const BvhLimits& limits)
      : tokens_(text, file, limits.max_line_bytes), limits_(limits) {}

  core::Result<Clip> read();

 private:
  std::unexpected<core::Error> fail(int line, std::string message) const {
    return std::unexpected(tokens_.error(line, std::move(message)));
  }
  std::unexpected<core::Error> fail_at(const Token& token, const std::string& message) const {
    return fail(token.line, message);
  }

  core::Result<void> read_joint(const Token& keyword, int parent, int depth);
  core::Result<void> read_end_site(const Token& keyword, int joint);
  core::Result<std::string> read_name(const Token& keyword);
  core::Result<Vec3> read_offset(const Token& keyword);
  core::Result<std::vector<Channel>> read_channels(const Token& keyword);
  core::Result<void> read_motion(const Token& keyword);
  core::Result<Token> expect_open_brace(const Token& keyword, const std::string& what);

  Tokenizer tokens_;
  const BvhLimits& limits_;
  Clip clip_;
  std::set<std::string, std::less<>> names_;
  std::size_t channel_count_ = 0;
};

core::Result<Clip> Reader::read() {
  auto first = tokens_.next();
  if (!first) return std::unexpected(first.error());
  if (first->at_end()) return fail(1, "file is empty");
  if (!keyword_is(*first, "HIERARCHY")) {
    return fail_at(*first, "expected HIERARCHY at the start of the file, found " + quoted(*first));
  }
  auto root = tokens_.next();
  if (!root) return std::unexpected(root.error());
  if (!keyword_is(*root, "ROOT")) {
    return fail_at(*root, "missing ROOT: expected ROOT after HIERARCHY, found " + quoted(*root));
  }
  if (auto ok = read_joint(*root, -1, 1); !ok) return std::unexpected(ok.error());
  auto after = tokens_.next();
  if (!after) return std::unexpected(after.error());
  if (keyword_is(*after, "ROOT")) {
    return fail_at(*after, "a second ROOT: files with several skeletons are not supported");
  }
  if (after->text == "}") return fail_at(*after, "unbalanced braces: '}' without a matching '{'");
  if (after->at_end()) return fail_at(*after, "missing MOTION: the file ends after the hierarchy");
  if (!keyword_is(*after, "MOTION")) {
    return fail_at(*after, "expected MOTION after the hierarchy, found " + quoted(*after));
  }
  if (auto ok = read_motion(*after); !ok) return std::unexpected(ok.error());
  return std::move(clip_);
}

core::Result<Token> Reader::expect_open_brace(const Token& keyword, const std::string& what) {
  auto brace = tokens_.next();
  if (!brace) return brace;
  if (brace->at_end()) return fail_at(*brace, "end of file inside the hierarchy, after " + what);
  if (brace->text != "{") {
    return fail_at(*brace, "expected '{' after " + what + " (line " + std::to_string(keyword.line) +
                               "), found " + quoted(*brace));
  }
  return brace;
}

core::Result<std::string> Reader::read_name(const Token& keyword) {
  // A name is the rest of the keyword's line: a few tools write names with spaces.
  std::string name;
  for (;;) {
    auto token = tokens_.peek();
    if (!token) return std::unexpected(token.error());
    if (token->at_end() || token->line != keyword.line || token->text == "{" || token->text == "}") break;
    if (!name.empty()) name += ' ';
    name += token->text;
    (void)tokens_.next();
  }
  return name;
}

core::Result<Vec3> Reader::read_offset(const Token& keyword) {
  Vec3 offset = Vec3::Zero();
  int count = 0;
  for (;;) {
    auto token = tokens_.peek();
    if (!token) return std::unexpected(token.error());
    if (token->at_end() || token->line != keyword.line || token->text == "{" || token->text == "}") break;
    (void)tokens_.next();
    double value = 0.0;
    if (auto reason = bvh_format::parse_number(token->text, value))
      return fail_at(*token, "OFFSET: " + *reason);
    if (!(std::abs(value) <= limits_.max_length))
      return fail_at(*token,
                     "OFFSET: " + quoted(*token) + " is beyond the limit of " + number(limits_.max_length));
    if (count < 3) offset[count] = value;
    ++count;
  }
  if (count != 3) return fail_at(keyword, "OFFSET needs 3 numbers, found " + std::to_string(count));
  return offset;
}

core::Result<std::vector<Channel>> Reader::read_channels(const Token& keyword) {
  auto count_token = tokens_.next();
  if (!count_token) return std::unexpected(count_token.error());
  if (count_token->at_end() || count_token->line != keyword.line) {
    return fail_at(keyword, "CHANNELS without a channel count");
  }
  double count_value = 0.0;
  if (bvh_format::parse_number(count_token->text, count_value) || count_value != std::floor(count_value) ||
      count_value < 0) {
    return fail_at(*count_token, "CHANNELS count " + quoted(*count_token) + " is not a whole number >= 0");
  }
  if (count_value > 6) {
    return fail_at(*count_token,
                   "more than 6 channels (" + std::string(count_token->text) + ") on one joint");
  }
  std::vector<Channel> channels;
  int named = 0;
  for (;;) {
    auto token = tokens_.peek();
    if (!token) return std::unexpected(token.error());
    if (token->at_end() || token->line != keyword.line || token->text == "{" || token->text == "}") break;
    (void)tokens_.next();
    ++named;
    const auto channel = bvh_format::parse_channel(token->text);
    if (!channel) return fail_at(*token, "unknown channel " + quoted(*token));
    if (std::ranges::find(channels, *channel) != channels.end()) {
      return fail_at(*token, "channel " + quoted(*token) + " is repeated (an axis appears twice)");
    }
    channels.push_back(*channel);
  }
  if (named != static_cast<int>(count_value)) {
    return fail_at(keyword, "CHANNELS count " + std::string(count_token->text) + " does not match the " +
                                std::to_string(named) + " channel names that follow");
  }
  return channels;
}

core::Result<void> Reader::read_joint(const Token& keyword, int parent, int depth) {
  const std::string kind = parent < 0 ? "ROOT" : "JOINT";
  if (depth > limits_.max_depth) {
    return fail_at(keyword, "joints nested deeper than the limit of " + std::to_string(limits_.max_depth));
  }
  if (clip_.skeleton.size() >= limits_.max_joints) {
    return fail_at(keyword, "more than the limit of " + std::to_string(limits_.max_joints) + " joints");
  }
  auto name = read_name(keyword);
  if (!name) return std::unexpected(name.error());
  if (name->empty()) return fail_at(keyword, kind + " without a joint name");
  if (!names_.insert(*name).second) return fail_at(keyword, "duplicate joint name '" + *name + "'");
  if (auto brace = expect_open_brace(keyword, kind + " " + *name); !brace) {
    return std::unexpected(brace.error());
  }
  const int index = clip_.skeleton.size();
  Joint joint;
  joint.name = *name;
  joint.parent = parent;
  clip_.skeleton.joints.push_back(std::move(joint));
  bool have_offset = false;
  bool have_channels = false;
  bool have_children = false;
  const auto where = " in joint '" + *name + "'";
  for (;;) {
    auto token = tokens_.next();
    if (!token) return std::unexpected(token.error());
    if (token->at_end())
      return fail_at(*token, "end of file inside the hierarchy (joint '" + *name + "' is not closed)");
    if (keyword_is(*token, "OFFSET")) {
      if (have_children) return fail_at(*token, "OFFSET after a child joint" + where);
      if (have_offset) return fail_at(*token, "a second OFFSET" + where);
      auto offset = read_offset(*token);
      if (!offset) return std::unexpected(offset.error());
      clip_.skeleton.joints[index].offset = *offset;
      have_offset = true;
    } else if (keyword_is(*token, "CHANNELS")) {
      if (have_children) return fail_at(*token, "CHANNELS after a child JOINT" + where);
      if (have_channels) return fail_at(*token, "a second CHANNELS" + where);
      auto channels = read_channels(*token);
      if (!channels) return std::unexpected(channels.error());
      channel_count_ += channels->size();
      clip_.skeleton.joints[index].channels = std::move(*channels);
      have_channels = true;
    } else if (keyword_is(*token, "JOINT") || keyword_is(*token, "End")) {
      if (!have_offset) return fail_at(*token, "missing OFFSET before the first child" + where);
      have_children = true;
      auto ok =
          keyword_is(*token, "JOINT") ? read_joint(*token, index, depth + 1) : read_end_site(*token, index);
      if (!ok) return ok;
    } else if (token->text == "}") {
      if (!have_offset) return fail_at(*token, "missing OFFSET" + where);
      return {};
    } else if (keyword_is(*token, "MOTION")) {
      return fail_at(*token, "unbalanced braces: MOTION inside joint '" + *name + "' (a '}' is missing)");
    } else if (token->text == "{") {
      return fail_at(*token, "unbalanced braces: unexpected '{'" + where);
    } else {
      return fail_at(*token, "unexpected " + quoted(*token) + where);
    }
  }
}

core::Result<void> Reader::read_end_site(const Token& keyword, int joint) {
  const std::string& owner = clip_.skeleton.joints[joint].name;
  auto site = tokens_.next();
  if (!site) return std::unexpected(site.error());
  if (site->line != keyword.line || !keyword_is(*site, "Site")) {
    return fail_at(keyword, "expected 'End Site', found 'End' followed by " + quoted(*site));
  }
  if (clip_.skeleton.joints[joint].end_site)
    return fail_at(keyword, "a second End Site in joint '" + owner + "'");
  if (auto brace = expect_open_brace(keyword, "End Site"); !brace) return std::unexpected(brace.error());
  std::optional<Vec3> offset;
  for (;;) {
    auto token = tokens_.next();
    if (!token) return std::unexpected(token.error());
    if (token->at_end())
      return fail_at(*token, "end of file inside the hierarchy (an End Site is not closed)");
    if (keyword_is(*token, "OFFSET")) {
      if (offset) return fail_at(*token, "a second OFFSET in an End Site");
      auto value = read_offset(*token);
      if (!value) return std::unexpected(value.error());
      offset = *value;
    } else if (keyword_is(*token, "CHANNELS")) {
      return fail_at(*token, "End Site with channels: an End Site has only an OFFSET");
    } else if (keyword_is(*token, "JOINT") || keyword_is(*token, "End")) {
      return fail_at(*token, "End Site with children: an End Site has only an OFFSET");
    } else if (token->text == "}") {
      if (!offset) return fail_at(*token, "missing OFFSET in the End Site of joint '" + owner + "'");
      clip_.skeleton.joints[joint].end_site = *offset;
      return {};
    } else {
      return fail_at(*token, "unexpected " + quoted(*token) + " in an End Site");
    }
  }
}

core::Result<void> Reader::read_motion(const Token& keyword) {
  auto frames_key = tokens_.next();
  if (!frames_key) return std::unexpected(frames_key.error());
  if (!keyword_is(*frames_key, "Frames:")) {
    return fail(frames_key->at_end() ? keyword.line : frames_key->line,
                "missing 'Frames:' after MOTION, found " + quoted(*frames_key));
  }
  auto count_token = tokens_.next();
  if (!count_token) return std::unexpected(count_token.error());
  if (count_token->at_end()) return fail_at(*frames_key, "'Frames:' without a frame count");
  double count_value = 0.0;
  if (auto reason = bvh_format::parse_number(count_token->text, count_value)) {
    return fail_at(*count_token, "frame count: " + *reason);
  }
  if (count_value < 0) return fail_at(*count_token, "negative frame count " + quoted(*count_token));
  if (count_value != std::floor(count_value)) {
    return fail_at(*count_token, "frame count " + quoted(*count_token) + " is not a whole number");
  }
  if (count_value > static_cast<double>(limits_.max_frames)) {
    return fail_at(*count_token, "frame count " + std::string(count_token->text) + " is over the limit of " +
                                     std::to_string(limits_.max_frames));
  }
  if (count_value == 0) return fail_at(*count_token, "frame count is 0: the clip has no frames");
  const auto frames = static_cast<std::size_t>(count_value);
  if (channel_count_ == 0) return fail_at(*count_token, "no joint has channels: there is no motion to read");
  const auto joints = static_cast<std::size_t>(clip_.skeleton.size());
  if (frames > limits_.max_values / channel_count_) {
    return fail_at(*count_token, std::to_string(frames) + " frames x " + std::to_string(channel_count_) +
                                     " channels is over the limit of " + std::to_string(limits_.max_values) +
                                     " values");
  }
  if (frames > limits_.max_joint_frames / joints) {
    return fail_at(*count_token, std::to_string(frames) + " frames x " + std::to_string(joints) +
                                     " joints is over the limit of " +
                                     std::to_string(limits_.max_joint_frames));
  }

  auto frame_word = tokens_.next();
  if (!frame_word) return std::unexpected(frame_word.error());
  auto time_word = keyword_is(*frame_word, "Frame") ? tokens_.next() : core::Result<Token>(Token{});
  if (!time_word) return std::unexpected(time_word.error());
  if (!keyword_is(*frame_word, "Frame") || !keyword_is(*time_word, "Time:")) {
    return fail(frame_word->at_end() ? count_token->line : frame_word->line,
                "missing 'Frame Time:' after the frame count, found " + quoted(*frame_word));
  }
  auto time_token = tokens_.next();
  if (!time_token) return std::unexpected(time_token.error());
  if (time_token->at_end()) return fail_at(*time_word, "'Frame Time:' without a value");
  double frame_time = 0.0;
  if (auto reason = bvh_format::parse_number(time_token->text, frame_time)) {
    return fail_at(*time_token, "frame time: " + *reason);
  }
  if (!(frame_time >= limits_.min_frame_time && frame_time <= limits_.max_frame_time)) {
    return fail_at(*time_token, "frame time " + quoted(*time_token) + " s is outside " +
                                    number(limits_.min_frame_time) + " .. " + number(limits_.max_frame_time) +
                                    " s");
  }
  clip_.fps = frame_rate(frame_time);

  // Flattened channel table, and the rest pose each frame starts from.
  struct Slot {
    int joint;
    Channel channel;
  };
  std::vector<Slot> slots;
  slots.reserve(channel_count_);
  for (int j = 0; j < clip_.skeleton.size(); ++j) {
    for (Channel c : clip_.skeleton.joints[j].channels) slots.push_back({j, c});
  }
  const Pose rest = rest_pose(clip_.skeleton);
  // Each value takes at least two bytes, so a short file cannot make us
  // reserve for the frame count it merely claims.
  clip_.frames.reserve(std::min(frames, tokens_.remaining_bytes() / (2 * channel_count_) + 1));
  for (std::size_t f = 0; f < frames; ++f) {
    Pose pose = rest;
    for (std::size_t s = 0; s < slots.size(); ++s) {
      auto token = tokens_.next();
      if (!token) return std::unexpected(token.error());
      if (token->at_end()) {
        return fail_at(*token, "fewer values than channels x frames: the file ends in frame " +
                                   std::to_string(f + 1) + " of " + std::to_string(frames) + " (expected " +
                                   std::to_string(frames * channel_count_) + " values, found " +
                                   std::to_string(f * channel_count_ + s) + ")");
      }
      double value = 0.0;
      if (auto reason = bvh_format::parse_number(token->text, value)) {
        return fail_at(*token, "motion value: " + *reason);
      }
      const Slot slot = slots[s];
      const int axis = bvh_format::axis_of(slot.channel);
      const bool position = bvh_format::is_position(slot.channel);
      if (!(std::abs(value) <= (position ? limits_.max_length : limits_.max_angle))) {
        return fail_at(*token, std::string(position ? "position " : "rotation ") + quoted(*token) +
                                   " is beyond the limit of " +
                                   number(position ? limits_.max_length : limits_.max_angle) +
                                   (position ? " file units" : " degrees"));
      }
      if (bvh_format::is_position(slot.channel)) {
        pose.translations[slot.joint][axis] = value;
      } else {
        pose.rotations[slot.joint] *= bvh_format::axis_rotation(axis, core::deg_to_rad(value));
      }
    }
    for (Quat& q : pose.rotations) q.normalize();
    clip_.frames.push_back(std::move(pose));
  }
  auto extra = tokens_.next();
  if (!extra) return std::unexpected(extra.error());
  if (!extra->at_end()) {
    return fail_at(*extra, "more values than channels x frames (" + std::to_string(channel_count_) + " x " +
                               std::to_string(frames) + "): " + quoted(*extra) + " is one too many");
  }
  return {};
}

}  // namespace

core::Result<BvhClip> parse_bvh(std::string_view text, const std::string& display_name,
                                const BvhReadOptions& options) {
  if (text.size() > options.limits.max_file_bytes) {
    return core::fail(core::ErrorCode::kBadInput,
                      "text is " + std::to_string(text.size()) + " bytes, over the limit of " +
                          std::to_string(options.limits.max_file_bytes),
                      display_name);
  }
  Reader reader(text, display_name, options.limits);
  auto clip = reader.read();
  if (!clip) return std::unexpected(clip.error());
  clip->name = std::filesystem::path(display_name).stem().string();
  BvhClip result;
  result.conversion = guess_conversion(*clip, options.metres_per_unit, options.up_axis);
  apply_conversion(*clip, result.conversion.metres_per_unit, result.conversion.up_axis);
  result.clip = std::move(*clip);
  return result;
}

core::Result<BvhClip> read_bvh(const std::filesystem::path& path, const BvhReadOptions& options) {
  auto text = core::read_file(path, options.limits.max_file_bytes);
  if (!text) return std::unexpected(text.error());
  return parse_bvh(*text, path.string(), options);
}

}  // namespace eugene::mocap
