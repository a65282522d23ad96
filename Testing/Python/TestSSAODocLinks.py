# SPDX-License-Identifier: BSD-3-Clause
"""Every relative link of the project's Markdown documents leads somewhere.

Usage: TestSSAODocLinks.py <source dir>

Reads every *.md file of the source tree (not build trees, not hidden folders), and for each
inline link or image whose target is not a URL checks that the file exists and, for a
`#fragment`, that the document has a heading with that GitHub anchor; and that docs/index.md
links every document in docs/. A test that finds no link at all fails too (the parser would
be broken).
"""
import os
import re
import sys

LINK = re.compile(r"!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
HEADING = re.compile(r"^#{1,6}\s+(.*?)\s*#*\s*$")
FENCE = re.compile(r"^\s*(```|~~~)")


def markdown_files(root):
    for folder, dirs, files in os.walk(root):
        dirs[:] = sorted(d for d in dirs if not d.startswith(".") and not d.startswith("build"))
        for name in sorted(files):
            if name.endswith(".md"):
                yield os.path.join(folder, name)


def prose_lines(path, keep_code=False):
    """The lines outside fenced code blocks, with inline code removed unless keep_code."""
    fenced = False
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            if FENCE.match(line):
                fenced = not fenced
                continue
            if not fenced:
                yield number, line if keep_code else re.sub(r"`[^`]*`", "", line)


def anchor(heading):
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"`|\*|_(?=\W)|(?<=\W)_", "", heading).strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(path, cache={}):
    if path not in cache:
        found, seen = set(), {}
        for _, line in prose_lines(path, keep_code=True):
            m = HEADING.match(line)
            if m:
                a = anchor(m.group(1))
                n = seen.get(a, 0)
                seen[a] = n + 1
                found.add(a if n == 0 else f"{a}-{n}")
        cache[path] = found
    return cache[path]


def main(root):
    root = os.path.abspath(root)
    broken, count, linked = [], 0, set()
    for doc in markdown_files(root):
        for number, line in prose_lines(doc):
            for target in LINK.findall(line):
                if re.match(r"^[a-z][a-z0-9+.-]*:", target):  # http:, https:, mailto:
                    continue
                count += 1
                file_part, _, fragment = target.partition("#")
                path = os.path.normpath(os.path.join(os.path.dirname(doc), file_part)) if file_part else doc
                where = f"{os.path.relpath(doc, root)}:{number}: {target}"
                if os.path.relpath(doc, root) == os.path.join("docs", "index.md"):
                    linked.add(path)
                if not os.path.exists(path):
                    broken.append(f"{where} (no such file)")
                elif fragment and path.endswith(".md") and fragment not in anchors(path):
                    broken.append(f"{where} (no heading with that anchor)")
    docs = os.path.join(root, "docs")
    for doc in markdown_files(docs):
        if doc != os.path.join(docs, "index.md") and doc not in linked:
            broken.append(f"{os.path.relpath(doc, root)} (not listed in docs/index.md)")
    print(f"{count} relative links checked")
    for b in broken:
        print("broken link:", b)
    if count == 0:
        print("error: no link found: the parser is broken")
        return 1
    return 1 if broken else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
