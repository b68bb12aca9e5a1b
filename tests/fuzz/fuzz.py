#!/usr/bin/python3
"""vmsim's input fuzzer (docs/reliability.md, "Fuzzing").

Mutates the shipped configs (configs/*.yaml), sweep files (configs/sweeps/*.yaml) and DH
tables (mjcf/*_dh.yaml) with a seeded RNG -- value types, ranges, keys, structure, YAML
anchors and aliases, garbage bytes, special files, huge values -- runs vmsim on each case
(mostly `vmsim check`, some `run` / `sweep` / `mjcf` with tiny durations), and the directories
of finished runs that `vmsim replay` and `vmsim export` read (the families registered in
FAMILIES), and asserts for every case:
  - no signal, no sanitizer report (AddressSanitizer, LeakSanitizer, UBSan "runtime error:"),
  - finished within --timeout seconds (a hang detector, not a speed test),
  - exit code in {0, 1, 2, 130},
  - an exit-2 message names the file and the line (file:line) and the key, except for the
    errors about the file as a whole (cannot be read, not a regular file, too large), which
    name the file.
Case i of seed S is fully determined by (S, i): `fuzz.py --seed S --only I --keep` reproduces it.
Python 3 standard library only (Debian 12's /usr/bin/python3).
"""

import argparse
import concurrent.futures
import hashlib
import math
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import xml.etree.ElementTree

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))

SANITIZER_MARKS = ("ERROR: AddressSanitizer", "ERROR: LeakSanitizer", "runtime error:",
                   "SUMMARY: UndefinedBehaviorSanitizer", "SUMMARY: AddressSanitizer")
ALLOWED_EXITS = {0, 1, 2, 130}
# Errors about a file as a whole: they name the file but have no line to name.
FILE_LEVEL = re.compile(r"cannot open|cannot read|not a regular file|is a directory|too large|larger than|"
                        r"bytes, more than|does not exist|empty file|is empty", re.I)
# path:line (with an optional :column) followed by ':' -- e.g. "configs/a.yaml:12:3: key ..."
FILE_LINE = re.compile(r"(^|\s|')[^\s:']+:\d+(:\d+)?:")
KEY = re.compile(r"key '[^']+'|'[A-Za-z_][A-Za-z0-9_.]*'|: <[A-Za-z_][A-Za-z0-9_]*[ >]")  # model files: the element
# Messages with a line but no key to name: a row of a log (columns, not keys), a JSON document.
NO_KEY = re.compile(r"log\.csv:\d+: |summary\.json:\d+:\d+: (not valid JSON|expected a JSON object)")
OPTION_ERROR = re.compile(r"(^|\n)--[a-z][a-z-]*: ")  # CLI11's message about an option
OPTION_VALUE = re.compile(r": error: --(?!set )[a-z][a-z-]* ")  # vmsim's, naming the option and its value

# Replacement values: wrong types, boundary and absurd numbers, YAML oddities.
VALUES = [
    "0", "-1", "1", "2.0", "0x1", "0o7", "1e-9", "1e-300", "1e300", "1e309", "-1e309", ".nan", ".inf", "-.inf",
    "9223372036854775808", "-9223372036854775809", "4294967296", "1_000", "+5", "0.0", "-0.0", "1e-6", "3600",
    "3600.0001", "true", "false", "yes", "no", "null", "~", "''", '""', "[]", "{}", "[1, 2]", "[1, 2, 3]",
    "[1, 2, 3, 4, 5, 6, 7]", "{a: 1}", "[[1, 2], [3]]", "abc", "'0.5'", "!!binary aGVsbG8=", "!!str 5",
    "!!int 1.5", "!custom 3", "&x 4", "*undefined_anchor", "|\n  block", ">\n  folded", "\"\\x00\"",
    "\"\\u00e9\\u4e2d\"", "💥", "- 1", "inverse", "dls", "wdls", "static", "circle", "waypoints", "pose",
    "planar", "dynamic", "kinematic", "floating", "wheeled", "figure8", "follow", "fixed", "ee", "vehicle",
]

KEYS = ["model", "model.mjcf", "model.dh", "model.site", "model.joints", "model.q0", "sim.mode",
        "sim.duration", "sim.timestep", "sim.control_every", "sim.divergence_error", "low_level.kv",
        "low_level.ki", "low_level.gravity_compensation", "low_level.torque_limit", "task.space",
        "target.path", "target.point", "target.velocity", "target.radius", "target.amplitude",
        "target.normal", "target.period", "target.phase", "target.waypoints", "target.orientation",
        "target.rpy", "controller.method", "controller.gain", "controller.feedforward",
        "controller.open_loop", "controller.damping", "controller.weights", "controller.speed_limit",
        "vehicle.type", "vehicle.body", "vehicle.lock", "vehicle.eta0", "vehicle.wheel_joints",
        "vehicle.wheel_radius", "metrics.settle_threshold", "output.log_every", "output", "sim", "task"]


def huge_value(rng, big=True):
    kind = rng.randrange(5)
    if kind == 0:
        return "[" + ", ".join("1" for _ in range(rng.choice([100, 10000, 100000] if big else [100, 200]))) + "]"
    if kind == 1:
        return "x" * rng.choice([1000, 100000, 2000000])
    if kind == 2:
        return "1" * rng.choice([40, 400, 4000])
    if kind == 3:
        return "[" * 200 + "]" * 200
    return "{" + ", ".join("k%d: %d" % (i, i) for i in range(rng.choice([100, 5000]))) + "}"


def random_value(rng, big=True):
    """big=False: no list longer than 200 (a sweep grid of 1e5 values is 1e5 runs to validate; 1000
    values crossed with 3 runs were 3000 runs, a minute of real work even at 0.05 s each)."""
    if rng.random() < 0.05:
        return huge_value(rng, big)
    return rng.choice(VALUES)


def garbage(rng, n):
    return "".join(chr(rng.choice([rng.randrange(1, 127), rng.randrange(128, 0x3000), 0x0a, 0x3a, 0x2d, 0x09,
                                    0x5b, 0x7b, 0x26, 0x2a, 0x22, 0x27])) for _ in range(n))


