#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Print the derived C++ data tables of include/plankton/kinematics/{yumi,fetch}_data.hpp.

Reads the official URDF/SRDF files (joint origins, axes, limits, mimic tags, disable_collisions pairs) and the
collision fits of KINEMATICS.md section 3 from a robots/ folder (default ../shared/robots) and prints C++ rows.
Only derived numbers are emitted; the description files themselves are never copied.

usage: tools/gen_robot_data.py yumi|fetch [--robots DIR] > rows.txt
"""
import argparse
import os
import re
import sys
import xml.etree.ElementTree as ET

TYPES = {"fixed": "fixed", "revolute": "revolute", "continuous": "continuous", "prismatic": "prismatic"}


def floats(s, n=3):
    v = [float(x) for x in (s or "").split()] if s else [0.0] * n
    return v


def fmt(v):
    r = repr(float(v))
    return r if ("e" in r or "." in r) else r + ".0"


def joint_rows(urdf, base):
    root = ET.parse(urdf).getroot()
    joints = root.findall("joint")
    by_parent = {}
    for j in joints:
        by_parent.setdefault(j.find("parent").get("link"), []).append(j)
    out, order = [], []

    def visit(link):  # depth-first, URDF child order: parents before children, one arm after the other
        for j in by_parent.get(link, []):
            order.append(j)
            visit(j.find("child").get("link"))

    visit(base)
    for j in order:
        o = j.find("origin")
        xyz = floats(o.get("xyz") if o is not None else None)
        rpy = floats(o.get("rpy") if o is not None else None)
        a = j.find("axis")
        axis = floats(a.get("xyz")) if a is not None else [1.0, 0.0, 0.0]
        lim = j.find("limit")
        lo = float(lim.get("lower", 0)) if lim is not None else 0.0
        hi = float(lim.get("upper", 0)) if lim is not None else 0.0
        vel = float(lim.get("velocity", 0)) if lim is not None else 0.0
        m = j.find("mimic")
        mimic = m.get("joint") if m is not None else ""
        mult = float(m.get("multiplier", 1)) if m is not None else 1.0
        off = float(m.get("offset", 0)) if m is not None else 0.0
        out.append('    {"%s", JointType::%s, "%s", "%s", {%s}, {%s}, {%s}, %s, %s, %s, "%s", %s, %s},' % (
            j.get("name"), TYPES[j.get("type")], j.find("parent").get("link"), j.find("child").get("link"),
            ", ".join(map(fmt, xyz)), ", ".join(map(fmt, rpy)), ", ".join(map(fmt, axis)),
            fmt(lo), fmt(hi), fmt(vel), mimic, fmt(mult), fmt(off)))
    return out


def srdf_pairs(srdf):
    root = ET.parse(srdf).getroot()
    return ['    {"%s", "%s"},' % (d.get("link1"), d.get("link2")) for d in root.findall("disable_collisions")]


def fits(md, section):
    text = open(md, encoding="utf-8").read()
    start = text.index("### " + section)
    rest = text[start:]
    rows = []
    num = r"\(([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\)"
    pat = re.compile(r"^\| `([^`]+)` \| " + num + r" \| " + num + r" \| ([0-9.]+) \| [0-9.]+ \| " + num + r" \| " + num +
                     r" \| [0-9.]+ \| (\w+) \|$", re.M)
    for m in pat.finditer(rest[: rest.index("\n### ", 5) if "\n### " in rest[5:] else len(rest)]):
        g = m.groups()
        rows.append('    {"%s", {%s}, {%s}, %s, {%s}, {%s}, %s},' % (
            g[0], ", ".join(g[1:4]), ", ".join(g[4:7]), g[7], ", ".join(g[8:11]), ", ".join(g[11:14]),
            "true" if g[14] == "capsule" else "false"))
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("robot", choices=["yumi", "fetch"])
    ap.add_argument("--robots", default=os.path.join(os.path.dirname(__file__), "..", "..", "shared", "robots"))
    a = ap.parse_args()
    r = a.robots
    if a.robot == "yumi":
        urdf, srdf, base, sec = f"{r}/yumi/urdf/yumi.urdf", f"{r}/yumi/moveit_config/yumi.srdf", "yumi_body", "3.1 YuMi"
    else:
        urdf, srdf, base, sec = f"{r}/fetch/robots/fetch.urdf", f"{r}/fetch/moveit_config/fetch.srdf", "base_link", "3.2 Fetch"
    print("// joints (name, type, parent, child, xyz, rpy, axis, lower, upper, velocity, mimic, multiplier, offset)")
    print("\n".join(joint_rows(urdf, base)))
    print("// disable_collisions")
    print("\n".join(srdf_pairs(srdf)))
    print("// fits (link, capsule A, capsule B, radius, aabb min, aabb max, prefer capsule)")
    print("\n".join(fits(f"{r}/KINEMATICS.md", sec)))


if __name__ == "__main__":
    sys.exit(main())
