#!/usr/bin/env python3
"""One enumerator style and one toString (issue 15.4).

    python3 tests/architecture/check_enums.py [SOURCE_ROOT]

Every `enum class` of the libraries and the loaders (core/ … bullet_sim/, testing/, app/) names
its enumerators kCamelCase. Every one a user can see (declared in a header, outside a class's
private section) also declares a MCID_ENUM_NAMES table (mcid/core/enum_names.hpp) that lists each
enumerator once with a snake_case (or hyphenated) name; no hand-written toString / ...Name()
function remains beside it. Enums private to a .cpp file or a class need no names. Exit 1 with
one line per violation.
"""

import pathlib
import re
import sys

_args = [a for a in sys.argv[1:] if not a.startswith("--")]
ROOT = pathlib.Path(_args[0] if _args else pathlib.Path(__file__).parents[2]).resolve()
DIRS = ["core", "model", "optimization", "planning", "control", "testing", "bullet_sim", "app"]

ENUM = re.compile(r"enum\s+class\s+(\w+)\s*(?::\s*[\w:]+\s*)?\{(.*?)\}", re.S)
TABLE = re.compile(r"MCID_ENUM_NAMES\(\s*([\w:]+)\s*,(.*?)\);", re.S)
ENTRY = re.compile(r"\{\s*([\w:]+)::(\w+)\s*,\s*\"([^\"]*)\"\s*\}")
HAND_WRITTEN = re.compile(r"(?:const char\*|std::string_view|std::string)\s+"
                          r"(?:toString|\w+Name)\s*\(\s*(?:const\s+)?(\w+)\s+\w+\s*\)")


def strip_comments(text):
    text = re.sub(r"//[^\n]*", "", text)
    return re.sub(r"/\*.*?\*/", "", text, flags=re.S)


def check(root):
    errors, enums, tables = [], {}, {}
    for d in DIRS:
        for path in sorted((root / d).rglob("*.?pp")):
            rel = path.relative_to(root).as_posix()
            text = strip_comments(path.read_text(encoding="utf-8"))
            for m in ENUM.finditer(text):
                names = [e.split("=")[0].strip() for e in m.group(2).split(",") if e.strip()]
                access = re.findall(r"\b(public|private|protected)\s*:", text[:m.start()])
                private = bool(access) and access[-1] != "public"
                enums.setdefault((rel, m.group(1)), []).append((rel, names, private))
                for n in names:
                    if not re.fullmatch(r"k[A-Z][A-Za-z0-9]*", n):
                        errors.append(f"{rel}: {m.group(1)}::{n}: enumerators are kCamelCase")
            for m in TABLE.finditer(text):
                if m.group(1) == "Enum":
                    continue  # the macro's own definition
                entries = ENTRY.findall(m.group(2))
                key = (rel, m.group(1).split("::")[-1])
                if key in tables:
                    errors.append(f"{rel}: two MCID_ENUM_NAMES tables for {m.group(1)}")
                tables[key] = (rel, entries)
            for m in HAND_WRITTEN.finditer(text):
                if any(name == m.group(1) for _, name in list(enums) + list(tables)):
                    errors.append(f"{rel}: a hand-written name function for {m.group(1)}: "
                                  "use its MCID_ENUM_NAMES table and mcid::toString")
    for (rel, enum), decls in sorted(enums.items()):
        names, private = decls[0][1], decls[0][2]
        if (not rel.endswith(".hpp") or private) and (rel, enum) not in tables:
            continue  # private to a source file or a class: never printed
        if (rel, enum) not in tables:
            errors.append(f"{rel}: enum {enum} has no MCID_ENUM_NAMES table in its header")
            continue
        table_rel, entries = tables[(rel, enum)]
        listed = [e[1] for e in entries]
        if sorted(listed) != sorted(names):
            errors.append(f"{table_rel}: MCID_ENUM_NAMES({enum}) lists {listed}, the enum has "
                          f"{names}")
        for _, value, name in entries:
            if not re.fullmatch(r"[a-z0-9]+(?:[_-][a-z0-9]+)*", name):
                errors.append(f"{table_rel}: {enum}::{value} is named '{name}': names are "
                              "snake_case")
        if len(set(e[2] for e in entries)) != len(entries):
            errors.append(f"{table_rel}: MCID_ENUM_NAMES({enum}) repeats a name")
    return errors, len(enums)


def self_test():
    """Plants each kind of violation in a scratch tree: each must be reported."""
    import tempfile
    planted = {
        "snake_case enumerator": ("model/include/a.hpp",
                                  'enum class A { kGood, bad_one };\n'
                                  'MCID_ENUM_NAMES(A, {A::kGood, "good"}, {A::bad_one, "bad"});\n'),
        "no table": ("control/include/b.hpp", "enum class B { kOne, kTwo };\n"),
        "table misses an enumerator": ("planning/include/c.hpp",
                                       'enum class C { kOne, kTwo };\n'
                                       'MCID_ENUM_NAMES(C, {C::kOne, "one"});\n'),
        "two tables": ("model/include/g.hpp",
                       'enum class G { kOne };\nMCID_ENUM_NAMES(G, {G::kOne, "one"});\n'
                       'MCID_ENUM_NAMES(G, {G::kOne, "one"});\n'),
        "CamelCase name": ("core/include/d.hpp",
                           'enum class D { kOne };\nMCID_ENUM_NAMES(D, {D::kOne, "One"});\n'),
        "hand-written toString": ("optimization/src/e.cpp",
                                  'const char* toString(QpStatus status) { return ""; }\n'),
    }
    failures = []
    for what, (rel, text) in planted.items():
        with tempfile.TemporaryDirectory() as tmp:
            root = pathlib.Path(tmp)
            (root / "optimization/include").mkdir(parents=True)
            (root / "optimization/include/q.hpp").write_text(
                'enum class QpStatus { kSolved };\n'
                'MCID_ENUM_NAMES(QpStatus, {QpStatus::kSolved, "solved"});\n')
            path = root / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text)
            errors, _ = check(root)
            if not errors:
                failures.append(what)
    with tempfile.TemporaryDirectory() as tmp:  # and a clean tree passes
        root = pathlib.Path(tmp)
        (root / "model/src").mkdir(parents=True)
        (root / "model/src/f.cpp").write_text("enum class Local { kA, kB };\n")
        if check(root)[0]:
            failures.append("a clean tree (a .cpp-local enum needs no table) was rejected")
    for f in failures:
        print(f"self-test: not caught: {f}")
    print("enums self-test: " + ("FAILED" if failures else "every planted violation caught"))
    return 1 if failures else 0


def main():
    if "--self-test" in sys.argv:
        return self_test()
    errors, count = check(ROOT)
    for e in errors:
        print(e)
    if errors:
        print(f"enums: {len(errors)} violation(s)", file=sys.stderr)
        return 1
    print(f"enums: {count} enums, every one kCamelCase with a name table")
    return 0


if __name__ == "__main__":
    sys.exit(main())