# --- text mutations of a YAML file -----------------------------------------------------------

VALUE_LINE = re.compile(r"^(\s*(?:- )?)([A-Za-z_][A-Za-z0-9_.]*)(\s*:\s*)(.*)$")


def value_lines(lines):
    return [i for i, l in enumerate(lines) if VALUE_LINE.match(l) and not l.lstrip().startswith("#")]


def m_value(rng, lines, big=True):
    """Replace the value of one key with another type or range."""
    idx = value_lines(lines)
    if not idx:
        return lines
    i = rng.choice(idx)
    m = VALUE_LINE.match(lines[i])
    lines[i] = m.group(1) + m.group(2) + m.group(3) + random_value(rng, big)
    return lines


def m_number(rng, lines):
    """Scale, negate or perturb a number in a line."""
    cand = [i for i, l in enumerate(lines) if re.search(r"\d", l) and not l.lstrip().startswith("#")]
    if not cand:
        return lines
    i = rng.choice(cand)
    nums = list(re.finditer(r"-?\d+(\.\d+)?(e-?\d+)?", lines[i]))
    if not nums:
        return lines
    n = rng.choice(nums)
    new = rng.choice(["-" + n.group(0), n.group(0) + "e30", n.group(0) + "e-30", "0", "1e-12", "1e12",
                      n.group(0) + "0000000", "nan", "inf", n.group(0) + ".5", "2147483648"])
    lines[i] = lines[i][:n.start()] + new + lines[i][n.end():]
    return lines


def m_key(rng, lines):
    """Rename, duplicate, delete or add a key."""
    idx = value_lines(lines)
    kind = rng.randrange(5)
    if kind == 0 and idx:
        i = rng.choice(idx)
        m = VALUE_LINE.match(lines[i])
        key = m.group(2)
        pos = rng.randrange(len(key))
        key = key[:pos] + rng.choice("abcdefghijklmnopqrstuvwxyz_.") + key[pos + 1:]
        lines[i] = m.group(1) + key + m.group(3) + m.group(4)
    elif kind == 1 and idx:
        i = rng.choice(idx)
        lines.insert(i, lines[i])
    elif kind == 2 and lines:
        del lines[rng.randrange(len(lines))]
    elif kind == 3:
        key = rng.choice(KEYS).split(".")
        if len(key) == 1:
            lines.append(key[0] + ": " + random_value(rng))
        else:
            lines.append(key[0] + ":")
            lines.append("  " + key[1] + ": " + random_value(rng))
    else:
        lines.insert(rng.randrange(len(lines) + 1), rng.choice(KEYS) + ": " + random_value(rng))
    return lines


def m_structure(rng, lines):
    """Indentation, lists for maps, flow for block, moved or swapped lines."""
    if not lines:
        return ["- a"]
    kind = rng.randrange(6)
    i = rng.randrange(len(lines))
    if kind == 0:
        lines[i] = " " * rng.choice([1, 3, 4, 8]) + lines[i]
    elif kind == 1:
        lines[i] = lines[i].lstrip()
    elif kind == 2:
        lines[i] = "- " + lines[i]
    elif kind == 3:
        j = rng.randrange(len(lines))
        lines[i], lines[j] = lines[j], lines[i]
    elif kind == 4:
        lines = ["- " + l if l and not l.startswith(" ") else "  " + l for l in lines]
    else:
        lines = lines[: rng.randrange(len(lines) + 1)]
    return lines


def m_alias(rng, lines):
    """YAML anchors and aliases: reuse, merge keys, undefined and self references, deep nesting."""
    kind = rng.randrange(6)
    idx = value_lines(lines)
    if kind == 0 and len(idx) >= 2:
        a, b = rng.sample(idx, 2)
        ma, mb = VALUE_LINE.match(lines[a]), VALUE_LINE.match(lines[b])
        if ma.group(4).strip():
            lines[a] = ma.group(1) + ma.group(2) + ma.group(3) + "&anc " + ma.group(4)
            lines[b] = mb.group(1) + mb.group(2) + mb.group(3) + "*anc"
    elif kind == 1:
        lines.append("extra: &e {duration: 1, timestep: 0.001}")
        lines.append("sim:")
        lines.append("  <<: *e")
    elif kind == 2:
        lines.insert(0, "a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1]")
        for k in range(1, rng.choice([5, 10, 20])):
            lines.insert(k, "a%d: &a%d [*a%d, *a%d, *a%d, *a%d, *a%d, *a%d, *a%d, *a%d]" % ((k, k) + (k - 1,) * 8))
    elif kind == 3 and idx:
        i = rng.choice(idx)
        m = VALUE_LINE.match(lines[i])
        lines[i] = m.group(1) + m.group(2) + m.group(3) + "*nowhere"
    elif kind == 4:
        lines.append("sim: &s")
        lines.append("  duration: *s")
    else:
        lines.insert(0, "%YAML 1.2")
        lines.insert(1, "---")
        lines.append("---")
        lines.append("second: document")
    return lines


def m_garbage(rng, text):
    kind = rng.randrange(5)
    pos = rng.randrange(len(text) + 1)
    if kind == 0:
        return text[:pos] + garbage(rng, rng.randrange(1, 40)) + text[pos:]
    if kind == 1:
        return text[:pos]
    if kind == 2:
        return text[:pos] + "\x00" + text[pos:]
    if kind == 3:
        return text.replace(" ", "\t", rng.randrange(1, 5))
    return "\ufeff" + text[:pos] + "\r\n" + text[pos:]


def mutate_text(rng, text, big=True):
    for _ in range(rng.choice([1, 1, 1, 2, 3])):
        r = rng.random()
        if r < 0.10:
            text = m_garbage(rng, text)
            continue
        lines = text.split("\n")
        if r < 0.40:
            lines = m_value(rng, lines, big)
        elif r < 0.55:
            lines = m_number(rng, lines)
        elif r < 0.75:
            lines = m_key(rng, lines)
        elif r < 0.88:
            lines = m_structure(rng, lines)
        else:
            lines = m_alias(rng, lines)
        text = "\n".join(lines)
    return text


