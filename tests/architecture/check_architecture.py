#!/usr/bin/env python3
"""Checks that the project's dependency arrows go one way.

Reads the build's CMake file-API code model (every target, its sources and its direct link
dependencies) and each library's #include lines, and fails on any arrow that
tests/architecture/allowed_deps.txt does not allow:
  - a target depends (links) on a project target not in its allowed list;
  - a source or header of a target includes a header owned by a target not in its list;
  - an executable's whole link closure holds a target it must never link ("forbid" lines);
  - a non-test target of the build is not in the list (every new library is placed on purpose).

Usage: check_architecture.py BUILD_DIR SOURCE_DIR [--allowed FILE] [--drop TARGET:DEP]
  --drop TARGET:DEP  checks the checker: takes that arrow out of the allowed list and succeeds
                     only if both the link and an include along it are then reported.
"""
import json
import os
import re
import subprocess
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def fail(msg):
    print(f"architecture: {msg}", file=sys.stderr)
    sys.exit(2)


def read_allowed(path):
    """TARGET: DEPS / forbid TARGET: DEPS / owner HEADER: TARGET; indented lines continue."""
    entries = []
    with open(path) as f:
        for n, raw in enumerate(f, 1):
            line = raw.split("#", 1)[0].rstrip()
            if not line.strip():
                continue
            if line[0].isspace():
                if not entries:
                    fail(f"{path}:{n}: a continuation line with nothing to continue")
                entries[-1][2].extend(line.split())
                continue
            head, sep, tail = line.partition(":")
            if not sep:
                fail(f"{path}:{n}: expected 'TARGET: DEPS', 'forbid TARGET: DEPS' or "
                     f"'owner HEADER: TARGET', got {line.strip()!r}")
            entries.append((n, head.split(), tail.split()))
    allowed, forbid, owners = {}, {}, {}
    for n, words, deps in entries:
        if len(words) == 1:
            if words[0] in allowed:
                fail(f"{path}:{n}: {words[0]} listed twice")
            allowed[words[0]] = set(deps)
        elif len(words) == 2 and words[0] == "forbid":
            forbid[words[1]] = set(deps)
        elif len(words) == 2 and words[0] == "owner" and len(deps) == 1:
            owners[words[1]] = deps[0]
        else:
            fail(f"{path}:{n}: cannot read {' '.join(words)!r}")
    return allowed, forbid, owners


def read_codemodel(build):
    reply = os.path.join(build, ".cmake", "api", "v1", "reply")
    if not os.path.isdir(reply):
        # CMake answers a query that existed before it configured; the top CMakeLists.txt writes
        # one, so one more configure of the same tree answers it.
        query = os.path.join(build, ".cmake", "api", "v1", "query")
        os.makedirs(query, exist_ok=True)
        open(os.path.join(query, "codemodel-v2"), "a").close()
        subprocess.run([os.environ.get("CMAKE", "cmake"), build], check=True,
                       stdout=subprocess.DEVNULL)
    if not os.path.isdir(reply):
        fail(f"{reply}: no CMake file-API reply after configuring {build}")
    index = sorted(f for f in os.listdir(reply) if f.startswith("index-"))
    if not index:
        fail(f"{reply}: no index file")
    with open(os.path.join(reply, index[-1])) as f:
        idx = json.load(f)
    model = None
    for obj in idx["objects"]:
        if obj["kind"] == "codemodel":
            with open(os.path.join(reply, obj["jsonFile"])) as f:
                model = json.load(f)
    if model is None:
        fail(f"{reply}: no codemodel in the reply")
    config = model["configurations"][0]
    targets = {}
    for ref in config["targets"]:
        with open(os.path.join(reply, ref["jsonFile"])) as f:
            targets[ref["id"]] = json.load(f)
    by_name = {}
    for t in targets.values():
        deps = {targets[d["id"]]["name"] for d in t.get("dependencies", []) if d["id"] in targets}
        sources = [s["path"] for s in t.get("sources", [])]
        includes = []
        for group in t.get("compileGroups", []):
            for inc in group.get("includes", []):
                if inc["path"] not in includes:
                    includes.append(inc["path"])
        by_name[t["name"]] = {"type": t["type"], "deps": deps, "sources": sources,
                              "includes": includes}
    return by_name


