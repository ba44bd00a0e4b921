#include "robots/urdf_document.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include <tinyxml2.h>

namespace eugene::robots::urdf_document {

namespace {

using core::Result;
using tinyxml2::XMLElement;

// "mismatched element" from tinyxml2's XML_ERROR_MISMATCHED_ELEMENT.
std::string xml_error_reason(tinyxml2::XMLError id) {
  std::string name = tinyxml2::XMLDocument::ErrorIDToName(id);
  if (name.starts_with("XML_ERROR_")) name = name.substr(10);
  for (char& c : name) c = c == '_' ? ' ' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return name;
}

// 1.5, not 1.500000.
std::string shortest(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

// Valid UTF-8 without control characters: names go into JSON and glTF, and
// a CR that tinyxml2 reads as LF would make two parsers see two names.
bool printable_utf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const int length = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (length == 0 || i + static_cast<std::size_t>(length) > text.size() ||
        (length == 1 && (c < 0x20 || c == 0x7F)))
      return false;
    for (int k = 1; k < length; ++k) {
      if ((static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]) >> 6) != 0x2) return false;
    }
    i += static_cast<std::size_t>(length);
  }
  return true;
}

class Reader {
 public:
  // The element's `name` attribute: present, not empty, printable UTF-8.
  Result<std::string> name_of(const XMLElement& element) const {
    const char* name = element.Attribute("name");
    const std::string tag = std::string("<") + element.Name() + ">";
    if (name == nullptr || *name == '\0') return refuse(element, tag + " has no name");
    if (!printable_utf8(name)) return refuse(element, tag + " name is not printable UTF-8");
    return std::string(name);
  }

  Reader(const std::filesystem::path& file, const scenes::ResourceRoots& roots)
      : file_(file), roots_(roots) {}

  std::unexpected<core::Error> refuse(const XMLElement& element, const std::string& reason) const {
    return core::bad_input(file_.string(), element.GetLineNum(), reason);
  }

  // `count` finite numbers, whitespace-separated, in attribute `name`; an
  // absent attribute is an error when `required`, otherwise no numbers.
  Result<std::vector<double>> numbers(const XMLElement& element, const char* name, std::size_t count,
                                      bool required) const {
    const char* value = element.Attribute(name);
    const std::string where = std::string("<") + element.Name() + "> attribute '" + name + "'";
    if (value == nullptr) {
      if (required) return refuse(element, where + " is missing");
      return std::vector<double>{};
    }
    std::vector<double> parsed;
    std::istringstream words(value);
    std::string word;
    while (words >> word) {
      double number = 0.0;
      // from_chars takes no '+', which XML numbers (and urdfdom) allow.
      const char* first = word.data() + (word.size() > 1 && word[0] == '+' ? 1 : 0);
      const auto [end, ec] = std::from_chars(first, word.data() + word.size(), number);
      if (ec != std::errc{} || end != word.data() + word.size() || !std::isfinite(number))
        return refuse(element, where + ": '" + word + "' is not a finite number");
      parsed.push_back(number);
    }
    if (parsed.size() != count)
      return refuse(element, where + " has " + std::to_string(parsed.size()) + " numbers, expected " +
                                 std::to_string(count));
    return parsed;
  }

  Result<void> origin(const XMLElement& parent) const {
    const XMLElement* element = parent.FirstChildElement("origin");
    if (element == nullptr) return {};
    if (auto xyz = numbers(*element, "xyz", 3, false); !xyz) return std::unexpected(xyz.error());
    if (auto rpy = numbers(*element, "rpy", 3, false); !rpy) return std::unexpected(rpy.error());
    return {};
  }

  Result<double> positive(const XMLElement& element, const char* name) const {
    auto value = numbers(element, name, 1, true);
    if (!value) return std::unexpected(value.error());
    if ((*value)[0] <= 0.0)
      return refuse(element, std::string("<") + element.Name() + "> attribute '" + name + "' must be > 0");
    return (*value)[0];
  }