# --- cases -----------------------------------------------------------------------------------

class Corpus:
    def __init__(self):
        def read(pattern_dir, pred):
            out = []
            for name in sorted(os.listdir(pattern_dir)):
                path = os.path.join(pattern_dir, name)
                if os.path.isfile(path) and pred(name):
                    with open(path, encoding="utf-8") as f:
                        out.append((name, f.read()))
            return out
        self.configs = read(os.path.join(REPO, "configs"), lambda n: n.endswith(".yaml"))
        self.sweeps = read(os.path.join(REPO, "configs", "sweeps"), lambda n: n.endswith(".yaml"))
        self.dh = read(os.path.join(REPO, "mjcf"), lambda n: n.endswith("_dh.yaml"))


def setup_workdir(work):
    """work/configs (the shipped configs, for the sweeps' bases), work/mjcf -> the repo's models."""
    os.makedirs(os.path.join(work, "configs", "sweeps"), exist_ok=True)
    os.makedirs(os.path.join(work, "dh"), exist_ok=True)
    os.makedirs(os.path.join(work, "out"), exist_ok=True)  # vmsim mjcf -o out/caseN.xml
    for name in os.listdir(os.path.join(REPO, "configs")):
        src = os.path.join(REPO, "configs", name)
        if os.path.isfile(src):
            shutil.copy(src, os.path.join(work, "configs", name))
    link = os.path.join(work, "mjcf")
    if not os.path.exists(link):
        os.symlink(os.path.join(REPO, "mjcf"), link)
    special = os.path.join(work, "special")
    os.makedirs(os.path.join(special, "a_directory.yaml"), exist_ok=True)
    fifo = os.path.join(special, "fifo.yaml")
    if not os.path.exists(fifo):
        os.mkfifo(fifo)
    with open(os.path.join(special, "empty.yaml"), "w"):
        pass
    os.chmod(os.path.join(special, "empty.yaml"), 0o644)


# --- hostile model files: URDF and MJCF (inspect / check / run) ------------------------------
# A valid ROS-style URDF (links with <inertial>, <visual>, <collision>, meshes on disk as
# relative paths and package:// URLs) or a Menagerie-style MJCF (default classes, <position kv>,
# keyframes, includes), then one to three hostile edits: joint types, limits, inertials,
# origins, axes, names, parent/child links, meshes, includes and include fan-out, long chains,
# garbage. The case is `vmsim inspect MODEL`, or `vmsim check` / a short `vmsim run` of a
# config that names it. VMSIM_FUZZ_MODELS sets the share of such cases (default 0.25; 1: only
# model cases).

MODEL_SHARE = float(os.environ.get("VMSIM_FUZZ_MODELS", "0.25"))
URDF_JOINT_TYPES = ["revolute", "continuous", "prismatic", "fixed", "planar", "floating", "Revolute", "", "fixed ",
                    "REVOLUTE", "ball", "spherical", "revolute\t", "💥", "revolute revolute"]
MODEL_NUMBERS = ["0", "-0", "1", "-1", "0.5", "1e-300", "1e308", "-1e308", "1e309", "inf", "-inf", "nan", "NaN", "1e6",
                 "1e7", "abc", "", " ", "1 2", "0x10", "1e", ".", "--1", "1,2", "1 2 3", "0 0 0", "1e-12 0 0",
                 "3 2 1 0", "+.5", "9" * 400]


def stl_box(path, h):
    """A binary STL box of half-size h (m)."""
    import struct
    os.makedirs(os.path.dirname(path), exist_ok=True)
    v = [(x, y, z) for x in (-h, h) for y in (-h, h) for z in (-h, h)]
    faces = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1), (2, 3, 7), (2, 7, 6), (0, 2, 6),
             (0, 6, 4), (1, 5, 7), (1, 7, 3)]
    with open(path, "wb") as f:
        f.write(b"\0" * 80 + struct.pack("<I", len(faces)))
        for a, b, c in faces:
            f.write(struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *v[k]) for k in (a, b, c)) + b"\0\0")


def urdf_text(rng, n, mesh_names):
    """A ROS-style chain of n moving links (plus a tool link); mesh_names[k] is link k's collision mesh or None."""
    out = ['<?xml version="1.0"?>', '<robot name="fuzz_arm">']
    for k in range(n + 1):
        geom = ('<mesh filename="%s"/>' % mesh_names[k]) if mesh_names[k] else \
            rng.choice(['<box size="0.1 0.1 0.2"/>', '<cylinder radius="0.05" length="0.3"/>', '<sphere radius="0.06"/>'])
        out += ['  <link name="link%d">' % k,
                '    <inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="%.3g"/>' % (1 + rng.random()),
                '      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>',
                '    <visual><origin xyz="0 0 0.05"/><geometry>%s</geometry></visual>' % geom,
                '    <collision><origin xyz="0 0 0.05"/><geometry>%s</geometry></collision>' % geom,
                '  </link>']
    out.append('  <link name="tool0"/>')
    for k in range(1, n + 1):
        t = rng.choice(["revolute", "revolute", "prismatic", "continuous"])
        out += ['  <joint name="joint%d" type="%s">' % (k, t),
                '    <parent link="link%d"/>' % (k - 1), '    <child link="link%d"/>' % k,
                '    <origin xyz="0 0 0.2" rpy="0 0 0"/>', '    <axis xyz="%s"/>' % rng.choice(["0 0 1", "0 1 0", "1 0 0"]),
                '    <limit lower="-1.5" upper="1.5" effort="50" velocity="2"/>',
                '    <dynamics damping="0.1" friction="0"/>', '  </joint>']
    out += ['  <joint name="tool0_joint" type="fixed">', '    <parent link="link%d"/>' % n, '    <child link="tool0"/>',
            '    <origin xyz="0.1 0 0"/>', '  </joint>', '</robot>', '']
    return out


