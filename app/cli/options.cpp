#include "options.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include <CLI/CLI.hpp>

namespace mcid::cli {

namespace {

std::optional<double> toNumber(const std::string& text) {
  char* end = nullptr;
  const double d = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(d)) return std::nullopt;
  return d;
}

std::optional<long> toInteger(const std::string& text) {
  long n = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return n;
}

/// A CLI11 check whose message CLI11 prefixes with the option name: "--x: expected …, got 'v'".
CLI::Validator expecting(const std::string& what, bool (*ok)(const std::string&)) {
  return CLI::Validator(
      [what, ok](std::string& text) {
        return ok(text) ? std::string() : "expected " + what + ", got '" + text + "'";
      },
      what);
}

}  // namespace

CLI::Option* addText(CLI::App& app, const std::string& name, std::optional<std::string>& target) {
  return app.add_option_function<std::string>("--" + name,
                                              [&target](const std::string& v) { target = v; });
}

CLI::Option* addNumber(CLI::App& app, const std::string& name, std::optional<double>& target) {
  return app
      .add_option_function<std::string>("--" + name,
                                        [&target](const std::string& v) { target = toNumber(v); })
      ->check(expecting("a number", [](const std::string& v) { return toNumber(v).has_value(); }));
}

CLI::Option* addInteger(CLI::App& app, const std::string& name, std::optional<long>& target) {
  return app
      .add_option_function<std::string>("--" + name,
                                        [&target](const std::string& v) { target = toInteger(v); })
      ->check(
          expecting("an integer", [](const std::string& v) { return toInteger(v).has_value(); }));
}

CLI::Option* addRepeated(CLI::App& app, const std::string& name, std::vector<std::string>& target) {
  return app.add_option("--" + name, target)->take_all()->allow_extra_args(false);
}

CLI::Option* addFlag(CLI::App& app, const std::string& name, bool& target) {
  return app.add_flag("--" + name, target)
      ->disable_flag_override()
      ->multi_option_policy(CLI::MultiOptionPolicy::Throw);
}

CLI::Option* addPositionals(CLI::App& app, std::vector<std::string>& target) {
  return app.add_option("arguments", target)->expected(0, -1);
}

const std::string& onlyPositional(const std::vector<std::string>& positionals,
                                  const std::string& what) {
  if (positionals.empty()) throw UsageError("missing " + what);
  if (positionals.size() > 1) throw UsageError("unexpected argument '" + positionals[1] + "'");
  return positionals[0];
}

std::string formatNumber(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  return std::string(text, result.ptr);
}

std::vector<std::string> splitComma(const std::string& text) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    auto end = text.find(',', pos);
    if (end == std::string::npos) end = text.size();
    out.push_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  return out;
}

std::vector<double> parseNumberList(const std::string& text, const std::string& what) {
  std::vector<double> out;
  for (const auto& item : splitComma(text)) {
    const auto d = toNumber(item);
    if (!d) throw UsageError(what + ": expected a number, got '" + item + "'");
    out.push_back(*d);
  }
  return out;
}

}  // namespace mcid::cli
