#!/usr/bin/env python3
"""Checks every #include of mcid's libraries against the allowed dependency graph.

    python3 tests/architecture/check_layering.py [SOURCE_ROOT] [--self-test]

Exit 0 when every include is allowed; otherwise one line per violation ("file:line: includes X:
why not") and exit 1. --self-test plants violations in a copy of the tree and checks that each is
reported. Run by CTest (tests `layering`, `layering_self_test`) and by the build (target
mcid_layering).

The graph (STYLE.md section 4, issue 15.3): core -> {model, optimization} -> planning -> control
-> bullet_sim -> app. The solver library does not see the rigid-body model. control may include
planning's reference types (what a plan *is*), never its optimisers (how a plan is *made*). The
test rig (testing/) is used by tests, benchmarks and the CLI, never by a library. The YAML
loaders (app/config/) are split per module; each may include only what its module may.
Public headers include only the standard library, Eigen and mcid.
"""

import pathlib
import re
import sys

_args = [a for a in sys.argv[1:] if not a.startswith("--")]
ROOT = pathlib.Path(_args[0] if _args else pathlib.Path(__file__).parents[2]).resolve()

# Module -> the modules it may include (besides itself). Transitive closure is NOT implied:
# every allowed edge is listed.
ALLOWED = {
    "core": set(),
    "model": {"core"},
    "optimization": {"core"},
    "planning": {"core", "model", "optimization"},
    "control": {"core", "model", "optimization", "planning"},
    "testing": {"core", "model", "optimization", "planning", "control"},
    "bullet_sim": {"core", "model", "optimization", "planning", "control"},
}

# planning's public headers, each classified. control may include the reference types only. A new
# planning header must be added to one of the two lists (the check fails until it is).
PLANNING_REFERENCE_TYPES = {
    "contact_surface.hpp",  # a contact surface: frame, polygon, friction
    "contact_plan.hpp",  # phases, contacts, ratios (eqs 6-11)
    "smooth_step.hpp",  # the ramp profile the plan's ratios use
    "centroidal_reference.hpp",  # sampled CoM/ZMP/DCM reference (the optimiser's output type)
    "plan_clock.hpp",  # plan time vs wall time (late/early touchdown)
    "centroidal_replanner.hpp",  # the per-tick CoM/DCM reference under the plan clock (10.5)
    "swing_trajectory.hpp",  # swing-foot reference sampled by the controller
    "polygon.hpp",  # 2-D polygon geometry
    "support_region.hpp",  # the per-tick support hull bounding the re-plan's ZMP (10.5)
}
PLANNING_OPTIMISERS = {
    "com_trajectory_optimizer.hpp",  # NLopt CoM trajectory (offline)
    "com_trajectory_problem.hpp",  # the constrained CoM problem the optimiser solves (offline)
    "plan_feasibility.hpp",  # per-phase torque-limited CFR of a plan (offline analysis)
    "feasible_region.hpp",  # CoM feasible regions by LPs (offline)
    "joint_torque_limits.hpp",  # torque-limit rows of the feasible-region LPs
    "stance_posture.hpp",  # stance inverse kinematics (offline)
    "hold_plan.hpp",  # builds plans from a robot's posture (offline set-up)
}

# app/config: loader library -> modules and loader libraries it may include. The library of each
# source comes from app/config/CMakeLists.txt (mcid_add_config_module ... SOURCES ...).
CONFIG_ALLOWED = {
    "model_config": {"core", "model"},
    "planning_config": {"core", "model", "optimization", "planning", "model_config"},
    "control_config": {"core", "model", "optimization", "planning", "control", "model_config"},
    "bullet_sim_config": {
        "core", "model", "optimization", "planning", "control", "bullet_sim",
        "model_config", "planning_config", "control_config",
    },
}

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)
STD_HEADER = re.compile(r"^[a-z_]+$")
SOURCE_SUFFIXES = {".hpp", ".cpp", ".h", ".cc"}