  Result<GeometryElement> geometry(const XMLElement& holder) const {
    GeometryElement read{holder.GetLineNum(), {}};
    if (auto ok = origin(holder); !ok) return std::unexpected(ok.error());
    const XMLElement* geometry = holder.FirstChildElement("geometry");
    const XMLElement* shape = geometry != nullptr ? geometry->FirstChildElement() : nullptr;
    if (shape == nullptr)
      return refuse(holder, std::string("<") + holder.Name() + "> has no <geometry> shape");
    const std::string kind = shape->Name();
    if (kind == "box") {
      auto size = numbers(*shape, "size", 3, true);
      if (!size) return std::unexpected(size.error());
      for (double edge : *size)
        if (edge <= 0.0) return refuse(*shape, "<box> attribute 'size' must be > 0 on every axis");
    } else if (kind == "cylinder") {
      if (auto r = positive(*shape, "radius"); !r) return std::unexpected(r.error());
      if (auto l = positive(*shape, "length"); !l) return std::unexpected(l.error());
    } else if (kind == "sphere") {
      if (auto r = positive(*shape, "radius"); !r) return std::unexpected(r.error());
    } else if (kind == "mesh") {
      const char* uri = shape->Attribute("filename");
      if (uri == nullptr) return refuse(*shape, "<mesh> attribute 'filename' is missing");
      auto scale = numbers(*shape, "scale", 3, false);
      if (!scale) return std::unexpected(scale.error());
      for (double s : *scale)
        if (s == 0.0) return refuse(*shape, "<mesh> attribute 'scale' must not be 0 on any axis");
      auto path = scenes::resolve_resource(uri, roots_, "mesh file");
      if (!path) return refuse(*shape, path.error());
      read.mesh = *path;
    } else {
      return refuse(*shape, "unknown geometry <" + kind + "> (box, cylinder, sphere or mesh)");
    }
    return read;
  }

  Result<LinkElement> link(const XMLElement& element) const {
    LinkElement read{"", element.GetLineNum(), {}, {}};
    auto name = name_of(element);
    if (!name) return std::unexpected(name.error());
    read.name = *name;
    if (const XMLElement* inertial = element.FirstChildElement("inertial")) {
      if (auto ok = origin(*inertial); !ok) return std::unexpected(ok.error());
      const XMLElement* mass = inertial->FirstChildElement("mass");
      if (mass == nullptr) return refuse(*inertial, "link '" + read.name + "': <inertial> has no <mass>");
      auto value = numbers(*mass, "value", 1, true);
      if (!value) return std::unexpected(value.error());
      if ((*value)[0] < 0.0) return refuse(*mass, "link '" + read.name + "': negative mass");
      const XMLElement* inertia = inertial->FirstChildElement("inertia");
      if (inertia == nullptr)
        return refuse(*inertial, "link '" + read.name + "': <inertial> has no <inertia>");
      for (const char* moment : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
        if (auto m = numbers(*inertia, moment, 1, true); !m) return std::unexpected(m.error());
      }
    }
    for (const char* kind : {"visual", "collision"}) {
      for (const XMLElement* holder = element.FirstChildElement(kind); holder != nullptr;
           holder = holder->NextSiblingElement(kind)) {
        auto geometry_read = geometry(*holder);
        if (!geometry_read) return std::unexpected(geometry_read.error());
        (std::string(kind) == "visual" ? read.visuals : read.collisions).push_back(*geometry_read);
      }
    }
    return read;
  }

  Result<std::string> link_reference(const XMLElement& joint, const char* tag,
                                     const std::string& name) const {
    const XMLElement* element = joint.FirstChildElement(tag);
    const char* link = element != nullptr ? element->Attribute("link") : nullptr;
    if (link == nullptr || *link == '\0')
      return refuse(element != nullptr ? *element : joint,
                    "joint '" + name + "' has no <" + tag + " link=...>");
    return std::string(link);
  }

