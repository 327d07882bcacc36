#!/usr/bin/python3
"""Keeps the house (docs/architecture.md): reads every #include of the product
sources and fails, naming the file and line, where one breaks a rule.

  1. core/ includes nothing of ui/ or editor/, and no ImGui, GLFW or GL.
  2. The core rooms point down: library > formats > render > shading > model;
     a room includes only its own room and the rooms below it.
  3. editor/session/ includes no ImGui and no GL (nor GLFW), directly or
     through the repository's own headers.
  4. ui/ includes no editor/ header, and no GLFW or GL (those live at the edge,
     in the editor's top level).
  5. Each third-party library has one door: OpenImageIO, nlohmann/json,
     tinygltf, tinyobjloader and libpng are each included by one file, a .cpp
     (tinygltf: one private header that only the gltf_*.cpp files of
     core/formats include; nlohmann/json: preset_io.cpp and json_text.cpp,
     both in core/formats), and by no other header.

Tests, benchmarks and fuzz targets are outside the house: a test parses JSON
with nlohmann/json to check our output independently, the llvmpipe reference
talks to GL. They are not read.

Usage: check_includes.py [REPOSITORY_ROOT]  (default: two folders up from here)
"""
import os
import re
import sys

ROOT = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
SOURCE_DIRS = ["core", "ui", "editor", "python"]
SOURCE_EXTENSIONS = (".h", ".hpp", ".cpp", ".cc", ".c")
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')

# Lower rank = lower room. A room may include its own rank or lower.
CORE_ROOMS = {"model": 0, "shading": 1, "render": 2, "formats": 3, "library": 4}

# ImGui (and its backends), GLFW and OpenGL, by the header names they use.
GUI_HEADER = re.compile(r"^(imgui[^/]*\.h|backends/|GLFW/|GL/|glad/|epoxy/|OpenGL/)")
PLATFORM_HEADER = re.compile(r"^(GLFW/|GL/|glad/|epoxy/|OpenGL/)")

# Each library: the pattern of its headers and the one file that may include them.
DOORS = {
    # OpenImageIO's door is the module the core loads on first use (docs/startup.md).
    "OpenImageIO": (re.compile(r"^OpenImageIO/"), {"core/formats/oiio/oiio_module.cpp"}),
    "nlohmann/json": (re.compile(r"^nlohmann/"), {"core/formats/preset_io_json.h"}),
    "tinygltf": (re.compile(r"^tiny_gltf\.h$"), {"core/formats/gltf_tinygltf.h"}),
    "tinyobjloader": (re.compile(r"^tiny_obj_loader\.h$"), {"core/formats/mtl_io.cpp"}),
    "libpng": (re.compile(r"^png\.h$"), {"core/formats/png_io.cpp"}),
}
# tinygltf's and nlohmann/json's doors are private headers, so that the glTF
# and preset code can be split by concern; these, and only these, may open them.
PRIVATE_HEADERS = {
    "core/formats/gltf_tinygltf.h": re.compile(r"^core/formats/gltf_[a-z_]+\.cpp$"),
    "core/formats/preset_io_json.h": re.compile(r"^core/formats/(preset_io|preset_io_read|preset_io_write|preset_overrides|json_text)\.cpp$"),
}

# Where the tree breaks a rule today. Each entry is (file, included header,
# why it is tolerated); the check fails on any break not listed here AND on any
# entry that no longer matches a break, so this list can only shrink.
ALLOWED = [
    # The shortcut table names keys by GLFW's key codes; ImGuiKey_ codes would
    # keep GLFW at the editor's edge.
    ("ui/shortcuts.cpp", "GLFW/glfw3.h", "ui includes GLFW"),
]


def relative(path):
    return os.path.relpath(path, ROOT).replace(os.sep, "/")


def sources():
    for top in SOURCE_DIRS:
        for folder, dirs, files in os.walk(os.path.join(ROOT, top)):
            dirs[:] = sorted(d for d in dirs if d not in ("node_modules", "build"))
            for name in sorted(files):
                if name.endswith(SOURCE_EXTENSIONS):
                    yield relative(os.path.join(folder, name))


