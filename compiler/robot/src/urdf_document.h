#pragma once
/// @file
/// The checks of a URDF made on its XML before urdfdom reads it, where every
/// element still has its line and column: well-formedness, the joint types
/// bondc supports, the link tree (unique names, existing links, one parent per
/// link, no cycle, one root) and finite numbers. urdfdom accepts a link with
/// two parent joints (a kinematic loop) and then lists it under both; these
/// checks make every such document an error that points at the element.

#include <map>
#include <optional>
#include <string>

#include <tinyxml.h>

namespace bondc::robot::detail {

/// A problem of a URDF document; line and column are 0 when unknown.
struct UrdfProblem {
  std::string message;
  int line = 0;
  int column = 0;
};

/// A URDF's XML with the element of each link by name.
class UrdfDocument {
 public:
  /// Parses `xml`; problem() is the first problem found, if any.
  explicit UrdfDocument(const std::string& xml);
  UrdfDocument(const UrdfDocument&) = delete;
  UrdfDocument& operator=(const UrdfDocument&) = delete;

  [[nodiscard]] const std::optional<UrdfProblem>& problem() const noexcept { return problem_; }
  /// `message` placed at the <inertial> of link `link` (at the link when it
  /// has none).
  [[nodiscard]] UrdfProblem at_inertial(const std::string& link, std::string message) const;

 private:
  void check(const TiXmlElement& robot);
  bool check_joint_types(const TiXmlElement& robot);
  bool check_names(const TiXmlElement& robot);
  bool check_tree(const TiXmlElement& robot);
  bool check_numbers(const TiXmlElement& element, const std::string& owner);
  bool fail(const TiXmlBase* where, std::string message);

  TiXmlDocument doc_;
  std::map<std::string, const TiXmlElement*> links_;
  std::map<std::string, const TiXmlElement*> joints_;
  std::optional<UrdfProblem> problem_;
};

}  // namespace bondc::robot::detail
