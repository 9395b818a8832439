#!/usr/bin/python3
"""Every relative link in README.md, CONTRIBUTING.md and docs/*.md names a
file that exists and, for a Markdown file, a heading it has (GitHub's
anchors: lower case, punctuation dropped, spaces as hyphens). Prints each
broken link with its file and line; exit status 1 when there is one.

Usage: scripts/check_links.py ROOT
"""
import glob
import os
import re
import sys

LINK = re.compile(r"\]\(([^)\s]+)\)")


def anchors(path):
    found = set()
    in_code = False
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("```"):
                in_code = not in_code
            elif not in_code and line.startswith("#"):
                title = line.lstrip("#").strip().lower()
                found.add(re.sub(r"[^\w\- ]", "", title).replace(" ", "-"))
    return found


def broken_links(root):
    pages = ["README.md", "CONTRIBUTING.md"] + sorted(glob.glob("docs/*.md", root_dir=root))
    out = []
    for page in pages:
        path = os.path.join(root, page)
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
        for n, line in enumerate(lines, 1):
            for m in LINK.finditer(line):
                link = m.group(1)
                if re.match(r"^[a-z]+:", link):
                    continue
                target, _, anchor = link.partition("#")
                full = os.path.normpath(os.path.join(os.path.dirname(path), target)) if target else path
                if not os.path.exists(full):
                    out.append(f"{page}:{n}: no file {link}")
                elif anchor and full.endswith(".md") and anchor not in anchors(full):
                    out.append(f"{page}:{n}: no heading #{anchor} in {os.path.relpath(full, root)}")
    return out


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    problems = broken_links(sys.argv[1])
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
