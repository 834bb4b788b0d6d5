# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
"""Runs every shell and Python example of README.md against a build, so the README cannot rot.

Each ```sh / ```python block runs in order, in a scratch folder whose `build` is the build
under test and whose `Testing/Data` is the source's bundled data (the README's paths are
relative to the source root, with the build in `build/`).
A block takes a marker on the line before its fence:
  <!-- readme-test: setup -->        a set-up block: its install and build steps (joined by
                                     &&) are left out, the existing build stands for them,
                                     and the rest runs
  <!-- readme-test: skip REASON -->  not run (e.g. it runs this test suite itself)
A Python block says how it runs on its first line, "# VAR=value ... INTERPRETER [script.py]"
(the README's own instruction to the reader); "/usr/bin/python3" and "pvbatch" are the
interpreters known here. Exit 0 when every block that can run here ran and succeeded.
"""
import argparse
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

FENCE = re.compile(r"^```(\w*)\s*$")
MARKER = re.compile(r"^<!--\s*readme-test:\s*(\w+)\s*(.*?)\s*-->\s*$")
SETUP_STEP = re.compile(r"^(scripts/install-dependencies\.sh|cmake\s)")


def blocks(text):
    """(line, language, marker, marker_argument, body) of every fenced block."""
    lines = text.splitlines()
    found = []
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        start, language = i, m.group(1)
        marker, argument = None, ""
        j = start - 1
        while j >= 0 and not lines[j].strip():
            j -= 1
        if j >= 0:
            mm = MARKER.match(lines[j])
            if mm:
                marker, argument = mm.group(1), mm.group(2)
        i += 1
        body = []
        while i < len(lines) and not lines[i].startswith("```"):
            body.append(lines[i])
            i += 1
        found.append((start + 1, language, marker, argument, "\n".join(body) + "\n"))
        i += 1
    return found


def run(what, command, cwd, env):
    print("readme: %s: %s" % (what, command if isinstance(command, str) else " ".join(command)))
    sys.stdout.flush()
    done = subprocess.run(command, cwd=cwd, env=env, shell=isinstance(command, str),
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          timeout=600)
    print(done.stdout)
    if done.returncode != 0:
        print("readme: %s failed with exit code %d" % (what, done.returncode))
        return False
    return True


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("readme")
    parser.add_argument("build")
    parser.add_argument("--pvbatch", default="", help="ParaView's pvbatch; empty: not run")
    parser.add_argument("--no-python", action="store_true",
                        help="leave the Python blocks out (a sanitized build)")
    args = parser.parse_args()
    with open(args.readme, encoding="utf-8") as f:
        text = f.read()
    scratch = tempfile.mkdtemp(prefix="armature-readme-")
    try:
        return run_blocks(text, args, scratch)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def run_blocks(text, args, scratch):
    os.symlink(os.path.abspath(args.build), os.path.join(scratch, "build"))
    # The bundled data, read-only, at the path the README gives (relative to the source root).
    data = os.path.join(os.path.dirname(os.path.abspath(args.readme)), "Testing", "Data")
    os.makedirs(os.path.join(scratch, "Testing"))
    os.symlink(data, os.path.join(scratch, "Testing", "Data"))
    env = dict(os.environ)
    ok, ran, skipped = True, 0, []
    for line, language, marker, argument, body in blocks(text):
        what = "README.md:%d (%s)" % (line, language or "text")
        if language not in ("sh", "bash", "python"):
            continue  # synopses and C++ fragments are not programs
        if marker == "skip":
            skipped.append("%s: %s" % (what, argument))
            continue
        if marker not in (None, "setup"):
            print("readme: %s: unknown marker '%s'" % (what, marker))
            ok = False
            continue
        if language in ("sh", "bash"):
            script = body
            if marker == "setup":
                steps = [s.strip() for s in " ".join(body.split("\n")).split("&&")]
                script = " && ".join(s for s in steps if s and not SETUP_STEP.match(s))
            ok = run(what, script, scratch, env) and ok
            ran += 1
            continue
        first = body.splitlines()[0] if body.strip() else ""
        if not first.startswith("#"):
            print("readme: %s: the first line must say how it runs (# VAR=... INTERPRETER)" % what)
            ok = False
            continue
        words = shlex.split(first[1:])
        block_env = dict(env)
        while words and re.match(r"^\w+=", words[0]):
            name, value = words.pop(0).split("=", 1)
            block_env[name] = value
        interpreter = words[0] if words else ""
        if args.no_python:
            skipped.append("%s: Python blocks left out in this build" % what)
            continue
        if interpreter == "pvbatch":
            if not args.pvbatch:
                skipped.append("%s: no pvbatch in this build" % what)
                continue
            command = [args.pvbatch, "--force-offscreen-rendering"]
        elif interpreter.endswith("python3"):
            command = [interpreter]
        else:
            print("readme: %s: unknown interpreter '%s'" % (what, interpreter))
            ok = False
            continue
        script = os.path.join(scratch, "block_%d.py" % line)
        with open(script, "w", encoding="utf-8") as f:
            f.write(body)
        ok = run(what, command + [script], scratch, block_env) and ok
        ran += 1
    for s in skipped:
        print("readme: not run: " + s)
    if ok and ran > 0:
        print("readme: all %d examples ran" % ran)
        return 0
    print("readme: FAILED")
    return 1


if __name__ == "__main__":
    sys.exit(main())