  Result<JointElement> joint(const XMLElement& element) const {
    JointElement read;
    read.line = element.GetLineNum();
    auto name = name_of(element);
    if (!name) return std::unexpected(name.error());
    read.name = *name;
    const char* type = element.Attribute("type");
    if (type == nullptr) return refuse(element, "joint '" + read.name + "' has no type");
    read.type = type;
    if (read.type == "floating" || read.type == "planar")
      return refuse(element, "joint '" + read.name + "': type '" + read.type +
                                 "' is not supported (fixed, revolute, continuous or prismatic)");
    if (read.type != "fixed" && read.type != "revolute" && read.type != "continuous" &&
        read.type != "prismatic")
      return refuse(element, "joint '" + read.name + "': unknown joint type '" + read.type +
                                 "' (fixed, revolute, continuous or prismatic)");
    auto parent = link_reference(element, "parent", read.name);
    if (!parent) return std::unexpected(parent.error());
    auto child = link_reference(element, "child", read.name);
    if (!child) return std::unexpected(child.error());
    read.parent = *parent;
    read.child = *child;
    if (read.parent == read.child)
      return refuse(element, "joint '" + read.name + "' joins link '" + read.parent + "' to itself");
    if (auto ok = origin(element); !ok) return std::unexpected(ok.error());
    if (const XMLElement* axis = element.FirstChildElement("axis")) {
      auto xyz = numbers(*axis, "xyz", 3, true);
      if (!xyz) return std::unexpected(xyz.error());
      if (std::hypot((*xyz)[0], (*xyz)[1], (*xyz)[2]) < 1e-9)
        return refuse(*axis, "joint '" + read.name + "': axis has zero length");
    }
    const XMLElement* limit = element.FirstChildElement("limit");
    const bool bounded = read.type == "revolute" || read.type == "prismatic";
    if (limit == nullptr && bounded)
      return refuse(element, read.type + " joint '" + read.name + "' has no <limit>");
    if (limit != nullptr) {
      std::map<std::string, double> value;
      for (const std::string key : {"lower", "upper", "velocity", "effort"}) {
        // urdfdom requires effort and velocity; lower and upper default to 0.
        auto number = numbers(*limit, key.c_str(), 1, key == "velocity" || key == "effort");
        if (!number) return std::unexpected(number.error());
        value[key] = number->empty() ? 0.0 : (*number)[0];
      }
      if (bounded && value["lower"] > value["upper"])
        return refuse(*limit, "joint '" + read.name + "': lower limit " + shortest(value["lower"]) +
                                  " is above upper limit " + shortest(value["upper"]));
      if (value["velocity"] < 0.0 || value["effort"] < 0.0)
        return refuse(*limit, "joint '" + read.name + "': negative velocity or effort limit");
    }
    if (const XMLElement* mimic = element.FirstChildElement("mimic")) {
      const char* leader = mimic->Attribute("joint");
      if (leader == nullptr || *leader == '\0')
        return refuse(*mimic, "joint '" + read.name + "': <mimic> names no joint");
      if (read.type == "fixed") return refuse(*mimic, "fixed joint '" + read.name + "' cannot mimic a joint");
      read.mimic = leader;
      for (const char* key : {"multiplier", "offset"}) {
        if (auto number = numbers(*mimic, key, 1, false); !number) return std::unexpected(number.error());
      }
    }
    return read;
  }

 private:
  const std::filesystem::path& file_;
  const scenes::ResourceRoots& roots_;
};