def includes(path):
    text = path.read_text(encoding="utf-8", errors="replace")
    for m in INCLUDE.finditer(text):
        yield text.count("\n", 0, m.start()) + 1, m.group(1), m.group(2)


def rel(path):
    return path.relative_to(ROOT).as_posix()


def check_modules(errors):
    for module, allowed in ALLOWED.items():
        base = ROOT / module
        if not base.is_dir():
            errors.append(f"{module}/: module directory missing")
            continue
        for path in sorted(p for p in base.rglob("*") if p.suffix in SOURCE_SUFFIXES):
            public = "include" in path.relative_to(base).parts
            for line, kind, target in includes(path):
                where = f"{rel(path)}:{line}: includes {target}"
                parts = target.split("/")
                if kind == "<":
                    if public and not (STD_HEADER.match(target) or target.startswith("Eigen/")):
                        errors.append(f"{where}: public headers include only the standard "
                                      "library, Eigen and mcid")
                    continue
                if len(parts) < 3 or parts[0] != "mcid":
                    if public:
                        errors.append(f"{where}: public headers include mcid headers by "
                                      '"mcid/<module>/<file>"')
                    continue  # a private header of this module, by relative path
                used = parts[1]
                if used == module:
                    continue
                if used == "config":
                    errors.append(f"{where}: libraries never read YAML; app/config loads "
                                  "the configuration and hands them structs")
                elif used not in allowed:
                    errors.append(f"{where}: {module} may include "
                                  f"{', '.join(sorted(allowed)) or 'nothing of mcid'} "
                                  f"(the graph: core -> model, optimization -> planning -> "
                                  f"control -> bullet_sim)")
                elif module == "control" and used == "planning":
                    header = "/".join(parts[2:])
                    if header in PLANNING_OPTIMISERS:
                        errors.append(f"{where}: control may include planning's reference "
                                      "types, never its optimisers (plan offline, hand the "
                                      "controller a ContactPlan / CentroidalReference)")
                    elif header not in PLANNING_REFERENCE_TYPES:
                        errors.append(f"{where}: planning header not classified as reference "
                                      "type or optimiser in check_layering.py")


def check_planning_classified(errors):
    base = ROOT / "planning" / "include" / "mcid" / "planning"
    for path in sorted(base.glob("*.hpp")):
        if path.name not in PLANNING_REFERENCE_TYPES | PLANNING_OPTIMISERS:
            errors.append(f"{rel(path)}: classify it in tests/architecture/check_layering.py "
                          "(PLANNING_REFERENCE_TYPES or PLANNING_OPTIMISERS)")
    # A reference type must not drag an optimiser in with it.
    for name in sorted(PLANNING_REFERENCE_TYPES):
        path = base / name
        if not path.exists():
            errors.append(f"planning/include/mcid/planning/{name}: listed in check_layering.py "
                          "but missing")
            continue
        for line, kind, target in includes(path):
            if kind == '"' and target.startswith("mcid/planning/"):
                if target.split("/", 2)[2] not in PLANNING_REFERENCE_TYPES:
                    errors.append(f"{rel(path)}:{line}: includes {target}: a reference type "
                                  "includes reference types only")
            elif kind == '"' and target.startswith("mcid/optimization/"):
                errors.append(f"{rel(path)}:{line}: includes {target}: a reference type does "
                              "not depend on the solvers")


def config_libraries():
    """app/config source stem -> loader library, from app/config/CMakeLists.txt."""
    text = (ROOT / "app" / "config" / "CMakeLists.txt").read_text()
    owner = {}
    for m in re.finditer(r"mcid_add_config_module\(\s*(\w+)(.*?)\)", text, re.S):
        library, body = m.group(1), m.group(2)
        sources = re.search(r"SOURCES(.*?)(PUBLIC_DEPS|$)", body, re.S)
        for src in (sources.group(1).split() if sources else []):
            owner[pathlib.Path(src).stem] = library
    return owner


