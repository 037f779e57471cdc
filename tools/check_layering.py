#!/usr/bin/env python3
"""Checks graspd's layering on a configured build tree.

Every quoted #include in the repository is mapped to the CMake target that owns
the included file, and the edge from the including file's target to it must be
  - declared: the including target links the owner directly (PUBLIC, PRIVATE or
    INTERFACE; tests, benchmarks and fuzzers may reach it through their links);
  - downward: the owner's folder lies in a lower layer of the rules in
    docs/architecture.md ("Layering rules"), or in the same folder entry, or an
    "allow A -> B" line names the pair.
The target graph of the repository's own libraries must be acyclic, and each
library must own one folder: its sources lie in that folder (or folders below
it), and no other library compiles sources in the same folder.

Inputs (both written by the configure step when asked for):
  BUILD/.cmake/api/v1/reply  CMake file API codemodel (sources per target);
  BUILD/layering/targets.dot `cmake --graphviz` (declared link edges).
When either is missing the script asks CMake for it (a re-configure of BUILD).

Usage: tools/check_layering.py [--root SOURCE_DIR] BUILD_DIR
  (exit 0 clean, 1 violations, 2 bad input; SOURCE_DIR defaults to this repository)
"""

import glob
import json
import os
import re
import subprocess
import sys
from collections import defaultdict

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# Consumers of everything: their includes are checked for direction only, and
# "declared" means reachable through their links.
TOP_LEVEL = ("tests/", "bench/", "fuzz/", "tools/", "examples/")
SOURCE_EXT = (".cc", ".cpp", ".h", ".hpp", ".inc")
INCLUDE_RE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def fail_input(message):
    print(f"check_layering: {message}", file=sys.stderr)
    sys.exit(2)


def read_rules():
    """Layers (bottom first) as lists of folder entries, and allowed pairs."""
    rules_doc = os.path.join(ROOT, "docs", "architecture.md")
    text = open(rules_doc, encoding="utf-8").read()
    m = re.search(r"^```layers\n(.*?)^```", text, re.M | re.S)
    if not m:
        fail_input(f"{rules_doc} has no ```layers block")
    layers, allowed = [], set()
    for line in m.group(1).splitlines():
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        allow = re.fullmatch(r"allow\s+(\S+)\s*->\s*(\S+)", line)
        if allow:
            allowed.add((allow.group(1), allow.group(2)))
        else:
            layers.append(line.split())
    return layers, allowed


def ensure_build_inputs(build):
    query = os.path.join(build, ".cmake", "api", "v1", "query", "codemodel-v2")
    dot = os.path.join(build, "layering", "targets.dot")
    have_reply = glob.glob(os.path.join(build, ".cmake", "api", "v1", "reply", "index-*.json"))
    if have_reply and os.path.exists(dot):
        return dot
    os.makedirs(os.path.dirname(query), exist_ok=True)
    open(query, "a").close()
    os.makedirs(os.path.dirname(dot), exist_ok=True)
    write_graphviz_options(build)
    subprocess.run(["cmake", f"--graphviz={dot}", build], check=True, stdout=subprocess.DEVNULL)
    return dot


def write_graphviz_options(build):
    # One graph file, not one per target (hundreds of files).
    with open(os.path.join(build, "CMakeGraphVizOptions.cmake"), "w") as f:
        f.write("set(GRAPHVIZ_GENERATE_PER_TARGET FALSE)\nset(GRAPHVIZ_GENERATE_DEPENDERS FALSE)\n")


def read_codemodel(build):
    build = os.path.abspath(build)
    reply = os.path.join(build, ".cmake", "api", "v1", "reply")
    index = json.load(open(sorted(glob.glob(os.path.join(reply, "index-*.json")))[-1]))
    codemodel = next(o for o in index["objects"] if o["kind"] == "codemodel")
    config = json.load(open(os.path.join(reply, codemodel["jsonFile"])))["configurations"][0]
    targets = {}
    for t in config["targets"]:
        tj = json.load(open(os.path.join(reply, t["jsonFile"])))
        sources = []
        for s in tj.get("sources", []):
            path = s["path"]
            if not os.path.isabs(path):
                path = os.path.join(ROOT, path)
            # Generated sources (unity files, protobuf) live in the build tree, which may be
            # inside the source tree: they are marked "../" like any path outside the repository.
            if path.startswith(build + os.sep) or not path.startswith(ROOT + os.sep):
                path = os.path.join("..", os.path.relpath(path, build))
            else:
                path = os.path.relpath(path, ROOT)
            sources.append(path)
        targets[tj["name"]] = {"type": tj["type"], "sources": sources}
    return targets


def read_declared_edges(dot, names):
    labels, edges = {}, defaultdict(set)
    for line in open(dot, encoding="utf-8"):
        node = re.match(r'\s*"(node\d+)" \[ label = "([^"]+)"', line)
        if node:
            labels[node.group(1)] = node.group(2)
            continue
        edge = re.match(r'\s*"(node\d+)" -> "(node\d+)"', line)
        if edge:
            a, b = labels.get(edge.group(1)), labels.get(edge.group(2))
            if a in names and b in names:
                edges[a].add(b)
    return edges


def reachable(edges, start):
    seen, stack = set(), [start]
    while stack:
        for nxt in edges.get(stack.pop(), ()):
            if nxt not in seen:
                seen.add(nxt)
                stack.append(nxt)
    return seen