// One tree: each link the child of at most one joint, exactly one root, every
// link reached from it, mimics led by movable joints that are not mimics.
Result<void> check_tree(Document& document, const std::filesystem::path& file) {
  std::map<std::string, const LinkElement*> links;
  for (const LinkElement& link : document.links) links[link.name] = &link;
  std::map<std::string, const JointElement*> joints;
  std::map<std::string, const JointElement*> parent_of;
  std::map<std::string, std::vector<std::string>> children;
  const auto at = [&](int line, const std::string& reason) {
    return core::bad_input(file.string(), line, reason);
  };
  for (const JointElement& joint : document.joints) {
    joints[joint.name] = &joint;
    for (const std::string& end : {joint.parent, joint.child}) {
      if (!links.contains(end))
        return at(joint.line, "joint '" + joint.name + "' names link '" + end + "', which does not exist");
    }
    if (const auto [it, added] = parent_of.emplace(joint.child, &joint); !added)
      return at(joint.line, "link '" + joint.child + "' is the child of both joint '" + it->second->name +
                                "' and joint '" + joint.name + "'");
    children[joint.parent].push_back(joint.child);
  }
  std::vector<std::string> roots;
  for (const LinkElement& link : document.links) {
    if (!parent_of.contains(link.name)) roots.push_back(link.name);
  }
  if (roots.empty())
    return at(document.robot_line, "the joints form a cycle: every link is the child of a joint");
  if (roots.size() > 1)
    return at(links[roots[1]]->line, "links '" + roots[0] + "' and '" + roots[1] +
                                         "' both have no parent joint: a URDF is one tree");
  document.root = roots[0];
  std::set<std::string> reached{document.root};
  std::vector<std::string> stack{document.root};
  while (!stack.empty()) {
    const std::string link = stack.back();
    stack.pop_back();
    for (const std::string& child : children[link]) {
      if (reached.insert(child).second) stack.push_back(child);
    }
  }
  for (const LinkElement& link : document.links) {
    if (!reached.contains(link.name))
      return at(parent_of[link.name]->line,
                "link '" + link.name + "' is on a cycle of joints, not below root '" + document.root + "'");
  }
  for (const JointElement& joint : document.joints) {
    if (joint.mimic.empty()) continue;
    const auto leader = joints.find(joint.mimic);
    if (leader == joints.end())
      return at(joint.line,
                "joint '" + joint.name + "' mimics joint '" + joint.mimic + "', which does not exist");
    if (leader->second == &joint) return at(joint.line, "joint '" + joint.name + "' mimics itself");
    if (leader->second->type == "fixed" || !leader->second->mimic.empty())
      return at(joint.line, "joint '" + joint.name + "' mimics joint '" + joint.mimic +
                                "', which is fixed or a mimic itself");
  }
  return {};
}

}  // namespace

Result<Document> read(const std::string& text, const std::filesystem::path& file,
                      const scenes::ResourceRoots& roots, const Limits& limits) {
  tinyxml2::XMLDocument xml;
  if (xml.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    return core::bad_input(file.string(), std::max(1, xml.ErrorLineNum()),
                           "not well-formed XML (" + xml_error_reason(xml.ErrorID()) + ")");
  const Reader reader(file, roots);
  const XMLElement* robot = xml.RootElement();
  if (robot == nullptr || std::string(robot->Name()) != "robot")
    return core::bad_input(file.string(), robot != nullptr ? robot->GetLineNum() : 1,
                           "the root element is not <robot>");
  Document document;
  document.robot_line = robot->GetLineNum();
  if (auto name = reader.name_of(*robot); !name) return std::unexpected(name.error());
  std::set<std::string> link_names, joint_names;
  for (const XMLElement* element = robot->FirstChildElement(); element != nullptr;
       element = element->NextSiblingElement()) {
    const std::string tag = element->Name();
    if (tag == "link") {
      auto link = reader.link(*element);
      if (!link) return std::unexpected(link.error());
      if (!link_names.insert(link->name).second)
        return reader.refuse(*element, "a second link named '" + link->name + "'");
      if (document.links.size() == limits.max_links)
        return reader.refuse(*element, "more than " + std::to_string(limits.max_links) + " links");
      document.links.push_back(std::move(*link));
    } else if (tag == "joint") {
      auto joint = reader.joint(*element);
      if (!joint) return std::unexpected(joint.error());
      if (!joint_names.insert(joint->name).second)
        return reader.refuse(*element, "a second joint named '" + joint->name + "'");
      if (document.joints.size() == limits.max_joints)
        return reader.refuse(*element, "more than " + std::to_string(limits.max_joints) + " joints");
      document.joints.push_back(std::move(*joint));
    }
  }
  if (document.links.empty()) return reader.refuse(*robot, "the robot has no <link>");
  if (auto ok = check_tree(document, file); !ok) return std::unexpected(ok.error());
  return document;
}

}  // namespace eugene::robots::urdf_document
