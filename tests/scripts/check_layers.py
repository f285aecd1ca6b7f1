#!/usr/bin/env python3
"""Holds app/ to the layer table of docs/architecture.md.

For each row of the table (folder, CMake target, what, links):
  - the folder's CMakeLists.txt defines that target, and links no app/ target outside the row's "links";
  - every #include "app/..." of the folder's files names its own folder or a folder whose target the row links,
    directly or through the rows it links;
  - no CMakeLists.txt names a source file outside its own folder ("../").
Every folder of app/ that holds sources has a row. Prints one line per breach and exits 1; 0 when all hold.
Usage: check_layers.py REPO
"""
import pathlib
import re
import sys

repo = pathlib.Path(sys.argv[1])
table = (repo / "docs/architecture.md").read_text()
rows = {}  # folder -> (target, linked targets)
for line in table.splitlines():
    cells = [c.strip() for c in line.strip().strip("|").split("|")]
    if len(cells) != 4 or not cells[0].startswith("`app/") or not cells[0].endswith("/`"):
        continue
    folder = cells[0].strip("`").rstrip("/")
    target = cells[1].strip("`")
    links = set(re.findall(r"`([a-z_]+)`", cells[3]))
    rows[folder] = (target, links)

breaches = []
if len(rows) < 5:
    breaches.append("docs/architecture.md: found %d app/ rows in the layer table, expected one per folder" % len(rows))
target_folder = {target: folder for folder, (target, _) in rows.items()}


def reachable(folder):
    seen, todo = set(), [folder]
    while todo:
        f = todo.pop()
        if f in seen:
            continue
        seen.add(f)
        todo += [target_folder[t] for t in rows[f][1] if t in target_folder]
    return seen


def folder_of(path):  # the deepest table folder holding path, e.g. app/viewer/models for its files
    parts = pathlib.PurePosixPath(path).parts
    for n in range(len(parts) - 1, 1, -1):
        candidate = "/".join(parts[:n])
        if candidate in rows:
            return candidate
    return None


for source in sorted((repo / "app").rglob("*")):
    if source.suffix not in (".h", ".cpp"):
        continue
    rel = source.relative_to(repo).as_posix()
    if rel == "app/main.cpp":
        continue
    folder = folder_of(rel)
    if folder is None:
        breaches.append("%s: its folder has no row in docs/architecture.md" % rel)
        continue
    allowed = reachable(folder)
    for number, line in enumerate(source.read_text().splitlines(), 1):
        match = re.match(r'\s*#\s*include\s+"(app/[^"]+)"', line)
        if match and folder_of(match.group(1)) not in allowed:
            breaches.append("%s:%d: includes %s, a layer %s does not link" % (rel, number, match.group(1), rows[folder][0]))

app_targets = set(target_folder)
for folder, (target, links) in rows.items():
    cmake = repo / folder / "CMakeLists.txt"
    if not cmake.exists():
        breaches.append("%s: no CMakeLists.txt for %s" % (folder, target))
        continue
    text = cmake.read_text()
    text = re.sub(r"#.*", "", text)
    if not re.search(r"(add_library|pybind11_add_module)\(\s*%s\b" % target, text):
        breaches.append("%s/CMakeLists.txt: does not define %s" % (folder, target))
    for call in re.finditer(r"target_link_libraries\(\s*(\w+)([^)]*)\)", text):
        linked = set(call.group(2).split()) & app_targets
        for extra in sorted(linked - links - {target}):  # a folder's second target may build on its first
            breaches.append("%s/CMakeLists.txt: %s links %s, which docs/architecture.md does not list" % (folder, call.group(1), extra))
    if "../" in text:
        breaches.append("%s/CMakeLists.txt: names a file outside its folder" % folder)

for breach in breaches:
    print("layers: " + breach)
if not breaches:
    print("layers: %d app/ layers hold to docs/architecture.md" % len(rows))
sys.exit(1 if breaches else 0)