ATTR = re.compile(r'(\b[a-z_]+)="([^"]*)"')


def m_urdf_attribute(rng, lines):
    """A hostile value for one attribute the URDF reader reads."""
    targets = {"type": URDF_JOINT_TYPES, "lower": MODEL_NUMBERS, "upper": MODEL_NUMBERS, "value": MODEL_NUMBERS,
               "xyz": MODEL_NUMBERS, "rpy": MODEL_NUMBERS, "ixx": MODEL_NUMBERS, "iyy": MODEL_NUMBERS,
               "ixy": MODEL_NUMBERS, "size": MODEL_NUMBERS, "radius": MODEL_NUMBERS, "length": MODEL_NUMBERS,
               "effort": MODEL_NUMBERS, "velocity": MODEL_NUMBERS, "damping": MODEL_NUMBERS, "scale": MODEL_NUMBERS,
               "name": ["", "link1", "joint1", "tool0", "world", "a b", "💥", "x" * 300],
               "link": ["", "link0", "link1", "tool0", "world", "nowhere", "Link1"]}
    cand = [(i, m) for i, l in enumerate(lines) for m in ATTR.finditer(l) if m.group(1) in targets]
    if not cand:
        return lines
    i, m = rng.choice(cand)
    lines[i] = lines[i][:m.start(2)] + rng.choice(targets[m.group(1)]) + lines[i][m.end(2):]
    return lines


def m_urdf_structure(rng, lines, n):
    """Remove, duplicate or swap elements; a second root; a loop; a long chain or a wide tree."""
    kind = rng.randrange(8)
    if kind == 0:
        del lines[rng.randrange(2, len(lines) - 2)]
    elif kind == 1:
        i = rng.randrange(2, len(lines) - 2)
        lines.insert(i, lines[i])
    elif kind == 2:
        lines.insert(2, '  <link name="stray"/>')
    elif kind == 3:
        lines.insert(-2, '  <joint name="loop" type="fixed"><parent link="link%d"/><child link="link0"/></joint>' % n)
    elif kind == 4:
        lines.insert(2, '  <link name="world"/>')
        lines.insert(3, '  <joint name="float" type="floating"><parent link="world"/><child link="link0"/></joint>')
    elif kind == 5 or kind == 6:
        # A long chain (deep) or many branches from link0 (wide): 250 .. 12000 links.
        count = rng.choice([250, 1200, 12000])
        extra = []
        for k in range(count):
            parent = ("long%d" % (k - 1) if k else "link0") if kind == 5 else "link0"
            extra += ['  <link name="long%d"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" '
                      'iyz="0" izz="0.01"/></inertial></link>' % k,
                      '  <joint name="long_joint%d" type="continuous"><parent link="%s"/><child link="long%d"/>'
                      '<axis xyz="0 0 1"/></joint>' % (k, parent, k)]
        lines[-2:-2] = extra
    else:
        lines.insert(2, '  <mujoco><compiler discardvisual="%s" meshdir="%s"/></mujoco>'
                     % (rng.choice(["false", "true"]), rng.choice(["", "meshes", "/nowhere", "../.."])))
    return lines


def m_urdf_mesh(rng, lines):
    """A mesh reference that is missing, a URL, another type, a directory, or outside the URDF's package."""
    cand = [i for i, l in enumerate(lines) if "<geometry>" in l]
    if not cand:
        return lines
    i = rng.choice(cand)
    name = rng.choice(["meshes/missing.stl", "package://fuzz_pkg/meshes/missing.stl", "package://other_pkg/meshes/a.stl",
                       "package://", "package:///a.stl", "package://fuzz_pkg", "http://example.org/a.stl",
                       "file:///dev/null", "/dev/zero", "meshes", "meshes/visual/link0.dae", "", "../" * 30 + "a.stl",
                       "meshes/collision/link0.stl", "package://fuzz_pkg/meshes/collision/link0.stl", "MESHES/A.STL"])
    lines[i] = re.sub(r"<geometry>.*</geometry>", '<geometry><mesh filename="%s" scale="%s"/></geometry>'
                      % (name, rng.choice(["1 1 1"] * 6 + ["0.001 0.001 0.001", "0 0 0", "1 1", "nan 1 1"])), lines[i])
    return lines


def make_urdf_case(rng, cdir):
    """The URDF of a case under cdir/fuzz_pkg/urdf (its package directory is fuzz_pkg, meshes on disk)."""
    pkg = os.path.join(cdir, "fuzz_pkg")
    n = rng.randint(1, 6)
    names = []
    for k in range(n + 1):
        stl_box(os.path.join(pkg, "meshes", "collision", "link%d.stl" % k), 0.03 + 0.01 * k)
        names.append(rng.choice([None, "../meshes/collision/link%d.stl" % k,
                                 "package://fuzz_pkg/meshes/collision/link%d.stl" % k]))
    os.makedirs(os.path.join(pkg, "meshes", "visual"), exist_ok=True)
    with open(os.path.join(pkg, "meshes", "visual", "link0.dae"), "w") as f:
        f.write("<COLLADA/>\n")
    lines = urdf_text(rng, n, names)
    for _ in range(rng.choice([1, 1, 2, 3])):
        r = rng.random()
        if r < 0.45:
            lines = m_urdf_attribute(rng, lines)
        elif r < 0.70:
            lines = m_urdf_structure(rng, lines, n)
        elif r < 0.92:
            lines = m_urdf_mesh(rng, lines)
        else:
            lines = m_garbage(rng, "\n".join(lines)).split("\n")
    path = os.path.join(pkg, "urdf", "arm.urdf")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    write(path, "\n".join(lines))
    return path


