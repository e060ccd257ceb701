#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Fail if a Catch2 TEST_CASE name under tests/ contains ';'.

catch_discover_tests registers every test case with ctest by name, and ctest splits a name at ';' (a CMake list
separator) into two names that match no test case, so both "tests" fail. Run from anywhere:
    python3 tools/check_test_names.py
"""
import pathlib
import re
import sys

root = pathlib.Path(__file__).resolve().parent.parent
# the name: the first argument, one or more adjacent string literals (they concatenate)
literal = r'"((?:[^"\\]|\\.)*)"'
pattern = re.compile(r'TEST_CASE\s*\(\s*((?:' + literal + r'\s*)+)', re.S)
literal_re = re.compile(literal)
bad = []
for path in sorted((root / "tests").rglob("*.cpp")):
    if "node_modules" in path.parts:
        continue
    text = path.read_text(encoding="utf-8")
    for m in pattern.finditer(text):
        full = "".join(literal_re.findall(m.group(1)))
        if ";" in full:
            line = text.count("\n", 0, m.start()) + 1
            bad.append(f"{path.relative_to(root)}:{line}: test name contains ';': {full}")
for b in bad:
    print(b)
if bad:
    print(f"check_test_names: {len(bad)} test name(s) contain ';' (ctest splits them into two failing names)")
    sys.exit(1)
print("check_test_names: no test name contains ';'")
