#pragma once
// Internal (not installed): strict parsing and validated reading of YAML for the file loaders
// (scenario, session, allowed collisions, camera intrinsics). Every failure throws InputError
// "<source>: <field>: expected <...>, got <...>". Field names are dotted paths ("trays[2].size");
// relative file paths resolve against base_dir.
//
// Strict parsing (parseStrictYaml) refuses what YAML::Load silently accepts: a second document, a
// key given twice in one mapping (YAML::Load keeps the first), a key that is not a scalar (a
// sequence, a mapping, an alias or null), nesting deeper than kMaxYamlDepth and more than
// kMaxYamlNodes nodes with aliases expanded (a "billion laughs" file), and an alias used inside its
// own anchor. These errors read "<source>:<line>: <field>: expected ..., got ...".

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <set>
#include <string>
#include <vector>

namespace baseplan::detail {

/// Limits of parseStrictYaml.
inline constexpr int kMaxYamlDepth = 64;
inline constexpr long kMaxYamlNodes = 1000000;

/// Parses `text` strictly (see above); `source` names it in errors. An empty text gives a null
/// node. Throws InputError.
YAML::Node parseStrictYaml(const std::string& text, const std::string& source);

/// Reads the regular file `path` (common/input_file.h: no FIFO or device, at most
/// kMaxTextFileBytes) and parses it strictly; `what` names the expected content ("scenario YAML").
YAML::Node loadStrictYamlFile(const std::string& path, const std::string& what);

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

  /// Largest length or coordinate a file may state [m] (beyond it a scene is no longer a room and
  /// grids over it cannot be allocated).
  static constexpr double kMaxLength = 1000.0;

  /// A finite number.
  double number(const YAML::Node& n, const std::string& field) const;
  /// A finite number in [lo, hi] (`unit` is appended to the bounds in the message).
  double numberIn(const YAML::Node& n, const std::string& field, double lo, double hi,
                  const std::string& unit = "") const;
  /// In (0, max].
  double positive(const YAML::Node& n, const std::string& field, double max = kMaxLength) const;
  /// In [0, max].
  double nonNegative(const YAML::Node& n, const std::string& field,
                     double max = kMaxLength) const;
  int integer(const YAML::Node& n, const std::string& field) const;
  /// An integer in [lo, hi].
  int integerIn(const YAML::Node& n, const std::string& field, int lo, int hi) const;
  bool boolean(const YAML::Node& n, const std::string& field) const;
  std::string string(const YAML::Node& n, const std::string& field) const;
  /// One of `choices` (exact match).
  std::string choice(const YAML::Node& n, const std::string& field,
                     const std::vector<std::string>& choices) const;
  /// Exactly `count` finite numbers; `what` describes the expected form.
  std::vector<double> numbers(const YAML::Node& n, const std::string& field, size_t count,
                              const std::string& what) const;
  /// Three numbers in (0, max] [m].
  Eigen::Vector3d positiveSize3(const YAML::Node& n, const std::string& field,
                                double max = kMaxLength) const;
  /// [x, y, z, roll, pitch, yaw] or [x, y, z] (R = Rz(yaw) Ry(pitch) Rx(roll)); |x|, |y|, |z| <=
  /// kMaxLength, |angles| <= 100 rad.
  Eigen::Isometry3d pose(const YAML::Node& n, const std::string& field) const;
  /// [x, y, yaw], with the same bounds.
  Eigen::Vector3d planar(const YAML::Node& n, const std::string& field) const;
  std::vector<std::string> strings(const YAML::Node& n, const std::string& field) const;
  YAML::Node sequence(const YAML::Node& n, const std::string& field) const;
  /// Resolves a relative path against base_dir; the file must be a readable regular file (no FIFO,
  /// device or folder: common/input_file.h). With `confine_to` non-empty, the path must be relative
  /// and lie inside that folder, links resolved ("../" or a link out of it is refused). Returns the
  /// normalised path.
  std::string file(const YAML::Node& n, const std::string& field,
                   const std::string& confine_to = "") const;

  const std::string& source() const { return source_; }
  const std::string& baseDir() const { return base_dir_; }

 private:
  std::string source_;
  std::string base_dir_;
};

}  // namespace baseplan::detail