def mjcf_text(rng, includes):
    """A Menagerie-style arm: default classes with <position kp kv>, a site, keyframes; `includes` inside <mujoco>."""
    n = rng.randint(1, 5)
    out = ['<mujoco model="fuzz_arm">', '  <compiler angle="radian"/>'] + includes + \
          ['  <option integrator="implicitfast"/>', '  <default>', '    <default class="arm">',
           '      <joint axis="0 0 1" range="-2 2" damping="1"/>', '      <geom type="capsule" size="0.03" density="1000"/>',
           '      <position kp="100" kv="10" ctrlrange="-2 2"/>', '    </default>', '  </default>', '  <worldbody>']
    for k in range(n):
        out += ['  ' * (k + 2) + '<body name="link%d" pos="0 0 0.2" childclass="arm">' % k,
                '  ' * (k + 3) + '<joint name="joint%d"/>' % k, '  ' * (k + 3) + '<geom fromto="0 0 0 0 0 0.2"/>']
    out += ['  ' * (n + 2) + '<site name="ee" pos="0 0 0.2"/>'] + ['  ' * (k + 2) + '</body>' for k in reversed(range(n))]
    out += ['  </worldbody>', '  <actuator>'] + ['    <position class="arm" joint="joint%d"/>' % k for k in range(n)]
    q = " ".join(["0.1"] * n)
    out += ['  </actuator>', '  <keyframe>', '    <key name="home" qpos="%s" ctrl="%s"/>' % (q, q), '  </keyframe>',
            '</mujoco>', '']
    return out


def line_with(lines, text):
    """The index of the first line holding text (None when none does)."""
    return next((i for i, l in enumerate(lines) if text in l), None)


def m_mjcf(rng, lines):
    """A hostile gain, keyframe, number, name or include."""
    kind = rng.randrange(6)
    if kind == 0:
        cand = [(i, m) for i, l in enumerate(lines) for m in ATTR.finditer(l)
                if m.group(1) in ("kp", "kv", "qpos", "ctrl", "pos", "range", "size", "density", "ctrlrange")]
        if cand:
            i, m = rng.choice(cand)
            lines[i] = lines[i][:m.start(2)] + rng.choice(MODEL_NUMBERS) + lines[i][m.end(2):]
    elif kind == 1 and line_with(lines, "<key "):
        i = line_with(lines, "<key ")
        lines.insert(i, lines[i].replace('qpos="', 'qpos="1 ' if rng.random() < 0.5 else 'qpos="'))
    elif kind == 2 and line_with(lines, "<joint name="):
        i = line_with(lines, "<joint name=")
        lines.insert(i, lines[i])
    elif kind == 3 and line_with(lines, "<position class"):
        i = line_with(lines, "<position class")
        lines[i] = lines[i].replace("/>", ' kv="%s" kp="%s"/>' % (rng.choice(MODEL_NUMBERS), rng.choice(MODEL_NUMBERS)))
    elif kind == 4:
        lines.insert(2, '  <include file="%s"/>' % rng.choice(["arm.xml", "missing.xml", "", "/dev/zero", "parts",
                                                               "part1.xml", "../arm.xml"]))
    else:
        lines = m_garbage(rng, "\n".join(lines)).split("\n")
    return lines


def make_mjcf_case(rng, cdir):
    """The MJCF of a case in cdir, with its include files (a chain, twice-included files, a fan-out)."""
    os.makedirs(cdir, exist_ok=True)
    includes = []
    kind = rng.choice([0, 0, 0, 1, 2, 3])  # no includes, a chain, a fan-out, a file included twice
    if kind >= 1:
        depth, fan = rng.randint(1, 9), (1 if kind == 1 else rng.randint(2, 10))
        for k in range(1, depth + 1):
            inner = ['  <include file="part%d.xml"/>' % (k + 1)] * (fan if k < depth else 0)
            body = inner or ['  <option timestep="0.002"/>']
            write(os.path.join(cdir, "part%d.xml" % k), "\n".join(["<mujoco>"] + body + ["</mujoco>", ""]))
        includes = ['  <include file="part1.xml"/>'] * (2 if kind == 3 else 1)
    lines = mjcf_text(rng, includes)
    for _ in range(rng.choice([0, 1, 1, 2])):
        lines = m_mjcf(rng, lines)
    path = os.path.join(cdir, "arm.xml")
    write(path, "\n".join(lines))
    return path


def make_model_case(rng, i, work, vmsim):
    """Case i as a hostile model file: (kind, argv, the model file)."""
    cdir = os.path.join(work, "models", "case%d" % i)
    urdf = rng.random() < 0.6
    path = make_urdf_case(rng, cdir) if urdf else make_mjcf_case(rng, cdir)
    r = rng.random()
    if r < 0.5:
        return "model-inspect", [vmsim, "inspect", path] + (["--json"] if rng.random() < 0.2 else []), path
    cfg = os.path.join(cdir, "config.yaml")
    lines = ["model:", "  %s: %s" % ("urdf" if urdf else "mjcf", os.path.relpath(path, cdir))]
    if urdf and rng.random() < 0.5:
        lines.append("  body: tool0")
    if rng.random() < 0.3:
        lines.append("  package_path: [%s]" % rng.choice([".", "fuzz_pkg", "nowhere", "'/'", "config.yaml"]))
    lines += ["sim:", "  duration: 0.05", "target:", "  path: static", "  point: [0.3, 0.1, 0.4]"]
    write(cfg, "\n".join(lines) + "\n")
    if r < 0.9:
        return "model-check", [vmsim, "check", cfg], path
    return "model-run", [vmsim, "run", cfg, "--out", os.path.join(work, "out", "case%d" % i), "-q"], path


SHORT = ["--set", "sim.duration=0.05"]

# Case families besides the built-in ones below: (share of all cases, generator). A generator
# gen(rng, i, work, vmsim) returns (kind, argv, path) like make_case; a family registers itself
# with one line at the end of its section (FAMILIES.append(...)), and CHECKS[kind] may add a
# check of its own: check(kind, code, output, case_dir) -> '' or why the case failed.
FAMILIES = []
CHECKS = {}


