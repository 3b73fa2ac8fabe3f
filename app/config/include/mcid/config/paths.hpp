#pragma once
// Where mcid finds its shipped data (robots, configuration) at run time.

#include <string>

namespace mcid::config {

/// Root holding data/ and config/, the first of: $MCID_DATA_DIR; the install tree this library
/// runs from (<prefix>/share/mcid, found from the library's own location, so an installed mcid
/// reads its installed data even while the source tree it was built from still exists); the
/// source tree of a build-tree binary; the configured install prefix's share/mcid.
std::string dataRoot();

/// The shipped default robot: <root>/config/robots/talos.yaml.
std::string defaultRobotConfigPath();

/// The shipped default URDF: <root>/data/robots/talos/talos_wbc.urdf.
std::string defaultUrdfPath();

/// `path` made absolute relative to the directory of `relative_to_file` (unless already absolute).
std::string resolveRelativeTo(const std::string& path, const std::string& relative_to_file);

}  // namespace mcid::config
