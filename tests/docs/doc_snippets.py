#!/usr/bin/env python3
"""Writes the C++ snippets of the README and docs/ as one source file, so
that the build compiles every one of them against the library's headers.

usage: doc_snippets.py PROJECT_DIR OUT.cpp

Each ```cpp block becomes a function of its own: its #include lines go to
the top of the file, the rest is the function's body. The names the
snippets use without making them (a scenario built in code, a planner from
the snippet before, a vertex) are the function's parameters or declared
below, so each block must compile as written.
"""
import pathlib
import re
import sys

PRELUDE = """// Written by tests/docs/doc_snippets.py from the README and docs/: do not edit.
#include <itplan/graph/Roadmap.hpp>
#include <itplan/planner/Planner.hpp>

#include <utility>
#include <vector>

namespace {

// What the snippets take as given.
itplan::scenario::Scenario canal();

}  // namespace
"""


def snippets(root):
    for doc in [root / "README.md", *sorted((root / "docs").glob("*.md"))]:
        lines = doc.read_text().splitlines()
        inside, start, block = False, 0, []
        for number, line in enumerate(lines, 1):
            if line.strip() == "```cpp":
                inside, start, block = True, number, []
            elif inside and line.strip() == "```":
                inside = False
                yield doc.relative_to(root), start, block
            elif inside:
                block.append(line)


def main():
    root, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    includes, bodies = [], []
    for n, (doc, line, block) in enumerate(snippets(root)):
        body = []
        for text in block:
            if re.match(r"\s*#\s*include\b", text):
                includes.append(text.split("//")[0].strip())
            else:
                body.append(text)
        name = f"snippet_{n}"
        code = "\n".join(body)
        # A planner from the snippet before and a vertex, unless the snippet makes them.
        given = []
        if re.search(r"\bplanner\b", code) and not re.search(r"Planner\s+planner\b", code):
            given.append("itplan::planner::Planner& planner")
        if re.search(r"\bsource\b", code):
            given.append("itplan::graph::VertexId source")
        bodies.append(f"// {doc}, line {line}\n"
                      f"[[maybe_unused]] void {name}({', '.join(given)}) {{\n"
                      f"#line {line + 1 + len(block) - len(body)} \"{doc}\"\n" + "\n".join(body) + "\n}\n")
    if not bodies:
        sys.exit("no ```cpp snippet found under " + str(root))
    text = PRELUDE + "\n".join(dict.fromkeys(includes)) + "\n\nnamespace {\n\n" + "\n".join(bodies) + \
        "\n}  // namespace\n"
    if not out.exists() or out.read_text() != text:
        out.write_text(text)


if __name__ == "__main__":
    main()
