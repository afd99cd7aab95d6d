#pragma once
// Internal (not installed): validated reading of YAML nodes for the file loaders (scenario,
// session). Every failure throws InputError "<source>: <field>: expected <...>, got <...>".
// Field names are dotted paths ("trays[2].size"); relative file paths resolve against base_dir.

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <set>
#include <string>
#include <vector>

namespace baseplan::detail {

/// A short flow-style rendering of a node for error messages ("nothing" when absent/null).
std::string showYaml(const YAML::Node& n);

class YamlReader {
 public:
  YamlReader(std::string source, std::string base_dir)
      : source_(std::move(source)), base_dir_(std::move(base_dir)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& expected,
                         const std::string& got) const;

  /// n must be a mapping whose keys are all in `allowed`.
  void checkKeys(const YAML::Node& n, const std::string& field,
                 const std::set<std::string>& allowed) const;
  /// n[key], which must be present and not null.
  YAML::Node required(const YAML::Node& n, const std::string& key, const std::string& field) const;
  static std::string join(const std::string& field, const std::string& key) {
    return field.empty() ? key : field + "." + key;
  }

  double number(const YAML::Node& n, const std::string& field) const;
  double positive(const YAML::Node& n, const std::string& field) const;
  double nonNegative(const YAML::Node& n, const std::string& field) const;
  int integer(const YAML::Node& n, const std::string& field) const;
  bool boolean(const YAML::Node& n, const std::string& field) const;
  std::string string(const YAML::Node& n, const std::string& field) const;
  /// One of `choices` (exact match).
  std::string choice(const YAML::Node& n, const std::string& field,
                     const std::vector<std::string>& choices) const;
  /// Exactly `count` finite numbers; `what` describes the expected form.
  std::vector<double> numbers(const YAML::Node& n, const std::string& field, size_t count,
                              const std::string& what) const;
  Eigen::Vector3d positiveSize3(const YAML::Node& n, const std::string& field) const;
  /// [x, y, z, roll, pitch, yaw] or [x, y, z] (R = Rz(yaw) Ry(pitch) Rx(roll)).
  Eigen::Isometry3d pose(const YAML::Node& n, const std::string& field) const;
  /// [x, y, yaw].
  Eigen::Vector3d planar(const YAML::Node& n, const std::string& field) const;
  std::vector<std::string> strings(const YAML::Node& n, const std::string& field) const;
  YAML::Node sequence(const YAML::Node& n, const std::string& field) const;
  /// Resolves a relative path against base_dir; the file must exist and be readable. Returns the
  /// normalised path.
  std::string file(const YAML::Node& n, const std::string& field) const;

  const std::string& source() const { return source_; }
  const std::string& baseDir() const { return base_dir_; }

 private:
  std::string source_;
  std::string base_dir_;
};

}  // namespace baseplan::detail
