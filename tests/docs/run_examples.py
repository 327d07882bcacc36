#!/usr/bin/python3
"""Runs every shell example of README.md and docs/*.md against an installed prefix.

Usage: run_examples.py SOURCE_DIR BUILD_DIR SCRATCH

The build is installed with `cmake --install` into SCRATCH/prefix; each document
then runs in a scratch folder of its own, with that prefix's bin/ first on PATH
and a home of its own (no user presets, no settings), so an example can only use
what ships. Within a document the examples run in order, in one folder, so a
later one may read what an earlier one wrote, as a reader following the page does.

What counts as an example:
- a ```sh block: every line is a command that must exit 0; a line ending in
  `# exit N` must exit N; a line ending in `\\` continues on the next; comment
  lines and blank lines are skipped;
- a ```console block: lines starting with `$ ` are commands, and the lines up to
  the next command are its expected standard output, compared exactly, except
  that a line `...` stands for any number of lines;
- ```text blocks are not run: commands for a cluster or a build tree, shown as
  they would be typed there (docs/python.md's are exercised by tests/python);
- set-up commands (`make ...`) are what CI itself runs, and `sudo ...` changes the
  machine, so neither is run here.
"""
import os
import re
import shutil
import subprocess
import sys

FENCE = re.compile(r"^```(\w*)\s*$")
EXIT = re.compile(r"#\s*exit\s+(\d+)\s*$")
TIMEOUT_S = 300  # a generous cap against a hang, not a verdict on speed


def blocks(path):
    """(language, first line number, lines) of every fenced block of a Markdown file."""
    found, language, start, lines = [], None, 0, []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.rstrip("\n")
            match = FENCE.match(line)
            if match and language is None:
                language, start, lines = match.group(1), number + 1, []
            elif line.startswith("```") and language is not None:
                found.append((language, start, lines))
                language = None
            elif language is not None:
                lines.append(line)
    return found


def commands_of_sh(start, lines):
    """(line number, command, expected exit code) of a ```sh block."""
    out, pending, pending_line = [], "", 0
    for offset, line in enumerate(lines):
        stripped = line.strip()
        if not pending and (not stripped or stripped.startswith("#")):
            continue
        if not pending:
            pending_line = start + offset
        if stripped.endswith("\\"):
            pending += stripped[:-1] + " "
            continue
        pending += stripped
        match = EXIT.search(pending)
        out.append((pending_line, pending, int(match.group(1)) if match else 0))
        pending = ""
    return out


def commands_of_console(start, lines):
    """(line number, command, expected output lines) of a ```console block."""
    out = []
    for offset, line in enumerate(lines):
        if line.startswith("$ "):
            out.append([start + offset, line[2:], []])
        elif out:
            out[-1][2].append(line)
    return out


def output_matches(expected, actual):
    """Exact lines, where a line `...` matches any run of lines (even none)."""
    if not expected:
        return not actual
    if expected[0] == "...":
        return any(output_matches(expected[1:], actual[i:]) for i in range(len(actual) + 1))
    return bool(actual) and expected[0] == actual[0] and output_matches(expected[1:], actual[1:])


def run(command, folder, env):
    return subprocess.run(["bash", "-o", "pipefail", "-c", command], cwd=folder, env=env,
                          stdin=subprocess.DEVNULL, capture_output=True, text=True,
                          errors="replace", timeout=TIMEOUT_S)


def main():
    source, build, scratch = sys.argv[1:4]
    shutil.rmtree(scratch, ignore_errors=True)
    prefix = os.path.join(scratch, "prefix")
    install = subprocess.run(["cmake", "--install", build, "--prefix", prefix],
                             capture_output=True, text=True)
    if install.returncode != 0:
        print(install.stdout + install.stderr)
        print("FAIL: cmake --install did not work")
        return 1

    documents = [os.path.join(source, "README.md")] + sorted(
        os.path.join(source, "docs", name) for name in os.listdir(os.path.join(source, "docs"))
        if name.endswith(".md"))
    passed = failed = 0
    for document in documents:
        name = os.path.relpath(document, source)
        folder = os.path.join(scratch, name.replace("/", "_"))
        home = os.path.join(folder, ".home")
        os.makedirs(home)
        env = {"PATH": os.path.join(prefix, "bin") + ":/usr/bin:/bin", "HOME": home,
               "XDG_DATA_HOME": os.path.join(home, "data"), "XDG_CONFIG_HOME": os.path.join(home, "config"),
               "LANG": "C.UTF-8", "TMPDIR": os.environ.get("TMPDIR", "/tmp")}
        for language, start, lines in blocks(document):
            if language == "sh":
                cases = [(n, c, code, None) for n, c, code in commands_of_sh(start, lines)]
            elif language == "console":
                cases = [(n, c, 0, expected) for n, c, expected in commands_of_console(start, lines)]
            else:
                continue
            for number, command, code, expected in cases:
                if command.startswith(("make ", "sudo ")):
                    continue
                where = "%s:%d: %s" % (name, number, command)
                try:
                    result = run(command, folder, env)
                except subprocess.TimeoutExpired:
                    print("FAIL %s\n  did not end within %d s" % (where, TIMEOUT_S))
                    failed += 1
                    continue
                problems = []
                if result.returncode != code:
                    problems.append("exit %d, expected %d" % (result.returncode, code))
                if expected is not None and not output_matches(expected, result.stdout.splitlines()):
                    problems.append("output differs:\n    expected: %r\n    actual:   %r"
                                    % (expected, result.stdout.splitlines()))
                if problems:
                    failed += 1
                    print("FAIL %s\n  %s\n  stderr: %s" % (where, "\n  ".join(problems), result.stderr.strip()[-600:]))
                else:
                    passed += 1
                    print("ok   %s" % where)
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed or not passed else 0


if __name__ == "__main__":
    sys.exit(main())
