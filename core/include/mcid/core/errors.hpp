#pragma once
// mcid's error channel for bad input: typed exceptions thrown at API boundaries (setup, parsing,
// configuration). Every message names the culprit: "<file or object>: <element or index>: <what>,
// expected X, got Y". Numerical outcomes of per-tick algorithms are statuses, never exceptions.

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mcid {

/// Base of every exception mcid throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Malformed or unsupported robot description (URDF), unknown frame/joint/link name.
class ModelError : public Error {
 public:
  using Error::Error;
};

/// Wrong vector/matrix size, NaN where a finite number is required, non-unit quaternion, ...
class InputError : public Error {
 public:
  using Error::Error;
};

/// Malformed configuration file (YAML/JSON): unknown key, wrong type, missing key, bad value.
class ConfigError : public Error {
 public:
  using Error::Error;
};

/// The candidate closest to `name` by edit distance, or "" when none is plausibly a typo of it
/// (for "unknown X 'name' (did you mean 'Y'?)" messages).
std::string closestName(const std::string& name, const std::vector<std::string>& candidates);

namespace detail {
template <class... Parts>
std::string concat(Parts&&... parts) {
  std::ostringstream os;
  (os << ... << std::forward<Parts>(parts));
  return os.str();
}
}  // namespace detail

}  // namespace mcid

/// Throws `ExceptionType` with the streamed message parts unless `cond` holds (user input checks).
#define MCID_THROW_UNLESS(cond, ExceptionType, ...)                        \
  do {                                                                     \
    if (!(cond)) throw ExceptionType(::mcid::detail::concat(__VA_ARGS__)); \
  } while (false)

/// Size check at an API boundary: "<what>: expected size N, got M".
#define MCID_CHECK_SIZE(what, actual, expected)                                                   \
  MCID_THROW_UNLESS(static_cast<long>(actual) == static_cast<long>(expected), ::mcid::InputError, \
                    what, ": expected size ", static_cast<long>(expected), ", got ",              \
                    static_cast<long>(actual))