def includes_of(path):
    """(line number, '<' or '"', header) of each #include of `path`."""
    found = []
    with open(os.path.join(ROOT, path), encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, 1):
            m = INCLUDE.match(line)
            if m:
                found.append((number, m.group(1), m.group(2)))
    return found


def room_of(path):
    parts = path.split("/")
    if parts[0] == "core" and len(parts) > 2 and parts[1] in CORE_ROOMS:
        return parts[1]
    return None


def main():
    files = list(sources())
    table = {path: includes_of(path) for path in files}
    breaks = []  # (file, line, header, header as written, message)

    def gui_through(header, seen):
        """The chain by which a repository header reaches ImGui or GL, or None."""
        if header in seen or header not in table:
            return None
        seen.add(header)
        for _, _, h in table[header]:
            if GUI_HEADER.match(h):
                return [header, h]
            chain = gui_through(h, seen)
            if chain:
                return [header] + chain
        return None

    for path in files:
        top = path.split("/")[0]
        room = room_of(path)
        for line, quote, header in table[path]:
            def fail(message):
                shown = '"%s"' % header if quote == '"' else "<%s>" % header
                breaks.append((path, line, header, shown, message))

            if top == "core":
                if header.startswith(("ui/", "editor/")):
                    fail("core/ includes " + header.split("/")[0] + "/ (arrows point down)")
                if GUI_HEADER.match(header):
                    fail("core/ includes ImGui, GLFW or GL")
                target = header.split("/")
                if room and target[0] == "core" and len(target) > 2 and target[1] in CORE_ROOMS:
                    if CORE_ROOMS[target[1]] > CORE_ROOMS[room]:
                        fail("core/%s includes core/%s, a room above it (library > formats > render > shading > model)"
                             % (room, target[1]))
            if path.startswith("editor/session/"):
                if GUI_HEADER.match(header):
                    fail("editor/session/ includes ImGui, GLFW or GL")
                else:
                    chain = gui_through(header, set())
                    if chain:
                        fail("editor/session/ reaches ImGui, GLFW or GL through " + " -> ".join(chain))
            if top == "ui":
                if header.startswith("editor/"):
                    fail("ui/ includes editor/ (ui uses core only)")
                if PLATFORM_HEADER.match(header):
                    fail("ui/ includes a platform header (GLFW and GL live in the editor's top level)")
            for library, (pattern, doors) in DOORS.items():
                if pattern.match(header) and path not in doors:
                    door = ", ".join(sorted(doors)) or "none"
                    fail("%s is included outside its one door (%s)" % (library, door))
            for private, openers in PRIVATE_HEADERS.items():
                if header == private and not openers.match(path):
                    fail("%s is the glTF files' private door; only core/formats/gltf_*.cpp include it" % private)
        for library, (pattern, doors) in DOORS.items():
            if path in doors and path.endswith((".h", ".hpp")) and path not in PRIVATE_HEADERS:
                breaks.append((path, 0, library, library, "a door must be a .cpp (headers speak our own types)"))

    allowed = {(f, h) for f, h, _ in ALLOWED}
    used = set()
    status = 0
    for path, line, header, shown, message in breaks:
        if (path, header) in allowed:
            used.add((path, header))
            continue
        print("%s:%d: #include %s: %s" % (path, line, shown, message))
        status = 1
    for path, header, why in ALLOWED:
        if (path, header) not in used:
            print("tests/architecture/check_includes.py: the allowed break %s -> %s (%s) is gone: "
                  "remove it from ALLOWED" % (path, header, why))
            status = 1
    if status == 0:
        print("check_includes: %d files, %d includes, every rule kept (%d allowed breaks listed)"
              % (len(files), sum(len(v) for v in table.values()), len(ALLOWED)))
    return status


if __name__ == "__main__":
    sys.exit(main())
