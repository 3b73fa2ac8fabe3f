#!/usr/bin/env python3
"""The README's "Using mcid from CMake" snippets are examples/04's code, verbatim: the ```cmake
block is the marked part of examples/CMakeLists.txt, the ```cpp block the marked part of
examples/04_stand_in_bullet.cpp (indentation aside). Exits 1 naming the first line that differs.
    check_readme_snippets.py SOURCE_DIR"""
import re
import sys
import textwrap

root = sys.argv[1]
readme = open(f"{root}/README.md", encoding="utf-8").read()
section = readme.split("## Using mcid from CMake", 1)[1].split("\n## ", 1)[0]
blocks = dict(re.findall(r"```(cmake|cpp)\n(.*?)```", section, re.S))
failures = 0
for lang, path in (("cmake", "examples/CMakeLists.txt"), ("cpp", "examples/04_stand_in_bullet.cpp")):
    text = open(f"{root}/{path}", encoding="utf-8").read()
    comment = "#" if lang == "cmake" else "//"
    m = re.search(rf"{comment} --- README snippet ---\n(.*?)\n\s*{comment} --- end of the README snippet ---",
                  text, re.S)
    if lang not in blocks or not m:
        print(f"FAIL: no ```{lang} block in the README's section, or no snippet markers in {path}")
        failures += 1
        continue
    want = textwrap.dedent(blocks[lang]).strip().splitlines()
    have = textwrap.dedent(m.group(1)).strip().splitlines()
    for k in range(max(len(want), len(have))):
        a = want[k] if k < len(want) else "<end>"
        b = have[k] if k < len(have) else "<end>"
        if a.rstrip() != b.rstrip():
            print(f"FAIL: {path} differs from the README's ```{lang} snippet at line {k + 1}:\n"
                  f"  README:  {a}\n  example: {b}")
            failures += 1
            break
    else:
        print(f"ok: {path} holds the README's ```{lang} snippet ({len(want)} lines)")
sys.exit(1 if failures else 0)
