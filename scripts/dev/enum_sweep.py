#!/usr/bin/env python3
"""One-off migration (issue 15.4): every enumerator of mcid in kCamelCase.

    python3 scripts/dev/enum_sweep.py [ROOT]

Rewrites qualified uses `Enum::old_name` → `Enum::kNewName`, and the retired name functions
(safetyReasonName, ...) → toString, in every tracked C++ file. Idempotent:
run it again after merging a branch that still uses the old names. The enum declarations and
their MCID_ENUM_NAMES tables are edited by hand, not here.
"""

import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()

# Enum (as written before `::` at use sites, possibly nested) -> old enumerators.
RENAMES = {
    "LpSense": ["minimize", "maximize"],
    "LpStatus": ["optimal", "infeasible", "unbounded", "iteration_limit", "numerical_error",
                 "not_set_up"],
    "QpStatus": ["solved", "infeasible", "max_iterations", "time_limit", "numerical_error",
                 "invalid_input"],
    "QpBackend": ["none", "active_set", "ipopt"],
    "WarmStart": ["none", "from_previous"],
    "JointType": ["Fixed", "Free", "Revolute", "Prismatic"],
    "CollisionShape::Kind": ["Box", "Cylinder", "Sphere", "Mesh"],
    "ClockEvent": ["none", "early_touchdown", "hold_for_touchdown", "touchdown", "hold_timeout"],
    "RegionStatus": ["ok", "degenerate", "empty", "unbounded", "lp_limit", "lp_failure"],
    "JointHoldParams::Target": ["Start", "Default"],
    "WorldKind": ["Flat", "Scaffold", "Uneven", "Guardrail"],
    "LogFormat": ["Hdf5", "Csv"],
    "LpBackend": ["glpk", "dense_simplex"],
    "TaskForm": ["summed", "factored"],
    "ControllerQpTasks": ["table2", "random_sparse"],
    "EdgeOrder": ["automatic", "angular_sweep", "largest_uncertainty"],
    "VarState": ["basic", "at_lower", "at_upper", "free_at_zero"],
    "Step": ["pivoted", "flipped", "unbounded"],
}


# Hand-written name functions replaced by the tables' mcid::toString.
FUNCTION_RENAMES = ["safetyReasonName", "measurementFaultName", "jointTypeName"]


def k_name(old):
    parts = old.split("_")
    return "k" + "".join(p[:1].upper() + p[1:] for p in parts)


def files():
    out = subprocess.run(["git", "-C", str(ROOT), "ls-files", "*.cpp", "*.hpp"],
                         capture_output=True, text=True, check=True).stdout.split()
    return [ROOT / f for f in sorted(set(out))]


def main():
    changed = 0
    for path in files():
        text = path.read_text(encoding="utf-8")
        new = text
        for enum, olds in RENAMES.items():
            last = enum.split("::")[-1]
            # `Kind::Box` inside CollisionShape, `CollisionShape::Kind::Box` outside; `Target::Start`.
            qualifier = re.escape(last) if "::" in enum else re.escape(enum)
            for old in olds:
                pattern = re.compile(rf"(?<![A-Za-z0-9_]){qualifier}::{re.escape(old)}(?![A-Za-z0-9_])")
                new = pattern.sub(f"{last}::{k_name(old)}", new)
        for fn in FUNCTION_RENAMES:
            new = re.sub(rf"(?<![A-Za-z0-9_]){fn}\(", "toString(", new)
        if new != text:
            path.write_text(new, encoding="utf-8")
            changed += 1
    print(f"enum sweep: {changed} files rewritten")


if __name__ == "__main__":
    main()