def make_case(corpus, seed, i, work, vmsim):
    """Case i: (kind, argv, files written). Deterministic in (seed, i)."""
    rng = random.Random(seed * 1000003 + i)
    if random.Random(seed * 7919 + i).random() < MODEL_SHARE: return make_model_case(rng, i, work, vmsim)
    cdir = os.path.join(work, "configs")
    out = os.path.join(work, "out", "case%d" % i)
    r = rng.random()
    for share, generate in FAMILIES:
        if r < share:
            return generate(rng, i, work, vmsim)
        r -= share
    r /= 1.0 - sum(share for share, _ in FAMILIES)  # the built-in cases keep their proportions
    if r < 0.02:
        target = rng.choice(["/dev/null", os.path.join(work, "special", "a_directory.yaml"),
                             os.path.join(work, "special", "empty.yaml"), "/etc/passwd",
                             os.path.join(work, "special", "fifo.yaml")])
        if rng.random() < 0.5:
            return "special", [vmsim, "check", target], None
        return "special", [vmsim, "run", target, "--out", out, "-q"], None
    if r < 0.72:
        name, text = rng.choice(corpus.configs)
        path = os.path.join(cdir, "fuzz%d_%s" % (i, name))
        write(path, mutate_text(rng, text))
        if rng.random() < 0.08:
            return "config-run", [vmsim, "run", path, "--out", out, "-q"] + SHORT, path
        if rng.random() < 0.05:
            value = random_value(rng)[:100000]  # an argument, not a file: stay under ARG_MAX
            return "config-set", [vmsim, "check", path, "--set", rng.choice(KEYS) + "=" + value], path
        return "config", [vmsim, "check", path], path
    if r < 0.90:
        name, text = rng.choice(corpus.sweeps)
        path = os.path.join(cdir, "sweeps", "fuzz%d_%s" % (i, name))
        write(path, mutate_text(rng, text, big=False))
        # Every run of a case is tiny (a mutated grid may hold up to 200 values: 600 runs of
        # the shipped 10-20 s would be minutes of real work, not a hang); 70 % also coarsen the
        # timestep, the others keep the sweep's own.
        argv = [vmsim, "sweep", path, "--out", out, "-q", "--no-plot", "--jobs", "1"] + SHORT
        if rng.random() < 0.7:
            argv += ["--set", "sim.timestep=0.01"]
        return "sweep", argv, path
    name, text = rng.choice(corpus.dh)
    path = os.path.join(work, "dh", "fuzz%d_%s" % (i, name))
    write(path, mutate_text(rng, text))
    if rng.random() < 0.5:
        return "dh-mjcf", [vmsim, "mjcf", path, "-o", os.path.join(work, "out", "case%d.xml" % i)], path
    cfg = os.path.join(cdir, "fuzz%d_dh_config.yaml" % i)
    write(cfg, "model:\n  dh: ../dh/%s\n  site: ee\nsim:\n  duration: 0.05\ntask:\n  space: position\n"
               "target:\n  path: static\n  point: [0.5, 0.2, 0.1]\ncontroller:\n  method: dls\n"
          % os.path.basename(path))
    return "dh", [vmsim, "check", cfg], path


def write(path, text):
    with open(path, "w", encoding="utf-8", errors="surrogatepass") as f:
        f.write(text)


def check_message(kind, code, output):
    """'' when the case passes, else why not."""
    if code < 0:
        return "killed by signal %d" % -code
    for mark in SANITIZER_MARKS:
        if mark in output:
            return "sanitizer report (%s)" % mark
    if code not in ALLOWED_EXITS:
        return "exit code %d not in {0, 1, 2, 130}" % code
    if code == 2:
        errors = [l for l in output.splitlines() if ": error: " in l]
        if not errors and kind == "special":
            return ""  # the command line's own check of the file (CLI11: "File is actually a directory: PATH")
        if not errors and OPTION_ERROR.search(output):
            return ""  # the command line's own check of an option's value (CLI11: "--every: Value x could not ...")
        if not errors:
            return "exit 2 without an 'error:' line"
        msg = errors[0]
        if FILE_LEVEL.search(msg) or kind == "special":
            return ""
        if OPTION_VALUE.search(msg):  # a command-line option's value has no line: the option is named
            return ""
        if "--set " in msg and KEY.search(msg):  # a value from the command line has no line
            return ""
        if not FILE_LINE.search(msg):
            return "exit-2 message names no file:line"
        if ("syntax error" not in msg and "not well-formed XML" not in msg and not NO_KEY.search(msg) and
                not KEY.search(msg)):
            return "exit-2 message names no key"
    return ""


def run_case(corpus, seed, i, work, vmsim, timeout, keep):
    kind, argv, path = make_case(corpus, seed, i, work, vmsim)
    start = time.monotonic()
    try:
        p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout,
                           start_new_session=True, cwd=work, stdin=subprocess.DEVNULL)
        code, output = p.returncode, p.stdout.decode("utf-8", "replace")
        why = check_message(kind, code, output)
        if not why and kind in CHECKS:
            why = CHECKS[kind](kind, code, output, os.path.join(work, "out", "case%d" % i))
    except subprocess.TimeoutExpired as e:
        code, output = -999, (e.stdout or b"").decode("utf-8", "replace")
        why = "did not finish within %g s" % timeout
    elapsed = time.monotonic() - start
    if why and path:
        fail_dir = os.path.join(work, "failures")
        os.makedirs(fail_dir, exist_ok=True)
        shutil.copy(path, os.path.join(fail_dir, os.path.basename(path)))
    if not keep:
        for p_ in (path, os.path.join(work, "out", "case%d" % i)):
            if p_ and os.path.isdir(p_) and not os.path.islink(p_):
                shutil.rmtree(p_, ignore_errors=True)
            elif p_ and os.path.isfile(p_) and not why:
                os.remove(p_)
        if kind == "dh" and not why:
            cfg = os.path.join(work, "configs", "fuzz%d_dh_config.yaml" % i)
            if os.path.exists(cfg):
                os.remove(cfg)
    first_error = next((l for l in output.splitlines() if "error" in l), output.strip()[:200])
    return i, kind, code, why, elapsed, argv, first_error[:300]


