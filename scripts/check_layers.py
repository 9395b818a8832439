#!/usr/bin/python3
"""The layer rule (CONTRIBUTING.md): a module includes and links only
modules on floors below its own. Fails, naming file and line, when a
module's sources or headers include a higher floor's header (or one beside
it), or its CMakeLists.txt links such a module's target. A module may
declare more than one target (run declares itplan_run_export); each is on
its module's floor, and a target the check cannot place is a problem too,
so that none is invisible to it.

Usage: scripts/check_layers.py ROOT     check the tree at ROOT
       scripts/check_layers.py --self-test
"""
import os
import re
import sys
import tempfile

# Floor of each module, lowest first; modules on one floor never use each other.
FLOORS = {
    "core": 0, "geometry": 1, "graph": 2, "templates": 3, "scenario": 4, "search": 5,
    "schedule": 6, "baseline": 7, "execution": 7, "planner": 8, "placement": 9, "io": 10,
    "render": 11, "maps": 11, "export": 11, "run": 12, "service": 12, "cli": 13, "python": 13,
}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]itplan/(?:([a-z_]+)/|(Error)\.hpp)')
TARGET = re.compile(r"\bitplan_([a-z_]+)\b")
DECLARED = re.compile(r"\bitplan_module\(\s*([a-z_]+)")
SOURCES = (".hpp", ".cpp", ".h", ".in")


def used_module(match):
    return "core" if match.group(2) else match.group(1)


def declared_targets(root):
    """Each target itplan_module() declares (its name without itplan_), with the module whose folder declares it."""
    owner = {}
    for module in FLOORS:
        for folder, _, files in os.walk(os.path.join(root, module)):
            if "CMakeLists.txt" in files:
                with open(os.path.join(folder, "CMakeLists.txt"), encoding="utf-8") as f:
                    for name in DECLARED.findall(f.read()):
                        owner[name] = module
    return owner


def check_tree(root):
    problems = []
    owner = declared_targets(root)
    for module, floor in FLOORS.items():
        top = os.path.join(root, module)
        if not os.path.isdir(top):
            continue

        def allowed(other):
            return other == module or (other in FLOORS and FLOORS[other] < floor)

        for folder, _, files in os.walk(top):
            for name in sorted(files):
                path = os.path.join(folder, name)
                rel = os.path.relpath(path, root)
                if name.endswith(SOURCES):
                    with open(path, encoding="utf-8", errors="replace") as f:
                        for n, line in enumerate(f, 1):
                            m = INCLUDE.match(line)
                            if m and not allowed(used_module(m)):
                                problems.append(f"{rel}:{n}: {module} includes {used_module(m)}, a floor not below it")
                elif name == "CMakeLists.txt" and module not in ("cli", "python"):
                    with open(path, encoding="utf-8") as f:
                        for n, line in enumerate(f, 1):
                            code = line.split("#", 1)[0]
                            for target in TARGET.findall(code):
                                if target == "module":  # the function that declares targets
                                    continue
                                other = owner.get(target, target if target in FLOORS else None)
                                if other is None:
                                    problems.append(f"{rel}:{n}: {module} names itplan_{target}, "
                                                    "a target no module declares")
                                elif not allowed(other):
                                    named = target if target == other else f"{target} ({other}'s)"
                                    problems.append(f"{rel}:{n}: {module} links itplan_{named}, a floor not below it")
    return problems


def self_test():
    """The check finds what it is for: an upward include, a sideways one, an upward link (to a
    module's second target too), a target no module declares."""
    with tempfile.TemporaryDirectory() as root:
        def write(rel, text):
            path = os.path.join(root, rel)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w") as f:
                f.write(text)

        write("geometry/src/Clean.cpp", "#include <itplan/Error.hpp>\n#include <itplan/core/Rng.hpp>\n")
        write("render/src/Clean.cpp", "#include <itplan/io/PlanText.hpp>\n")
        assert check_tree(root) == [], check_tree(root)
        write("geometry/src/Up.cpp", "// a comment\n#include <itplan/planner/Planner.hpp>\n")
        write("maps/src/Beside.cpp", '#include "itplan/render/Picture.hpp"\n')
        write("core/CMakeLists.txt", "itplan_module(core SOURCES a.cpp PUBLIC itplan_geometry)  # itplan_run\n")
        write("run/CMakeLists.txt", "itplan_module(run SOURCES a.cpp PUBLIC itplan_io)\n"
                                    "itplan_module(run_export SOURCES b.cpp PUBLIC itplan_maps)\n")
        write("io/CMakeLists.txt", "itplan_module(io SOURCES a.cpp PUBLIC itplan_run_export itplan_nowhere)\n")
        found = check_tree(root)
        expected = [
            "core/CMakeLists.txt:1: core links itplan_geometry, a floor not below it",
            "io/CMakeLists.txt:1: io links itplan_run_export (run's), a floor not below it",
            "io/CMakeLists.txt:1: io names itplan_nowhere, a target no module declares",
            "geometry/src/Up.cpp:2: geometry includes planner, a floor not below it",
            "maps/src/Beside.cpp:1: maps includes render, a floor not below it",
        ]
        assert sorted(found) == sorted(expected), found
    print("the layer check finds an upward include, a sideways include, upward links and unknown targets")


def main():
    if sys.argv[1:] == ["--self-test"]:
        self_test()
        return 0
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    problems = check_tree(sys.argv[1])
    for p in problems:
        print(p)
    if problems:
        return 1
    print(f"{len(FLOORS)} floors: every include and link points down")
    return 0


if __name__ == "__main__":
    sys.exit(main())
