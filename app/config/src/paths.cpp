#include "mcid/config/paths.hpp"

#include <cstdlib>
#include <filesystem>

#include <dlfcn.h>

namespace mcid::config {

namespace fs = std::filesystem;

namespace {

bool holdsData(const fs::path& root) {
  std::error_code ec;
  return fs::is_directory(root / "config", ec) && fs::is_directory(root / "data", ec);
}

/// An object inside this library, to ask the dynamic loader which file the library is.
const char g_anchor = 0;

/// <prefix>/share/mcid when this library runs from an install tree (<prefix>/<libdir>/libmcid_…);
/// empty otherwise. Relocatable: the prefix is wherever the library is now, not where it was
/// configured.
fs::path installTreeRoot() {
  Dl_info info{};
  if (dladdr(&g_anchor, &info) == 0 || info.dli_fname == nullptr) return {};
  std::error_code ec;
  const fs::path library = fs::canonical(fs::path(info.dli_fname), ec);
  if (ec) return {};
  const fs::path root = (library.parent_path() / MCID_LIBDIR_TO_DATA_ROOT).lexically_normal();
  return holdsData(root) ? root : fs::path();
}

}  // namespace

std::string dataRoot() {
  if (const char* env = std::getenv("MCID_DATA_DIR"); env != nullptr && *env != '\0') return env;
  if (const fs::path installed = installTreeRoot(); !installed.empty()) return installed.string();
  if (holdsData(MCID_SOURCE_ROOT)) return MCID_SOURCE_ROOT;
  return MCID_INSTALL_DATA_ROOT;
}

std::string defaultRobotConfigPath() {
  return (fs::path(dataRoot()) / "config" / "robots" / "talos.yaml").string();
}

std::string defaultUrdfPath() {
  return (fs::path(dataRoot()) / "data" / "robots" / "talos" / "talos_wbc.urdf").string();
}

std::string resolveRelativeTo(const std::string& path, const std::string& relative_to_file) {
  const fs::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (fs::absolute(fs::path(relative_to_file)).parent_path() / p).lexically_normal().string();
}

}  // namespace mcid::config
