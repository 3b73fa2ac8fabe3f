#!/usr/bin/env python3
"""The libraries name no robot (issue 16.3).

    python3 tests/architecture/check_robot_names.py [SOURCE_ROOT] [--self-test]

Nothing under core/, model/, optimization/, planning/, control/ or bullet_sim/ (code or
comments) may name a shipped robot or one of its links, joints or frames: robot-specific names
and numbers live in config/robots/<robot>.yaml, the presets and the scenarios. The forbidden names are derived from
what ships: for every config/robots/*.yaml, the robot's name, the URDF's robot name, and every
link and joint name of the URDF it points to (so a second robot is covered the day it ships).
Exit 1 with one line per occurrence ("file:line: names 'x' (robot r)"). --self-test plants names
in a copy of a library file and checks that they are reported.
"""

import pathlib
import re
import sys
import xml.etree.ElementTree as ET

_args = [a for a in sys.argv[1:] if not a.startswith("--")]
ROOT = pathlib.Path(_args[0] if _args else pathlib.Path(__file__).parents[2]).resolve()

LIBRARIES = ["core", "model", "optimization", "planning", "control", "bullet_sim"]
SOURCE_SUFFIXES = {".hpp", ".cpp", ".h", ".cc"}

# URDF names that are not specific to a robot: every floating-base URDF may have them, and the
# libraries may legitimately speak of them. Single lower-case words ("waist", "head") are English
# before they are link names, and are not matched either.
GENERIC = {"base_link", "world", "root", "base", "root_joint"}
PLAIN_WORD = re.compile(r"^[a-z]+$")


def robot_names():
    """name -> robot it belongs to; plus the case-insensitive robot names."""
    links_joints, robots = {}, {}
    for config in sorted((ROOT / "config" / "robots").glob("*.yaml")):
        text = config.read_text(encoding="utf-8")
        robot = config.stem
        name = re.search(r"^name:\s*['\"]?([^'\"\s#]+)", text, re.M)
        for n in {robot, name.group(1) if name else robot}:
            robots[n.lower()] = robot
        urdf = re.search(r"^urdf:\s*['\"]?([^'\"\s#]+)", text, re.M)
        if not urdf:
            raise SystemExit(f"{config}: no urdf key")
        urdf_path = (config.parent / urdf.group(1)).resolve()
        tree = ET.parse(urdf_path).getroot()
        robots[tree.get("name", robot).lower()] = robot
        for element in tree.iter():
            if element.tag in ("link", "joint") and element.get("name"):
                links_joints.setdefault(element.get("name"), robot)
    for name in list(links_joints):
        if name in GENERIC or PLAIN_WORD.match(name):
            del links_joints[name]
    return links_joints, robots


def spelling_variants(name):
    """talos -> TALOS, Talos; jvrc1 -> JVRC-1, jvrc-1, JVRC1 (matched case-insensitively)."""
    variants = {name}
    m = re.match(r"^([a-z]+)(\d+)$", name)
    if m:
        variants.add(f"{m.group(1)}-{m.group(2)}")
    return variants


def scan(root, links_joints, robots):
    token = r"(?<![A-Za-z0-9_]){}(?![A-Za-z0-9_])"
    patterns = []
    for name, robot in robots.items():
        for v in spelling_variants(name):
            patterns.append((re.compile(token.format(re.escape(v)), re.I), v, robot))
    # Links and joints: one alternation, exact case (URDF names are case-sensitive).
    if links_joints:
        names = sorted(links_joints, key=len, reverse=True)
        alternation = re.compile(token.format("(" + "|".join(map(re.escape, names)) + ")"))
    errors = []
    for library in LIBRARIES:
        for path in sorted(p for p in (root / library).rglob("*") if p.suffix in SOURCE_SUFFIXES):
            for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                where = f"{path.relative_to(root).as_posix()}:{number}"
                for pattern, variant, robot in patterns:
                    if pattern.search(line):
                        errors.append(f"{where}: names the robot '{variant}' ({robot})")
                if links_joints:
                    for m in alternation.finditer(line):
                        errors.append(f"{where}: names '{m.group(1)}', a link or joint of "
                                      f"{links_joints[m.group(1)]}")
    return errors


def self_test(links_joints, robots):
    import shutil
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        copy = pathlib.Path(tmp)
        for library in LIBRARIES:
            shutil.copytree(ROOT / library, copy / library)
        some_link = sorted(links_joints)[0]
        some_robot = sorted(robots)[0]
        target = copy / "control" / "src" / "planted.cpp"
        target.write_text(f'// tuned on {some_robot.upper()}\nconst char* f = "{some_link}";\n')
        errors = scan(copy, links_joints, robots)
        expected = [f"control/src/planted.cpp:1: names the robot",
                    f"control/src/planted.cpp:2: names '{some_link}'"]
        missed = [e for e in expected if not any(x.startswith(e) for x in errors)]
        for e in missed:
            print(f"self-test: not reported: {e}")
        print(f"self-test: {len(expected) - len(missed)} of {len(expected)} planted names "
              f"reported ({len(links_joints)} link/joint names, robots {sorted(robots)})")
        return 1 if missed else 0


def main():
    links_joints, robots = robot_names()
    if "--self-test" in sys.argv:
        return self_test(links_joints, robots)
    errors = scan(ROOT, links_joints, robots)
    for e in errors:
        print(e)
    if errors:
        print(f"robot names: {len(errors)} occurrence(s) in the libraries", file=sys.stderr)
        return 1
    print(f"robot names: none of {len(links_joints)} link/joint names nor the robots "
          f"{sorted(set(robots.values()))} appear in {', '.join(LIBRARIES)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