def check_config(errors):
    base = ROOT / "app" / "config"
    owner = config_libraries()
    for library in CONFIG_ALLOWED:
        if library not in owner.values():
            errors.append(f"app/config/CMakeLists.txt: no mcid_add_config_module({library} ...)")
    src = base / "src"
    for path in sorted(src.glob("*.cpp")):
        library = owner.get(path.stem)
        if library is None:
            errors.append(f"{rel(path)}: not in any mcid_add_config_module of "
                          "app/config/CMakeLists.txt")
            continue
        allowed = CONFIG_ALLOWED[library]
        # This source and the private headers it reaches.
        seen, todo = set(), [path]
        while todo:
            current = todo.pop()
            if current in seen:
                continue
            seen.add(current)
            for line, kind, target in includes(current):
                if kind != '"':
                    continue
                where = f"{rel(current)}:{line}: includes {target} (in {library} via {path.name})"
                parts = target.split("/")
                if parts[0] != "mcid":
                    local = src / target
                    if local.exists():
                        todo.append(local)
                    continue
                used = parts[1]
                if used == "config":
                    header_owner = owner.get(pathlib.Path(target).stem)
                    if header_owner is None:
                        errors.append(f"{where}: no loader library owns this header")
                    elif header_owner != library and header_owner not in allowed:
                        errors.append(f"{where}: {library} may not use {header_owner}")
                    header = base / "include" / target
                    if header.exists():
                        todo.append(header)
                elif used not in allowed:
                    errors.append(f"{where}: {library} may include "
                                  f"{', '.join(sorted(allowed))}")
                elif library == "control_config" and used == "planning":
                    if parts[2] in PLANNING_OPTIMISERS:
                        errors.append(f"{where}: control's loader may not use planning's "
                                      "optimisers")


def check(root):
    global ROOT
    ROOT = root
    errors = []
    check_modules(errors)
    check_planning_classified(errors)
    check_config(errors)
    return errors


def self_test():
    """The check must fail on violations: plant three in a copy of the tree and expect each."""
    import shutil
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        copy = pathlib.Path(tmp)
        for path in ROOT.rglob("*"):
            relative = path.relative_to(ROOT)
            if relative.parts and relative.parts[0] in ALLOWED or relative.parts[:2] == (
                    "app", "config"):
                if path.is_file() and (path.suffix in SOURCE_SUFFIXES
                                       or path.name == "CMakeLists.txt"):
                    (copy / relative).parent.mkdir(parents=True, exist_ok=True)
                    shutil.copy(path, copy / relative)
        planted = {
            "control/src/qp_formulation.cpp":
                ('#include "mcid/planning/com_trajectory_optimizer.hpp"', "never its optimisers"),
            "optimization/src/qp_problem.cpp":
                ('#include "mcid/model/model.hpp"', "optimization may include core"),
            "app/config/src/controller_params_loader.cpp":
                ('#include "mcid/bullet_sim/plant_config.hpp"', "control_config may include"),
        }
        for file, (line, _) in planted.items():
            target = copy / file
            target.write_text(line + "\n" + target.read_text())
        errors = check(copy)
        missed = [f for f, (_, why) in planted.items()
                  if not any(e.startswith(f + ":1:") and why in e for e in errors)]
        for f in missed:
            print(f"self-test: the planted violation in {f} was not reported")
        print(f"self-test: {len(planted) - len(missed)} of {len(planted)} planted violations "
              "reported")
        return 1 if missed else 0


def main():
    if "--self-test" in sys.argv:
        return self_test()
    errors = check(ROOT)
    for e in errors:
        print(e)
    if errors:
        print(f"layering: {len(errors)} violation(s) of the module graph", file=sys.stderr)
        return 1
    print("layering: every include follows the module graph")
    return 0


if __name__ == "__main__":
    sys.exit(main())
