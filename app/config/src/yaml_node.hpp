#pragma once
// The one YAML reader of mcid (internal to mcid::config). Wraps a yaml-cpp node with the file name
// and the key path that leads to it, so that every error names "<file>: <key.path>: <problem>".

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "mcid/core/enum_names.hpp"

namespace mcid::config {

class YamlNode {
 public:
  /// Parses a file; throws ConfigError naming the file (and line) when unreadable or malformed.
  static YamlNode loadFile(const std::string& file);
  static YamlNode fromString(const std::string& text, const std::string& file_label);

  YamlNode(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

  const std::string& file() const { return file_; }
  /// Dotted key path from the document root, e.g. "contacts[2].position"; "" for the root.
  const std::string& path() const { return path_; }
  const YAML::Node& raw() const { return node_; }
  YAML::Node& raw() { return node_; }

  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }
  bool isNull() const { return !node_.IsDefined() || node_.IsNull(); }

  bool has(const std::string& key) const;
  /// Required key of a map.
  YamlNode operator[](const std::string& key) const;
  /// Element of a sequence.
  YamlNode at(std::size_t i) const;
  std::size_t size() const;
  std::vector<std::string> keys() const;

  /// Scalar conversions; the error names the expected type and the text found.
  double asDouble() const;
  int asInt() const;
  bool asBool() const;
  std::string asString() const;
  /// A sequence of numbers; `expected_size` < 0 accepts any length.
  Eigen::VectorXd asVector(int expected_size = -1) const;

  double getDouble(const std::string& key, double fallback) const;
  int getInt(const std::string& key, int fallback) const;
  bool getBool(const std::string& key, bool fallback) const;
  std::string getString(const std::string& key, const std::string& fallback) const;

  /// A scalar naming an enumerator of E (its MCID_ENUM_NAMES); the error lists the names.
  template <NamedEnum E>
  E asEnum() const {
    const std::string name = asString();
    if (const auto value = enumFromString<E>(name)) return *value;
    fail("expected one of " + enumNameList<E>() + ", got '" + name + "'");
  }
  template <NamedEnum E>
  E getEnum(const std::string& key, E fallback) const {
    return has(key) ? (*this)[key].asEnum<E>() : fallback;
  }

  /// Rejects any key not in `allowed` (typos must not be silently ignored).
  void allowOnly(std::initializer_list<std::string_view> allowed) const;
  /// Throws ConfigError "<file>: <path>: <what>".
  [[noreturn]] void fail(const std::string& what) const;

 private:
  std::string childPath(const std::string& key) const;
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

/// Overrides one scalar of a document by its dotted path ("a.b.c" or "a.list[1].b"), as given on
/// the command line with `--set a.b.c=value`. The key must already exist and hold a scalar.
void setScalarByPath(YamlNode& root, const std::string& dotted_path, const std::string& value);

/// `overlay` merged over `base` (a deep copy of base): maps merge key by key, anything else in the
/// overlay replaces. The result keeps base's file name for messages.
YamlNode mergeOver(const YamlNode& base, const YamlNode& overlay);

/// Applies "key=value" assignments in order; throws ConfigError naming a malformed assignment.
void applyOverrides(YamlNode& root, const std::vector<std::string>& assignments);

}  // namespace mcid::config
