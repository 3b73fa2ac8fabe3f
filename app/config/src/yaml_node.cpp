#include "yaml_node.hpp"

#include <cmath>
#include <fstream>

#include "mcid/core/errors.hpp"

namespace mcid::config {

namespace {
std::string where(const std::string& file, const std::string& path) {
  return path.empty() ? file : file + ": " + path;
}
std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "null";
  if (n.IsSequence()) return "a sequence";
  if (n.IsMap()) return "a map";
  return "'" + n.Scalar() + "'";
}
}  // namespace

YamlNode YamlNode::loadFile(const std::string& file) {
  std::ifstream in(file);
  MCID_THROW_UNLESS(in.good(), ConfigError, file, ": cannot open file");
  try {
    return YamlNode(YAML::LoadFile(file), file, "");
  } catch (const YAML::Exception& e) {
    throw ConfigError(
        detail::concat(file, ": line ", e.mark.line + 1, ": malformed YAML: ", e.msg));
  }
}

YamlNode YamlNode::fromString(const std::string& text, const std::string& file_label) {
  try {
    return YamlNode(YAML::Load(text), file_label, "");
  } catch (const YAML::Exception& e) {
    throw ConfigError(
        detail::concat(file_label, ": line ", e.mark.line + 1, ": malformed YAML: ", e.msg));
  }
}

std::string YamlNode::childPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool YamlNode::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

YamlNode YamlNode::operator[](const std::string& key) const {
  if (!node_.IsMap()) fail("expected a map with key '" + key + "', got " + describe(node_));
  YAML::Node child = node_[key];
  if (!child.IsDefined())
    throw ConfigError(where(file_, childPath(key)) + ": missing required key");
  return YamlNode(child, file_, childPath(key));
}

YamlNode YamlNode::at(std::size_t i) const {
  if (!node_.IsSequence()) fail("expected a sequence, got " + describe(node_));
  if (i >= node_.size())
    fail(detail::concat("index ", i, " out of range (size ", node_.size(), ")"));
  return YamlNode(node_[i], file_, detail::concat(path_, "[", i, "]"));
}

std::size_t YamlNode::size() const {
  return (node_.IsSequence() || node_.IsMap()) ? node_.size() : 0;
}

std::vector<std::string> YamlNode::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

double YamlNode::asDouble() const {
  if (!node_.IsScalar()) fail("expected a number, got " + describe(node_));
  try {
    const double v = node_.as<double>();
    if (!std::isfinite(v)) fail("expected a finite number, got " + describe(node_));
    return v;
  } catch (const YAML::Exception&) {
    fail("expected a number, got " + describe(node_));
  }
}

int YamlNode::asInt() const {
  if (!node_.IsScalar()) fail("expected an integer, got " + describe(node_));
  try {
    return node_.as<int>();
  } catch (const YAML::Exception&) {
    fail("expected an integer, got " + describe(node_));
  }
}

bool YamlNode::asBool() const {
  if (!node_.IsScalar()) fail("expected true or false, got " + describe(node_));
  try {
    return node_.as<bool>();
  } catch (const YAML::Exception&) {
    fail("expected true or false, got " + describe(node_));
  }
}

std::string YamlNode::asString() const {
  if (!node_.IsScalar()) fail("expected a string, got " + describe(node_));
  return node_.Scalar();
}

Eigen::VectorXd YamlNode::asVector(int expected_size) const {
  if (!node_.IsSequence()) fail("expected a sequence of numbers, got " + describe(node_));
  if (expected_size >= 0 && static_cast<int>(node_.size()) != expected_size)
    fail(detail::concat("expected ", expected_size, " numbers, got ", node_.size()));
  Eigen::VectorXd v(static_cast<Eigen::Index>(node_.size()));
  for (std::size_t i = 0; i < node_.size(); ++i) v[static_cast<Eigen::Index>(i)] = at(i).asDouble();
  return v;
}

