#include "yaml_reader.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "baseplan/common/error.h"
#include "baseplan/common/pose.h"

namespace baseplan::detail {

namespace fs = std::filesystem;

std::string showYaml(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  YAML::Emitter e;
  e << YAML::Flow << n;
  std::string s = e.c_str();
  if (s.size() > 80) s = s.substr(0, 77) + "...";
  return s;
}

void YamlReader::fail(const std::string& field, const std::string& expected,
                      const std::string& got) const {
  throw InputError::field(source_, field, expected, got);
}

void YamlReader::checkKeys(const YAML::Node& n, const std::string& field,
                           const std::set<std::string>& allowed) const {
  if (!n.IsMap()) fail(field.empty() ? "(top level)" : field, "a mapping", showYaml(n));
  for (const auto& kv : n) {
    const std::string key = kv.first.as<std::string>();
    if (!allowed.count(key)) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(join(field, key), "one of the keys {" + list + "}", "unknown key \"" + key + "\"");
    }
  }
}

YAML::Node YamlReader::required(const YAML::Node& n, const std::string& key,
                                const std::string& field) const {
  YAML::Node c = n[key];
  if (!c.IsDefined() || c.IsNull()) fail(join(field, key), "a value", "a missing field");
  return c;
}

double YamlReader::number(const YAML::Node& n, const std::string& field) const {
  if (!n.IsScalar()) fail(field, "a number", showYaml(n));
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    fail(field, "a number", showYaml(n));
  }
}

double YamlReader::positive(const YAML::Node& n, const std::string& field) const {
  const double v = number(n, field);
  if (!(v > 0) || !std::isfinite(v)) fail(field, "a positive number", showYaml(n));
  return v;
}

double YamlReader::nonNegative(const YAML::Node& n, const std::string& field) const {
  const double v = number(n, field);
  if (!(v >= 0) || !std::isfinite(v)) fail(field, "a non-negative number", showYaml(n));
  return v;
}

int YamlReader::integer(const YAML::Node& n, const std::string& field) const {
  if (!n.IsScalar()) fail(field, "an integer", showYaml(n));
  try {
    return n.as<int>();
  } catch (const YAML::Exception&) {
    fail(field, "an integer", showYaml(n));
  }
}

bool YamlReader::boolean(const YAML::Node& n, const std::string& field) const {
  if (!n.IsScalar()) fail(field, "true or false", showYaml(n));
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(field, "true or false", showYaml(n));
  }
}

std::string YamlReader::string(const YAML::Node& n, const std::string& field) const {
  if (!n.IsScalar() || n.as<std::string>().empty()) fail(field, "a non-empty string", showYaml(n));
  return n.as<std::string>();
}

std::string YamlReader::choice(const YAML::Node& n, const std::string& field,
                               const std::vector<std::string>& choices) const {
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : " | ") + c;
  if (!n.IsScalar()) fail(field, list, showYaml(n));
  const std::string s = n.as<std::string>();
  for (const std::string& c : choices)
    if (s == c) return s;
  fail(field, list, showYaml(n));
}

std::vector<double> YamlReader::numbers(const YAML::Node& n, const std::string& field, size_t count,
                                        const std::string& what) const {
  if (!n.IsSequence() || n.size() != count) fail(field, what, showYaml(n));
  std::vector<double> v;
  for (size_t i = 0; i < count; ++i) {
    if (!n[i].IsScalar()) fail(field, what, showYaml(n));
    try {
      v.push_back(n[i].as<double>());
    } catch (const YAML::Exception&) {
      fail(field, what, showYaml(n));
    }
    if (!std::isfinite(v.back())) fail(field, what, showYaml(n));
  }
  return v;
}

Eigen::Vector3d YamlReader::positiveSize3(const YAML::Node& n, const std::string& field) const {
  const std::string what = "three positive numbers [x, y, z]";
  const auto v = numbers(n, field, 3, what);
  for (double x : v)
    if (!(x > 0)) fail(field, what, showYaml(n));
  return {v[0], v[1], v[2]};
}

Eigen::Isometry3d YamlReader::pose(const YAML::Node& n, const std::string& field) const {
  const std::string what = "[x, y, z, roll, pitch, yaw] or [x, y, z]";
  if (!n.IsSequence() || (n.size() != 6 && n.size() != 3)) fail(field, what, showYaml(n));
  const auto v = numbers(n, field, n.size(), what);
  Pose6 p;
  p.x = v[0], p.y = v[1], p.z = v[2];
  if (v.size() == 6) p.roll = v[3], p.pitch = v[4], p.yaw = v[5];
  return toIsometry(p);
}

Eigen::Vector3d YamlReader::planar(const YAML::Node& n, const std::string& field) const {
  const auto v = numbers(n, field, 3, "[x, y, yaw]");
  return {v[0], v[1], v[2]};
}

std::vector<std::string> YamlReader::strings(const YAML::Node& n, const std::string& field) const {
  if (!n.IsSequence()) fail(field, "a list of ids", showYaml(n));
  std::vector<std::string> out;
  for (size_t i = 0; i < n.size(); ++i)
    out.push_back(string(n[i], field + "[" + std::to_string(i) + "]"));
  return out;
}

YAML::Node YamlReader::sequence(const YAML::Node& n, const std::string& field) const {
  if (!n.IsSequence()) fail(field, "a list", showYaml(n));
  return n;
}

std::string YamlReader::file(const YAML::Node& n, const std::string& field) const {
  const std::string s = string(n, field);
  fs::path p(s);
  if (p.is_relative()) p = fs::path(base_dir_) / p;
  p = p.lexically_normal();
  std::error_code ec;
  if (fs::is_directory(p, ec))
    fail(field, "a readable file", "\"" + s + "\" (" + p.string() + " is a directory)");
  std::ifstream in(p, std::ios::binary);
  if (!in) fail(field, "a readable file", "\"" + s + "\" (" + p.string() + " cannot be opened)");
  return p.string();
}

}  // namespace baseplan::detail