def main():
    import argparse
    ap = argparse.ArgumentParser(description="dependency arrows go one way")
    ap.add_argument("build")
    ap.add_argument("source")
    ap.add_argument("--allowed")
    ap.add_argument("--drop", help="TARGET:DEP, an arrow to take out (self-test)")
    args = ap.parse_args()
    build, root = args.build, os.path.abspath(args.source)
    allowed_path = args.allowed or os.path.join(root, "tests", "architecture", "allowed_deps.txt")
    allowed, forbid, owners = read_allowed(allowed_path)
    drop = None
    if args.drop:
        drop = tuple(args.drop.split(":", 1))
        if len(drop) != 2 or drop[1] not in allowed.get(drop[0], ()):
            fail(f"--drop {args.drop}: not an allowed arrow of {allowed_path}")
        allowed[drop[0]].discard(drop[1])
    targets = read_codemodel(build)

    def checked(name):
        t = targets[name]
        if t["type"] not in ("STATIC_LIBRARY", "SHARED_LIBRARY", "OBJECT_LIBRARY",
                             "INTERFACE_LIBRARY", "EXECUTABLE"):
            return False
        return not name.startswith(("test_", "fuzz_")) and not name.endswith("_fuzz")

    errors = []
    for name in sorted(targets):
        if checked(name) and name not in allowed:
            errors.append(f"{name}: not in {os.path.relpath(allowed_path, root)} "
                          "(say which targets it may depend on)")
    for name in sorted(allowed):
        if name not in targets:
            errors.append(f"{name}: listed in {os.path.relpath(allowed_path, root)} "
                          "but not a target of the build")

    project = set(allowed)
    # Link arrows: direct dependencies.
    for name in sorted(allowed):
        if name not in targets:
            continue
        for dep in sorted(targets[name]["deps"] & project - allowed[name] - {name}):
            errors.append(f"{name} links {dep}: not an allowed arrow")

    # Link closures of executables.
    def closure(name, seen=None):
        seen = set() if seen is None else seen
        for dep in targets.get(name, {}).get("deps", ()):
            if dep not in seen:
                seen.add(dep)
                closure(dep, seen)
        return seen

    for name, banned in sorted(forbid.items()):
        if name not in targets:
            errors.append(f"forbid {name}: not a target of the build")
            continue
        for dep in sorted(closure(name) & banned):
            errors.append(f"{name} links {dep} (through its dependencies): forbidden")

    # Header owners: foo.h belongs to the target that compiles the foo.cpp beside its include
    # directory (X/include/convoy/*/foo.h <-> X/src/foo.cpp); a header-only one to the one target
    # compiling sources of X/src, or as an "owner" line says.
    owner = {}
    dir_targets = {}
    for name in allowed:
        for src in targets.get(name, {}).get("sources", ()):
            path = os.path.normpath(os.path.join(root, src))
            parts = path.split(os.sep)
            if "src" not in parts or not path.endswith(".cpp"):
                continue
            base = os.sep.join(parts[:len(parts) - 1 - parts[::-1].index("src")])
            dir_targets.setdefault(base, set()).add(name)
            stem = os.path.splitext(os.path.basename(path))[0]
            inc = os.path.join(base, "include")
            for dirpath, _, files in os.walk(inc):
                if stem + ".h" in files:
                    owner[os.path.relpath(os.path.join(dirpath, stem + ".h"), inc)] = name
    for base, names in dir_targets.items():
        inc = os.path.join(base, "include")
        for dirpath, _, files in os.walk(inc):
            for f in files:
                rel = os.path.relpath(os.path.join(dirpath, f), inc)
                if rel in owner or not f.endswith(".h"):
                    continue
                if rel in owners:
                    owner[rel] = owners[rel]
                elif len(names) == 1:
                    owner[rel] = next(iter(names))
                else:
                    errors.append(f"{os.path.relpath(os.path.join(inc, rel), root)}: header-only "
                                  f"in a directory of {sorted(names)}: give it an owner line")

    build_abs = os.path.abspath(build)
    generated = {os.path.join(build_abs, "generated", "idl"): "convoy_idl",
                 os.path.join(build_abs, "idl"): "convoy_proto"}

    def header_owner(name, inc, src):
        """The target owning the header `inc` as `name` compiling `src` would find it."""
        for d in [os.path.dirname(src)] + targets[name]["includes"]:
            path = os.path.normpath(os.path.join(d, inc))
            if not os.path.isfile(path):
                continue
            d = os.path.normpath(d)
            if d in generated:
                return generated[d]
            if inc in owner and d.endswith(os.sep + "include"):
                return owner[inc]
            return None  # the target's own generated code, or a header beside the source
        # Not on its include path (it would not compile either): still a wrong-way arrow.
        return owner.get(inc)

    # Include arrows: every project source and header of each library and executable.
    files_of = {}
    for name in allowed:
        for src in targets.get(name, {}).get("sources", ()):
            path = os.path.normpath(os.path.join(root, src))
            if (path.startswith(root + os.sep) and not path.startswith(build_abs + os.sep)
                    and os.path.exists(path)):
                files_of.setdefault(name, set()).add(path)
    for inc, name in owner.items():
        for base in dir_targets:
            path = os.path.join(base, "include", inc)
            if os.path.exists(path):
                files_of.setdefault(name, set()).add(path)
    for name, files in sorted(files_of.items()):
        for path in sorted(files):
            with open(path, errors="replace") as f:
                text = f.read()
            for m in INCLUDE.finditer(text):
                dep = header_owner(name, m.group(1), path)
                if dep is None or dep == name or dep in allowed[name]:
                    continue
                line = text.count("\n", 0, m.start()) + 1
                errors.append(f"{os.path.relpath(path, root)}:{line}: includes \"{m.group(1)}\" "
                              f"of {dep}, but {name} may not depend on it")

    if drop:
        link = any(e.startswith(f"{drop[0]} links {drop[1]}:") for e in errors)
        inc = any(f"of {drop[1]}, but {drop[0]} may not" in e for e in errors)
        for e in errors:
            print(f"architecture (expected): {e}")
        if link and inc:
            print(f"architecture: taking out {drop[0]} -> {drop[1]} is caught (link and include)")
            return 0
        print(f"architecture: taking out {drop[0]} -> {drop[1]} was not caught "
              f"(link reported: {link}, include reported: {inc})", file=sys.stderr)
        return 1
    for e in errors:
        print(f"architecture: {e}", file=sys.stderr)
    if errors:
        print(f"architecture: {len(errors)} wrong-way arrow(s)", file=sys.stderr)
        return 1
    n_inc = sum(len(v) for v in files_of.values())
    print(f"architecture: {len(allowed)} targets, {n_inc} files checked, every arrow allowed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
