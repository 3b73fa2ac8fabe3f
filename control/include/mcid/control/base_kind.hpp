#pragma once

#include "mcid/core/enum_names.hpp"

namespace mcid {

/// Whether the first 6 velocity rows belong to an unactuated floating base (eqs. 25–26) or the
/// robot is fixed to the world (every row actuated).
enum class BaseKind { kFloating, kFixed };
MCID_ENUM_NAMES(BaseKind, {BaseKind::kFloating, "floating"}, {BaseKind::kFixed, "fixed"});

}  // namespace mcid
