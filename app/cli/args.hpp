#pragma once
// Minimal command-line parsing shared by the subcommands: positionals, `--flag`, `--key value`
// (or `--key=value`), repeatable options. Unknown options are errors, never ignored.

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mcid::cli {

/// Bad command-line usage; main() prints it with the subcommand's usage and exits with 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct OptionSpec {
  std::string name;  ///< without the leading "--"
  bool takes_value = false;
  bool repeatable = false;
};

class Args {
 public:
  /// Parses argv[first..argc). Throws UsageError on an unknown option or a missing value.
  Args(int argc, char** argv, int first, const std::vector<OptionSpec>& specs);

  const std::vector<std::string>& positionals() const { return positionals_; }
  /// The single positional argument `what`; throws UsageError if absent or extra ones exist.
  const std::string& onlyPositional(const std::string& what) const;

  bool flag(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;
  std::vector<std::string> values(const std::string& name) const;

  /// Parses a value as a double / integer; the error names the option.
  std::optional<double> number(const std::string& name) const;
  std::optional<long> integer(const std::string& name) const;

 private:
  std::vector<std::string> positionals_;
  std::map<std::string, std::vector<std::string>> options_;
};

/// Splits "a,b,c" into {"a","b","c"}.
std::vector<std::string> splitComma(const std::string& text);
/// Parses "1.0,2,3" into numbers; throws UsageError naming `what` on a non-number.
std::vector<double> parseNumberList(const std::string& text, const std::string& what);

}  // namespace mcid::cli
