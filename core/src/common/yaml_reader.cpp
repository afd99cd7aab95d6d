#include "yaml_reader.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "baseplan/common/error.h"
#include "baseplan/common/format.h"
#include "baseplan/common/input_file.h"
#include "baseplan/common/pose.h"

namespace baseplan::detail {

namespace fs = std::filesystem;

namespace {

// Walks the parser's events (before any node is built) and refuses what parseStrictYaml refuses.
class StrictChecker : public YAML::EventHandler {
 public:
  explicit StrictChecker(std::string source) : source_(std::move(source)) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1)
      fail(mark, "(document)", "a single YAML document", "a second document (after \"---\")");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (keyExpected()) fail(mark, field(), "a key", "an empty (null) key");
    leaf(mark, anchor, 1);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (keyExpected()) fail(mark, field(), "a plain key", "an alias as key");
    const auto it = anchor_sizes_.find(anchor);
    if (it == anchor_sizes_.end())
      fail(mark, field(), "an alias of a complete anchor", "an alias used inside its own anchor");
    leaf(mark, YAML::NullAnchor, it->second);
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    if (keyExpected()) {
      Frame& f = stack_.back();
      const auto [it, fresh] = f.keys.emplace(value, mark.line + 1);
      if (!fresh)
        fail(mark, f.field.empty() ? "(top level)" : f.field, "each key once",
             "\"" + value + "\" a second time (first at line " + std::to_string(it->second) + ")");
      f.key = value;
      f.expect_key = false;
      count(mark, 1);
      if (anchor != YAML::NullAnchor) anchor_sizes_[anchor] = 1;
      return;
    }
    leaf(mark, anchor, 1);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, anchor, true);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    bool map = false;
    bool expect_key = true;  // maps: the next node is a key
    std::string field;       // of this node
    std::string key;         // maps: the current key
    std::size_t index = 0;   // sequences: the next item
    std::map<std::string, int> keys;
    YAML::anchor_t anchor = YAML::NullAnchor;
    long nodes_at_start = 0;
  };

  bool keyExpected() const { return !stack_.empty() && stack_.back().map && stack_.back().expect_key; }

  // The field of the node that comes next.
  std::string field() const {
    if (stack_.empty()) return "(top level)";
    const Frame& f = stack_.back();
    if (!f.map) return f.field + "[" + std::to_string(f.index) + "]";
    if (f.expect_key) return f.field.empty() ? "(top level)" : f.field;
    return f.field.empty() ? f.key : f.field + "." + f.key;
  }

  // A value (or sequence item) is complete.
  void advance() {
    if (stack_.empty()) return;
    Frame& f = stack_.back();
    if (f.map)
      f.expect_key = true;
    else
      ++f.index;
  }

  void count(const YAML::Mark& mark, long n) {
    nodes_ += n;
    if (nodes_ > kMaxYamlNodes)
      fail(mark, field(), "at most " + std::to_string(kMaxYamlNodes) + " nodes (aliases expanded)",
           "more");
  }

  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, long size) {
    count(mark, size);
    if (anchor != YAML::NullAnchor) anchor_sizes_[anchor] = size;
    advance();
  }

  void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool map) {
    if (keyExpected())
      fail(mark, field(), "a plain (scalar) key",
           std::string("a ") + (map ? "mapping" : "sequence") + " as key");
    if (static_cast<int>(stack_.size()) >= kMaxYamlDepth)
      fail(mark, field(), "at most " + std::to_string(kMaxYamlDepth) + " levels of nesting",
           "deeper nesting");
    count(mark, 1);
    Frame f;
    f.map = map;
    f.field = stack_.empty() ? "" : field();
    f.anchor = anchor;
    f.nodes_at_start = nodes_;
    stack_.push_back(std::move(f));
  }

  void close() {
    if (stack_.empty()) return;
    const Frame f = std::move(stack_.back());
    stack_.pop_back();
    if (f.anchor != YAML::NullAnchor) anchor_sizes_[f.anchor] = nodes_ - f.nodes_at_start + 1;
    advance();
  }

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& field,
                         const std::string& expected, const std::string& got) const {
    throw InputError(source_ + ":" + std::to_string(mark.line + 1) + ": " + field + ": expected " +
                     expected + ", got " + got);
  }

  std::string source_;
  int documents_ = 0;
  long nodes_ = 0;
  std::vector<Frame> stack_;
  std::map<YAML::anchor_t, long> anchor_sizes_;
};

}  // namespace

YAML::Node parseStrictYaml(const std::string& text, const std::string& source) {
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    StrictChecker checker(source);
    while (parser.HandleNextDocument(checker)) {
    }
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": malformed YAML: " + e.what());
  }
}

