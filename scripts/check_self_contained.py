"""Fails when something the tests, claims, fuzz replays, CI or the README's commands run reads
outside the clone (ctest `clone.self_contained`). A user's clone has nothing beside it: what
they need is in data/ (data/hexme/README.md). Scans the sources and build files of what ctest
and `hexable verify` run, the scripts the README names and the README's command lines for
paths into a folder beside the checkout (a parent-relative path to the development machine's
shared material, or its absolute path) or above the data folder, by the pattern OUTSIDE below,
and prints each hit as FILE:LINE.

Usage: check_self_contained.py SOURCE_DIR
"""
import os
import re
import sys

FOLDERS = ("tests", "proofs", "fuzz", "tools", "enumerate", "core", "workflow", ".ci")
FILES = ("CMakeLists.txt", "scripts/test.sh", "scripts/verify.sh", "scripts/build.sh", "scripts/install-deps.sh",
         "scripts/fresh-seeds.sh", "scripts/fuzz.sh", "scripts/sanitize.sh", "scripts/build-sanitized.sh")
SUFFIXES = (".cpp", ".h", ".txt", ".py", ".sh", ".yaml", "Snakefile", "run")
OUTSIDE = re.compile(r"\.\./shared|/work/shared|HEXABLE_DATA_DIR\s*\"/\.\.|\.\./\.\./")
THIS = os.path.join("scripts", "check_self_contained.py")


def readme_commands(path):
    """The lines of the README's ```sh blocks, with their line numbers."""
    inside = False
    for n, line in enumerate(open(path, encoding="utf-8"), 1):
        if line.startswith("```"):
            inside = line.strip() == "```sh"
            continue
        if inside:
            yield n, line


def sources(root):
    for f in FILES:
        yield f
    for folder in FOLDERS:
        for d, _, names in os.walk(os.path.join(root, folder)):
            for name in names:
                if name.endswith(SUFFIXES):
                    yield os.path.relpath(os.path.join(d, name), root)


def main(argv):
    root = argv[0]
    hits = []
    for rel in sources(root):
        path = os.path.join(root, rel)
        if rel == THIS or not os.path.isfile(path):
            continue
        for n, line in enumerate(open(path, encoding="utf-8", errors="replace"), 1):
            if OUTSIDE.search(line):
                hits.append("%s:%d: %s" % (rel, n, line.strip()))
    for n, line in readme_commands(os.path.join(root, "README.md")):
        if OUTSIDE.search(line):
            hits.append("README.md:%d: %s" % (n, line.strip()))
    for h in hits:
        print(h)
    if hits:
        print("check_self_contained: %d paths outside the clone; copy what is needed into data/" % len(hits))
        return 1
    print("check_self_contained: nothing reads outside the clone")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