# --- replay and export: a finished run's directory, mutated -----------------------------------
# A few runs are made once per work directory (replay_runs/); each case copies one, mutates its
# config.effective.yaml, log.csv or summary.json (truncated, mismatched, swapped with another
# run's, duplicated keys, a FIFO, a directory, a /dev/zero link, a huge sparse file), and runs
# `vmsim replay` (tiny PNG frames) or `vmsim export` (good and bad --every, --keyframes onto the
# run's own files). Besides the common checks: the run's files are never written over, and a
# keyframes file that export wrote has unique key names and finite numbers only.

REPLAY_RUNS = [  # name, config, --set
    ("planar", "configs/planar2_tracking.yaml", ["sim.duration=0.2"]),
    ("wheeled", "configs/wheeled_kinematic.yaml", ["sim.duration=0.1"]),
    ("thinned", "configs/default.yaml", ["sim.duration=0.2", "output.log_every=3"]),
    ("diverged", "configs/planar_dls_outside.yaml", ["sim.divergence_error=0.3"]),
]
REPLAY_FILES = ["config.effective.yaml", "log.csv", "summary.json"]
_replay_lock = threading.Lock()


def replay_runs(work, vmsim):
    """The finished runs the cases copy, made once (under a lock: cases run on worker threads)."""
    base = os.path.join(work, "replay_runs")
    with _replay_lock:
        if not os.path.isdir(base):
            tmp = base + ".tmp"
            shutil.rmtree(tmp, ignore_errors=True)
            for name, config, sets in REPLAY_RUNS:
                argv = [vmsim, "run", os.path.join(REPO, config), "-q", "--out", os.path.join(tmp, name)]
                for s_ in sets:
                    argv += ["--set", s_]
                subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=work)
            os.rename(tmp, base)
    return base


def m_log(rng, text, other_log):
    """Truncate, drop, duplicate or edit rows and columns of a log.csv."""
    lines = text.split("\n")
    kind = rng.randrange(8)
    if kind == 0:
        return text[: rng.randrange(len(text) + 1)]
    if kind == 1 and len(lines) > 2:
        del lines[rng.randrange(1, len(lines))]
    elif kind == 2 and len(lines) > 2:
        j = rng.randrange(1, len(lines))
        lines.insert(j, lines[j])
    elif kind == 3:  # a value of one row
        j = rng.randrange(len(lines))
        fields = lines[j].split(",")
        fields[rng.randrange(len(fields))] = rng.choice(["nan", "inf", "-inf", "1e308", "", "abc", "0x1", "1e999",
                                                         "-0", "1,2", "\x00", "9" * 400])
        lines[j] = ",".join(fields)
    elif kind == 4:  # a column left out
        c = rng.randrange(len(lines[0].split(",")))
        lines = [",".join(f for k, f in enumerate(l.split(",")) if k != c) if l else l for l in lines]
    elif kind == 5:  # a header name changed or doubled
        names = lines[0].split(",")
        names[rng.randrange(len(names))] = rng.choice(["t", "q_x", "", "t t", names[0] * 3])
        lines[0] = ",".join(names)
    elif kind == 6:
        return other_log
    else:  # rows past the end
        lines = lines[:-1] + lines[-3:]
    return "\n".join(lines)


def m_summary(rng, text):
    """Break summary.json: its JSON, or the type or value of status, control_ticks, reason."""
    kind = rng.randrange(4)
    if kind == 0:
        return text[: rng.randrange(len(text) + 1)]
    if kind == 1:
        return m_garbage(rng, text)
    key = rng.choice(["status", "control_ticks", "reason", "sim_time_s"])
    value = rng.choice(["5", "-1", "1e30", "null", "[]", "{}", "\"ok\"", "\"diverged\"", "\"cancelled\"", "\"x\"",
                        "true", "18446744073709551615", "0", "2"])
    if kind == 2:
        return re.sub(r'"%s": [^,\n]*' % key, '"%s": %s' % (key, value), text, count=1)
    return text.replace("{", '{"%s": %s, ' % (key, value), 1)  # the key twice


def m_special(rng, path):
    """Replace an input by something that is not a regular file, or by a huge sparse file."""
    os.remove(path)
    kind = rng.randrange(5)
    if kind == 0:
        os.mkfifo(path)
    elif kind == 1:
        os.mkdir(path)
    elif kind == 2:
        os.symlink(rng.choice(["/dev/zero", "/dev/null", "/", "/nonexistent"]), path)
    else:
        with open(path, "wb") as f:
            f.truncate(rng.choice([65 << 20, 5 << 30]))  # sparse: no disk used


def mutate_run_dir(rng, run, other):
    """One to three mutations of the run directory `run`; `other`: another run's directory."""
    for _ in range(rng.choice([1, 1, 2, 3])):
        name = rng.choice(REPLAY_FILES)
        path = os.path.join(run, name)
        if not os.path.isfile(path) or os.path.islink(path):
            continue
        r = rng.random()
        if r < 0.12:
            m_special(rng, path)
            continue
        if r < 0.2:
            shutil.copy(os.path.join(other, name), path)  # another run's file
            continue
        with open(path, encoding="utf-8", errors="surrogateescape") as f:
            text = f.read()
        if name == "log.csv":
            with open(os.path.join(other, name), encoding="utf-8") as f:
                text = m_log(rng, text, f.read())
        elif name == "summary.json":
            text = m_summary(rng, text)
        else:
            text = mutate_text(rng, text)
        with open(path, "w", encoding="utf-8", errors="surrogateescape") as f:
            f.write(text)