YAML::Node loadStrictYamlFile(const std::string& path, const std::string& what) {
  return parseStrictYaml(readRegularFile(path, what, kMaxTextFileBytes), path);
}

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
    if (!kv.first.IsScalar()) fail(join(field, "(key)"), "a plain (scalar) key", showYaml(kv.first));
    const std::string key = kv.first.Scalar();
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
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(field, "a number", showYaml(n));
  }
  if (!std::isfinite(v)) fail(field, "a finite number", showYaml(n));
  return v;
}

double YamlReader::numberIn(const YAML::Node& n, const std::string& field, double lo, double hi,
                            const std::string& unit) const {
  const double v = number(n, field);
  if (!(v >= lo && v <= hi))
    fail(field, "a number in [" + significant(lo) + ", " + significant(hi) + "]" + unit,
         showYaml(n));
  return v;
}

double YamlReader::positive(const YAML::Node& n, const std::string& field, double max) const {
  const double v = number(n, field);
  if (!(v > 0) || !(v <= max))
    fail(field, "a positive number (at most " + significant(max) + ")", showYaml(n));
  return v;
}

double YamlReader::nonNegative(const YAML::Node& n, const std::string& field, double max) const {
  const double v = number(n, field);
  if (!(v >= 0) || !(v <= max))
    fail(field, "a non-negative number (at most " + significant(max) + ")", showYaml(n));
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

int YamlReader::integerIn(const YAML::Node& n, const std::string& field, int lo, int hi) const {
  const int v = integer(n, field);
  if (v < lo || v > hi)
    fail(field, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
         showYaml(n));
  return v;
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

Eigen::Vector3d YamlReader::positiveSize3(const YAML::Node& n, const std::string& field,
                                          double max) const {
  const std::string what = "three positive numbers [x, y, z] of at most " + significant(max) + " m";
  const auto v = numbers(n, field, 3, what);
  for (double x : v)
    if (!(x > 0) || !(x <= max)) fail(field, what, showYaml(n));
  return {v[0], v[1], v[2]};
}

namespace {
constexpr double kMaxAngle = 100.0;  // [rad]
}

Eigen::Isometry3d YamlReader::pose(const YAML::Node& n, const std::string& field) const {
  const std::string what =
      "[x, y, z, roll, pitch, yaw] or [x, y, z] (|x|, |y|, |z| <= " + significant(kMaxLength) +
      " m, |angles| <= " + significant(kMaxAngle) + " rad)";
  if (!n.IsSequence() || (n.size() != 6 && n.size() != 3)) fail(field, what, showYaml(n));
  const auto v = numbers(n, field, n.size(), what);
  for (size_t i = 0; i < v.size(); ++i)
    if (std::abs(v[i]) > (i < 3 ? kMaxLength : kMaxAngle)) fail(field, what, showYaml(n));
  Pose6 p;
  p.x = v[0], p.y = v[1], p.z = v[2];
  if (v.size() == 6) p.roll = v[3], p.pitch = v[4], p.yaw = v[5];
  return toIsometry(p);
}

Eigen::Vector3d YamlReader::planar(const YAML::Node& n, const std::string& field) const {
  const std::string what = "[x, y, yaw] (|x|, |y| <= " + significant(kMaxLength) +
                           " m, |yaw| <= " + significant(kMaxAngle) + " rad)";
  const auto v = numbers(n, field, 3, what);
  if (std::abs(v[0]) > kMaxLength || std::abs(v[1]) > kMaxLength || std::abs(v[2]) > kMaxAngle)
    fail(field, what, showYaml(n));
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

std::string YamlReader::file(const YAML::Node& n, const std::string& field,
                             const std::string& confine_to) const {
  const std::string s = string(n, field);
  fs::path p(s);
  if (!confine_to.empty() && p.is_absolute())
    fail(field, "a path relative to " + confine_to + " (or allow_absolute_paths: true)",
         "the absolute path \"" + s + "\"");
  if (p.is_relative()) p = fs::path(base_dir_) / p;
  p = p.lexically_normal();
  if (!confine_to.empty()) {
    std::error_code ec;
    const fs::path root = fs::weakly_canonical(fs::absolute(confine_to), ec);
    const fs::path real = fs::weakly_canonical(fs::absolute(p), ec);
    const fs::path rel = real.lexically_relative(root);
    if (rel.empty() || *rel.begin() == "..")
      fail(field, "a file inside " + root.string() + " (or allow_absolute_paths: true)",
           "\"" + s + "\", which resolves to " + real.string());
  }
  const std::string kind = describePath(p.string());
  if (kind != "a regular file" && kind != "a regular file (through a link)")
    fail(field, "a readable regular file", "\"" + s + "\" (" + p.string() + ": " + kind + ")");
  std::ifstream in(p, std::ios::binary);
  if (!in) fail(field, "a readable file", "\"" + s + "\" (" + p.string() + " cannot be opened)");
  return p.string();
}

}  // namespace baseplan::detail
