#!/usr/bin/python3
"""Checks every #include of gdch's sources against the architecture.

Usage: scripts/check_includes.py GRAPH [--root DIR]

GRAPH is the module graph the build writes (build/core_modules.txt, one line per core
module: "NAME: DEPENDENCIES..."), so the graph is declared once, in core/CMakeLists.txt.
The rules (docs/architecture.md):
  - the layers run app -> render -> core: core includes neither render/ nor app/ nor
    python/, render not app/ nor python/; the Python module (python/) sits beside app, over
    render and core, and includes no app/;
  - inside core, a file of module M includes only headers of M and of the modules M links,
    directly or through others; every folder of core/ is a declared module;
  - core uses no OpenGL, EGL, GLFW or ImGui header; render no GLFW header; nlohmann-json
    appears only in core/io/, pugixml only in core/data/ and core/io/.
Prints one line per violation (FILE:LINE: message) and exits 1 when there is any, 0 when
there is none, 2 on bad usage or an unreadable graph.
"""

import argparse
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
SOURCE_SUFFIXES = (".h", ".hpp", ".cpp", ".cc")
GL_HEADERS = ("GL/", "EGL/", "GLFW/", "imgui", "glad/")


def read_graph(path):
    """Returns {module: set of direct dependencies}; raises ValueError with a location."""
    graph = {}
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            name, sep, deps = line.partition(":")
            if not sep or not name.strip():
                raise ValueError(f"{path}:{number}: expected 'NAME: DEPENDENCIES', got {line!r}")
            graph[name.strip()] = set(deps.split())
    for name, deps in graph.items():
        for d in deps:
            if d not in graph:
                raise ValueError(f"{path}: module {name} depends on undeclared module {d}")
    return graph


def closure(graph, module):
    """The modules `module` may include: itself and everything it links, transitively."""
    seen, todo = {module}, [module]
    while todo:
        for d in graph[todo.pop()]:
            if d not in seen:
                seen.add(d)
                todo.append(d)
    return seen


def sources(root, top):
    for folder, _, files in os.walk(os.path.join(root, top)):
        for name in sorted(files):
            if name.endswith(SOURCE_SUFFIXES):
                yield os.path.relpath(os.path.join(folder, name), root)


def check_file(path, text, graph, layer, module):
    """Yields (line, message) for each include `path` (of `layer`, core `module`) may not make."""
    for number, line in enumerate(text.splitlines(), 1):
        m = INCLUDE.match(line)
        if not m:
            continue
        quote, target = m.groups()
        if quote == '"':
            head = target.split("/")[0]
            if head == "app" and layer != "app":
                yield number, f"{layer}/ may not include app/ ({target}); the layers run app -> render -> core"
            elif head == "python" and layer in ("core", "render"):
                yield number, f"{layer}/ may not include python/ ({target}); the Python module sits over render and core"
            elif head == "render" and layer == "core":
                yield number, f"core/ may not include render/ ({target}); the layers run app -> render -> core"
            elif head == "core" and layer == "core":
                parts = target.split("/")
                other = parts[1] if len(parts) > 2 else None
                if other not in graph:
                    yield number, f"{target} is not in a declared core module (core/CMakeLists.txt)"
                elif other not in closure(graph, module):
                    yield number, (f"module {module} may not include {target}: {module} does not link "
                                   f"{other} (declared: {module} -> {' '.join(sorted(graph[module])) or 'nothing'})")
        else:
            if layer == "core" and target.startswith(GL_HEADERS):
                yield number, f"core/ uses no OpenGL, EGL, GLFW or ImGui header (<{target}>)"
            if layer in ("render", "python") and target.startswith("GLFW/"):
                yield number, f"{layer}/ never touches GLFW (<{target}>)"
            if target.startswith("nlohmann/") and not (layer == "core" and module == "io"):
                yield number, f"nlohmann-json is used only in core/io/ (<{target}>)"
            if target.startswith("pugixml") and not (layer == "core" and module in ("data", "io")):
                yield number, f"pugixml is used only in core/data/ and core/io/ (<{target}>)"


def main():
    parser = argparse.ArgumentParser(description="Checks #includes against gdch's module graph.")
    parser.add_argument("graph", help="the module graph the build writes (build/core_modules.txt)")
    parser.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."),
                        help="the source tree to check (default: this checkout)")
    args = parser.parse_args()
    try:
        graph = read_graph(args.graph)
    except (OSError, ValueError) as e:
        print(f"check_includes: {e}", file=sys.stderr)
        return 2

    problems = 0
    checked = 0
    core_dir = os.path.join(args.root, "core")
    for folder in sorted(os.listdir(core_dir)) if os.path.isdir(core_dir) else []:
        if os.path.isdir(os.path.join(core_dir, folder)) and folder not in graph:
            print(f"core/{folder}: a folder of core that is not a declared module (core/CMakeLists.txt)")
            problems += 1
    for layer in ("core", "render", "app", "python"):
        for path in sources(args.root, layer):
            parts = path.split(os.sep)
            module = parts[1] if layer == "core" and len(parts) > 2 else None
            if layer == "core" and module not in graph:
                continue  # reported above as an undeclared folder
            with open(os.path.join(args.root, path), encoding="utf-8") as f:
                text = f.read()
            checked += 1
            for number, message in check_file(path, text, graph, layer, module):
                print(f"{path}:{number}: {message}")
                problems += 1
    if checked == 0:
        print(f"check_includes: no sources under {args.root}", file=sys.stderr)
        return 2
    print(f"check_includes: {checked} files, {problems} violation(s)", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
