#include "urdf_document.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <utility>
#include <vector>

namespace bondc::robot::detail {

namespace {

constexpr const char* kSupported = "bondc supports revolute, continuous, prismatic and fixed joints";

std::string attribute(const TiXmlElement& e, const char* name) {
  const char* value = e.Attribute(name);
  return value != nullptr ? value : "";
}

// The `link` attribute of the <parent> or <child> of a joint, and that element.
std::pair<std::string, const TiXmlElement*> joint_link(const TiXmlElement& joint, const char* which) {
  const TiXmlElement* e = joint.FirstChildElement(which);
  return {e != nullptr ? attribute(*e, "link") : "", e};
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + ("'" + names[i] + "'");
  return text;
}

// The attributes urdfdom reads as numbers (or lists of numbers).
constexpr std::array kNumericAttributes = {
    "xyz",      "rpy",      "value",      "ixx",      "ixy",        "ixz",        "iyy",           "iyz",
    "izz",      "lower",    "upper",      "effort",   "velocity",   "damping",    "friction",      "multiplier",
    "offset",   "rising",   "falling",    "radius",   "length",     "size",       "scale",         "soft_lower_limit",
    "soft_upper_limit",     "k_position", "k_velocity"};

// The first token of `text` that reads as a number which is not finite
// ("nan", "inf", "1e999"); tokens that are no number are left to urdfdom.
std::optional<std::string> non_finite_token(const std::string& text) {
  std::istringstream words(text);
  std::string word;
  while (words >> word) {
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    if (end != word.c_str() && *end == '\0' && !std::isfinite(v)) return word;
  }
  return std::nullopt;
}

}  // namespace

UrdfDocument::UrdfDocument(const std::string& xml) {
  doc_.Parse(xml.c_str());
  if (doc_.Error()) {
    // TinyXML counts from 1 and reports 0 when it has no location (end of text).
    const int line = doc_.ErrorRow() > 0 ? doc_.ErrorRow() : 0;
    problem_ = UrdfProblem{std::string("malformed XML: ") + doc_.ErrorDesc(), line, line > 0 ? doc_.ErrorCol() : 0};
    return;
  }
  const TiXmlElement* robot = doc_.FirstChildElement("robot");
  if (robot == nullptr) {
    problem_ = UrdfProblem{"malformed URDF: no <robot> element"};
    return;
  }
  check(*robot);
}

UrdfProblem UrdfDocument::at_inertial(const std::string& link, std::string message) const {
  UrdfProblem p{std::move(message)};
  const auto it = links_.find(link);
  if (it == links_.end()) return p;
  const TiXmlElement* inertial = it->second->FirstChildElement("inertial");
  const TiXmlElement* where = inertial != nullptr ? inertial : it->second;
  p.line = where->Row();
  p.column = where->Column();
  return p;
}

void UrdfDocument::check(const TiXmlElement& robot) {
  if (!check_joint_types(robot) || !check_names(robot)) return;
  for (const TiXmlElement* e = robot.FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    if (e->ValueStr() != "link" && e->ValueStr() != "joint") continue;
    if (!check_numbers(*e, e->ValueStr() + " '" + attribute(*e, "name") + "'")) return;
  }
  check_tree(robot);
}

bool UrdfDocument::fail(const TiXmlBase* where, std::string message) {
  problem_ = UrdfProblem{std::move(message), where != nullptr ? where->Row() : 0, where != nullptr ? where->Column() : 0};
  return false;
}

// Every unsupported joint type reads alike, including ones urdfdom does not know.
bool UrdfDocument::check_joint_types(const TiXmlElement& robot) {
  for (const TiXmlElement* joint = robot.FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const char* type = joint->Attribute("type");
    const std::string type_text = type ? type : "";
    if (type_text == "revolute" || type_text == "continuous" || type_text == "prismatic" || type_text == "fixed")
      continue;
    const std::string name = attribute(*joint, "name");
    if (type == nullptr) return fail(joint, "joint '" + name + "' has no type; " + kSupported);
    problem_ = UrdfProblem{"joint '" + name + "' has type '" + type_text + "'; " + kSupported};
    return false;
  }
  return true;
}

// Links and joints have names, each name once.
bool UrdfDocument::check_names(const TiXmlElement& robot) {
  for (const char* kind : {"link", "joint"}) {
    auto& seen = std::string(kind) == "link" ? links_ : joints_;
    for (const TiXmlElement* e = robot.FirstChildElement(kind); e != nullptr; e = e->NextSiblingElement(kind)) {
      const std::string name = attribute(*e, "name");
      if (name.empty()) return fail(e, std::string("a <") + kind + "> has no name");
      const auto [it, added] = seen.emplace(name, e);
      if (!added)
        return fail(e, std::string(kind) + " '" + name + "' is defined twice (first at line " +
                           std::to_string(it->second->Row()) + ")");
    }
  }
  if (links_.empty()) return fail(&robot, "the robot has no <link>");
  return true;
}

// A non-finite number would reach the dynamics as NaN; urdfdom's own parsing
// rejects some spellings but says neither where nor which.
bool UrdfDocument::check_numbers(const TiXmlElement& element, const std::string& owner) {
  for (const char* name : kNumericAttributes) {
    const char* value = element.Attribute(name);
    if (value == nullptr) continue;
    if (auto token = non_finite_token(value))
      return fail(&element, owner + ": <" + element.ValueStr() + " " + name + "=\"" + value + "\">: '" + *token +
                                "' is not a finite number");
  }
  for (const TiXmlElement* child = element.FirstChildElement(); child != nullptr; child = child->NextSiblingElement())
    if (!check_numbers(*child, owner)) return false;
  return true;
}

// The links and joints form one tree: every joint connects two defined links,
// every link has at most one parent joint, following parents never loops, and
// exactly one link (the root) has none.
bool UrdfDocument::check_tree(const TiXmlElement& robot) {
  std::map<std::string, const TiXmlElement*> parent_joint;  // child link -> its joint
  for (const TiXmlElement* joint = robot.FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const std::string name = attribute(*joint, "name");
    for (const char* which : {"parent", "child"}) {
      const auto [link, element] = joint_link(*joint, which);
      if (element == nullptr || link.empty())
        return fail(element != nullptr ? element : joint,
                    "joint '" + name + "' has no <" + which + " link=\"...\">");
      if (links_.count(link) == 0)
        return fail(element, "joint '" + name + "' names " + which + " link '" + link + "', which is not defined");
    }
    const auto [child, child_element] = joint_link(*joint, "child");
    const auto [it, added] = parent_joint.emplace(child, joint);
    if (!added) {
      const TiXmlElement& first = *it->second;
      return fail(child_element, "link '" + child + "' is the child of two joints, '" + attribute(first, "name") +
                                     "' (line " + std::to_string(first.Row()) + ") and '" + name +
                                     "': a kinematic loop; bondc supports kinematic trees only");
    }
  }
  // Each link has at most one parent: walking up from a link either ends at
  // a root or comes back to a link of the walk (a cycle).
  std::map<std::string, int> walk_of;  // link -> index of the walk that reached it first
  int walk = 0;
  for (const auto& [start, element] : links_) {
    ++walk;
    std::string link = start;
    while (walk_of.emplace(link, walk).second) {
      const auto up = parent_joint.find(link);
      if (up == parent_joint.end()) break;
      link = joint_link(*up->second, "parent").first;
    }
    if (walk_of[link] != walk || parent_joint.count(link) == 0) continue;
    // `link` is on a cycle: collect its joints, child to parent, from the
    // one that comes first in the file.
    std::vector<const TiXmlElement*> cycle;
    std::string at = link;
    do {
      cycle.push_back(parent_joint.at(at));
      at = joint_link(*cycle.back(), "parent").first;
    } while (at != link);
    std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end(), [](auto* a, auto* b) {
                  return a->Row() < b->Row() || (a->Row() == b->Row() && a->Column() < b->Column());
                }), cycle.end());
    std::vector<std::string> joints;
    for (const TiXmlElement* j : cycle) joints.push_back(attribute(*j, "name"));
    return fail(cycle.front(), "joint" + std::string(joints.size() == 1 ? " " : "s ") + quoted_list(joints) +
                                   (joints.size() == 1 ? " connects link '" + link + "' to itself"
                                                       : " form a cycle; bondc supports kinematic trees only"));
  }
  std::vector<std::string> roots;
  const TiXmlElement* second_root = nullptr;
  for (const TiXmlElement* e = robot.FirstChildElement("link"); e != nullptr; e = e->NextSiblingElement("link")) {
    if (parent_joint.count(attribute(*e, "name")) != 0) continue;
    roots.push_back(attribute(*e, "name"));
    if (roots.size() == 2) second_root = e;
  }
  if (roots.size() > 1)
    return fail(second_root, "the robot has " + std::to_string(roots.size()) + " root links, " + quoted_list(roots) +
                                 " (links that are no joint's child); connect them into one tree");
  return true;
}

}  // namespace bondc::robot::detail