def find_cycle(edges, nodes):
    state, path = {}, []

    def visit(n):
        state[n] = 1
        path.append(n)
        for m in sorted(edges.get(n, ())):
            if state.get(m) == 1:
                return path[path.index(m):] + [m]
            if m not in state:
                cycle = visit(m)
                if cycle:
                    return cycle
        state[n] = 2
        path.pop()
        return None

    for n in sorted(nodes):
        if n not in state:
            cycle = visit(n)
            if cycle:
                return cycle
    return None


def is_library(info):
    return info["type"].endswith("_LIBRARY")


def main():
    global ROOT
    args = sys.argv[1:]
    if len(args) == 3 and args[0] == "--root":
        ROOT = os.path.abspath(args[1])
        args = args[2:]
    if len(args) != 1:
        fail_input("usage: check_layering.py [--root SOURCE_DIR] BUILD_DIR")
    build = os.path.abspath(args[0])
    layers, allowed = read_rules()
    dot = ensure_build_inputs(build)
    targets = read_codemodel(build)
    edges = read_declared_edges(dot, set(targets))
    problems = []

    # Who compiles what; repository files only (generated sources live in the build tree).
    owners_of_file = defaultdict(set)
    libraries_in_folder = defaultdict(set)
    for name, info in targets.items():
        for path in info["sources"]:
            if path.startswith(".."):
                continue
            owners_of_file[path].add(name)
            if is_library(info) and not path.startswith(TOP_LEVEL):
                libraries_in_folder[os.path.dirname(path)].add(name)
    generated_owner = {}
    for name, info in targets.items():
        for path in info["sources"]:
            if path.startswith("..") and path.endswith(".pb.cc"):
                generated_owner[re.sub(r"^.*?/(graspd/v1/)", r"\1", path)[:-3] + ".h"] = name

    for folder, libs in sorted(libraries_in_folder.items()):
        if len(libs) > 1:
            problems.append(f"{folder}/: {len(libs)} libraries ({', '.join(sorted(libs))}); "
                            "one CMake target per folder")
    for name, info in sorted(targets.items()):
        if not is_library(info):
            continue
        folders = {os.path.dirname(p) for p in info["sources"]
                   if not p.startswith("..") and not p.startswith(TOP_LEVEL)}
        root = min(folders, key=len) if folders else ""
        if any(f != root and not f.startswith(root + "/") for f in folders):
            problems.append(f"{name}: sources in {len(folders)} folders ({', '.join(sorted(folders))})")

    def owner_of(path):
        """The targets owning a repository file (a source, or a header by its folder)."""
        if path in owners_of_file:
            return owners_of_file[path]
        stem = os.path.splitext(path)[0]
        for ext in (".cc", ".cpp"):
            if stem + ext in owners_of_file:
                return owners_of_file[stem + ext]
        libs = libraries_in_folder.get(os.path.dirname(path), set())
        return libs if len(libs) == 1 else set()

    def entry_of(path):
        best = None
        for rank, layer in enumerate(layers):
            for entry in layer:
                if path == entry or path.startswith(entry + "/"):
                    if best is None or len(entry) > len(best[1]):
                        best = (rank, entry)
        return best

    repo_files = subprocess.run(["git", "-C", ROOT, "ls-files"], check=True, capture_output=True,
                                text=True).stdout.split()
    for path in repo_files:
        if not path.endswith(SOURCE_EXT) or path.startswith("build"):
            continue
        text = open(os.path.join(ROOT, path), encoding="utf-8", errors="replace").read()
        includes = INCLUDE_RE.findall(text)
        if not includes:
            continue
        here = entry_of(path)
        top_level = path.startswith(TOP_LEVEL)
        my_targets = owner_of(path)
        if not my_targets and not top_level and here is not None:
            problems.append(f"{path}: no CMake target compiles it or owns its folder")
        for inc in includes:
            if inc in generated_owner:
                target_path, owners = "proto/" + inc, {generated_owner[inc]}
            elif os.path.exists(os.path.join(ROOT, inc)):
                target_path, owners = inc, owner_of(inc)
            else:
                continue  # a third-party header spelled with quotes, or a relative include
            there = entry_of(target_path)
            if here and there and here[1] != there[1]:
                downward = there[0] < here[0]
                if not downward and (here[1], there[1]) not in allowed:
                    problems.append(f"{path}: includes {inc} ({there[1]}, layer {there[0]}) "
                                    f"from {here[1]} (layer {here[0]}): not a downward edge")
            if not owners:
                if not inc.startswith(TOP_LEVEL):
                    problems.append(f"{path}: includes {inc}, which no CMake target owns")
                continue
            for mine in my_targets:
                if mine in owners:
                    continue
                declared = reachable(edges, mine) if top_level else edges.get(mine, set())
                if not owners & declared:
                    problems.append(f"{path}: includes {inc} of {'/'.join(sorted(owners))}, "
                                    f"which {mine} does not link")

    library_names = {n for n, i in targets.items() if is_library(i)}
    cycle = find_cycle({n: edges.get(n, set()) & library_names for n in library_names},
                       library_names)
    if cycle:
        problems.append("target cycle: " + " -> ".join(cycle))

    for p in sorted(set(problems)):
        print(p)
    checked = sum(1 for p in repo_files if p.endswith(SOURCE_EXT))
    print(f"check_layering: {len(set(problems))} problems in {checked} files, "
          f"{len(targets)} targets, {len(layers)} layers")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