def replay_case(rng, i, work, vmsim):
    base = replay_runs(work, vmsim)
    names = [n for n, _, _ in REPLAY_RUNS]
    name = rng.choice(names)
    case = os.path.join(work, "out", "case%d" % i)
    run = os.path.join(case, "run")
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(base, name), run, symlinks=True)
    if rng.random() < 0.75:
        mutate_run_dir(rng, run, os.path.join(base, rng.choice([n for n in names if n != name])))
    with open(os.path.join(case, "inputs.txt"), "w") as f:  # what the command must leave alone
        f.write("\n".join("%s %s" % (n, file_digest(os.path.join(run, n))) for n in REPLAY_FILES))
    if rng.random() < 0.4:
        return "replay", [vmsim, "replay", run, "--png", "--size", "16x16", "--no-shadows", "-q",
                          "--fps", rng.choice(["1", "5", "10"])], None
    keys = os.path.join(case, "keys.xml")
    if rng.random() < 0.15:
        keys = os.path.join(run, rng.choice(REPLAY_FILES + [".vmsim.lock", "video.mp4", ""]))
    every = rng.choice(["0", "0.1", "0.05", "1", "1e6", "1e-9", "-0"] if rng.random() < 0.75 else
                       ["nan", "inf", "-1", "1e7", "abc", "", "0x10"])
    return "export", [vmsim, "export", run, "--keyframes", keys, "--every", every], None


def file_digest(path):
    """A regular file's content digest, or '-' for anything else (it is not compared)."""
    if os.path.islink(path) or not os.path.isfile(path) or os.path.getsize(path) > (64 << 20):
        return "-"
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def check_replay_case(kind, code, output, case):
    """The run's files are unchanged; an exported keyframes file loads: unique names, finite numbers."""
    run = os.path.join(case, "run")
    with open(os.path.join(case, "inputs.txt")) as f:
        for line in f.read().splitlines():
            name, digest = line.split(" ", 1)
            if digest != "-" and file_digest(os.path.join(run, name)) != digest:
                return "%s wrote over the run's %s" % (kind, name)
    keys = os.path.join(case, "keys.xml")
    if kind != "export" or code != 0 or not os.path.isfile(keys):
        return ""
    try:
        root = xml.etree.ElementTree.parse(keys).getroot()
    except xml.etree.ElementTree.ParseError as e:
        return "keys.xml is not XML: %s" % e
    names = [k.get("name") for k in root.iter("key")]
    if len(names) != len(set(names)):
        return "keys.xml has key names given twice"
    for k in root.iter("key"):
        for attr in ("time", "qpos", "mpos", "mquat"):
            if k.get(attr) is not None and not all(math.isfinite(float(v)) for v in k.get(attr).split()):
                return "keys.xml key %s: %s is not finite" % (k.get("name"), attr)
    return ""


FAMILIES.append((0.12, replay_case))
CHECKS.update({"replay": check_replay_case, "export": check_replay_case})


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--vmsim", default=os.path.join(REPO, "build", "vmsim"), help="the vmsim binary")
    ap.add_argument("-n", "--cases", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--first", type=int, default=0, help="index of the first case")
    ap.add_argument("--only", type=int, help="run only case ONLY (reproduce a failure)")
    ap.add_argument("--timeout", type=float, default=60.0, help="seconds a case may take before it counts as a hang")
    ap.add_argument("-j", "--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--workdir", help="keep the cases here (default: a temporary directory, removed)")
    ap.add_argument("--keep", action="store_true", help="keep every case's files")
    ap.add_argument("--max-failures", type=int, default=20, help="failures printed in full")
    args = ap.parse_args()

    vmsim = os.path.abspath(args.vmsim)
    if not os.access(vmsim, os.X_OK):
        print("fuzz: %s is not an executable vmsim" % vmsim, file=sys.stderr)
        return 2
    work = os.path.abspath(args.workdir) if args.workdir else tempfile.mkdtemp(prefix="vmsim_fuzz_")
    os.makedirs(work, exist_ok=True)
    setup_workdir(work)
    corpus = Corpus()
    indices = [args.only] if args.only is not None else range(args.first, args.first + args.cases)
    os.environ.setdefault("ASAN_OPTIONS", "detect_leaks=1:abort_on_error=0")
    os.environ.setdefault("UBSAN_OPTIONS", "print_stacktrace=1")

    start = time.monotonic()
    by_kind, by_exit, failures, slowest = {}, {}, [], (0.0, None)
    exit1 = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futures = [pool.submit(run_case, corpus, args.seed, i, work, vmsim, args.timeout, args.keep) for i in indices]
        for f in concurrent.futures.as_completed(futures):
            i, kind, code, why, elapsed, argv, first = f.result()
            by_kind[kind] = by_kind.get(kind, 0) + 1
            by_exit[code] = by_exit.get(code, 0) + 1
            if code == 1:
                key = re.sub(r"\d+", "N", first)[:120]
                exit1[key] = exit1.get(key, 0) + 1
            if elapsed > slowest[0]:
                slowest = (elapsed, i)
            if why:
                failures.append((i, kind, code, why, argv, first))
    wall = time.monotonic() - start

    n = len(indices)
    print("fuzz: seed %d, %d cases (%s) in %.1f s on %d workers; slowest case %d: %.2f s"
          % (args.seed, n, ", ".join("%s %d" % kv for kv in sorted(by_kind.items())), wall, args.jobs,
             slowest[1] if slowest[1] is not None else -1, slowest[0]))
    print("fuzz: exit codes: " + ", ".join("%s: %d" % (("hang" if c == -999 else c), k) for c, k in sorted(by_exit.items())))
    if exit1:
        print("fuzz: exit-1 messages (run failed), most frequent first:")
        for msg, k in sorted(exit1.items(), key=lambda kv: -kv[1])[:10]:
            print("  %5d  %s" % (k, msg))
    failures.sort()
    for i, kind, code, why, argv, first in failures[: args.max_failures]:
        print("FAIL case %d (%s): %s\n  %s\n  exit %d: %s" % (i, kind, why, " ".join(argv), code, first))
    if len(failures) > args.max_failures:
        print("... and %d more failures" % (len(failures) - args.max_failures))
    print("fuzz: %d of %d cases failed%s" % (len(failures), n,
                                              ("; failing inputs kept in " + os.path.join(work, "failures")) if failures else ""))
    if not args.workdir and not failures and not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