double YamlNode::getDouble(const std::string& key, double fallback) const {
  return has(key) ? (*this)[key].asDouble() : fallback;
}
int YamlNode::getInt(const std::string& key, int fallback) const {
  return has(key) ? (*this)[key].asInt() : fallback;
}
bool YamlNode::getBool(const std::string& key, bool fallback) const {
  return has(key) ? (*this)[key].asBool() : fallback;
}
std::string YamlNode::getString(const std::string& key, const std::string& fallback) const {
  return has(key) ? (*this)[key].asString() : fallback;
}

void YamlNode::allowOnly(std::initializer_list<std::string_view> allowed) const {
  if (isNull()) return;
  if (!node_.IsMap()) fail("expected a map, got " + describe(node_));
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    bool known = false;
    for (auto a : allowed) known = known || (a == key);
    if (!known) {
      std::string list;
      for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      throw ConfigError(where(file_, childPath(key)) + ": unknown key (allowed: " + list + ")");
    }
  }
}

void YamlNode::fail(const std::string& what) const {
  throw ConfigError(where(file_, path_.empty() ? "(document root)" : path_) + ": " + what);
}

void setScalarByPath(YamlNode& root, const std::string& dotted_path, const std::string& value) {
  // Walk "a.b[2].c" one token at a time, never creating keys: an unknown path is an error.
  YAML::Node node = root.raw();
  std::string walked;
  std::size_t pos = 0;
  while (pos <= dotted_path.size()) {
    std::size_t end = dotted_path.find('.', pos);
    if (end == std::string::npos) end = dotted_path.size();
    std::string token = dotted_path.substr(pos, end - pos);
    std::size_t bracket = token.find('[');
    std::string key = token.substr(0, bracket);
    if (key.empty() && bracket != 0)
      throw ConfigError(root.file() + ": --set " + dotted_path + ": empty key");
    if (!key.empty()) {
      walked += (walked.empty() ? "" : ".") + key;
      if (!node.IsMap() || !node[key].IsDefined())
        throw ConfigError(root.file() + ": " + walked + ": no such key (from --set " + dotted_path +
                          ")");
      node.reset(node[key]);
    }
    while (bracket != std::string::npos) {
      std::size_t close = token.find(']', bracket);
      if (close == std::string::npos)
        throw ConfigError(root.file() + ": --set " + dotted_path + ": missing ']'");
      const std::string index_text = token.substr(bracket + 1, close - bracket - 1);
      std::size_t index = 0;
      try {
        index = std::stoul(index_text);
      } catch (const std::exception&) {
        throw ConfigError(root.file() + ": --set " + dotted_path + ": bad index '" + index_text +
                          "'");
      }
      walked += "[" + index_text + "]";
      if (!node.IsSequence() || index >= node.size())
        throw ConfigError(root.file() + ": " + walked + ": no such element (from --set " +
                          dotted_path + ")");
      node.reset(node[index]);
      bracket = token.find('[', close);
    }
    pos = end + 1;
  }
  if (!node.IsScalar())
    throw ConfigError(root.file() + ": " + dotted_path +
                      ": --set can only override a scalar value, this key holds " + describe(node));
  node = value;
}

namespace {
YAML::Node mergeNodes(const YAML::Node& base, const YAML::Node& overlay) {
  if (!base.IsMap() || !overlay.IsMap()) return YAML::Clone(overlay);
  YAML::Node out = YAML::Clone(base);
  for (const auto& kv : overlay) {
    const std::string key = kv.first.as<std::string>();
    out[key] = out[key].IsDefined() ? mergeNodes(out[key], kv.second) : YAML::Clone(kv.second);
  }
  return out;
}
}  // namespace

YamlNode mergeOver(const YamlNode& base, const YamlNode& overlay) {
  if (overlay.isNull()) return YamlNode(YAML::Clone(base.raw()), base.file(), base.path());
  return YamlNode(mergeNodes(base.raw(), overlay.raw()), base.file(), base.path());
}

void applyOverrides(YamlNode& root, const std::vector<std::string>& assignments) {
  for (const auto& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError("--set " + a + ": expected key.path=value");
    setScalarByPath(root, a.substr(0, eq), a.substr(eq + 1));
  }
}

}  // namespace mcid::config
