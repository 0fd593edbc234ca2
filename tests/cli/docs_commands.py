#!/usr/bin/env python3
"""Runs every `vcrf ...` command shown in README.md and docs/*.md, so that a documented command cannot
break silently.

    docs_commands.py --vcrf build/apps/vcrf --repo .  [--list] [--keep DIR]

What is run. In README.md, docs/*.md and meshes/README.md, every line of a fenced code block
(``` ... ```) whose command starts with `vcrf` or
`build/apps/vcrf` (after an optional `$ ` prompt; lines ending in a backslash are joined to the next).
A line like `vcrf post: 1636 blocks written` (a word ending in a colon) is the program's output shown
in a block, not a command. In a line of commands joined by `&&` or `;` (outside quotes), only the vcrf ones run (the README's
`bash scripts/install-deps.sh && bash scripts/build.sh && build/apps/vcrf plan ...` runs the plan).
Documents are taken in order (README.md, docs/*.md by name, meshes/README.md) and the commands in document
order, all in one temporary directory, so a toolpath written by one command is read by the next.
That directory holds copies of meshes/ and docs/ (the documented relative paths work; a command that
writes into meshes/ changes the copy, never the repository).

What is not run: usage synopses. A command is a synopsis, and is skipped, if it holds a placeholder:
  - `...`                                      (vcrf plan ... --format apt)
  - a bracketed optional part `[`, `]`         ([--csv diff.csv])
  - alternatives: a word with `|` in it        (--format apt|gcode; a pipe ` | ` between commands is fine)
  - an upper-case placeholder word: a word, or a file name's stem or a list's item, in capitals of
    one letter or more (FILE.json, PART.stl, MM, COMMAND, I/N, X,Y,Z)
  - `<word>`                                   (<file>)
  - a shell variable ($s, ${s}, "$SLURM_ARRAY_TASK_ID"): a line of a script, whose loop or job sets it
Every skip is printed with its reason.

Markers, HTML comments on the line(s) just before a code block (invisible in rendered Markdown):
  <!-- docs-check: skip REASON -->        the block's commands are not run (the reason is printed)
  <!-- docs-check: expect-exit N -->      the block's commands must exit with N (e.g. 1 for a verify
                                          that finds a gouge), not 0
  <!-- docs-check: file NAME -->          the block is a file's contents: written to NAME in the
                                          directory before any command runs (a grid file, a surface)
and at the end of one command line, as a shell comment:
  vcrf verify ... --tolerance 1e-9   # docs-check: expect-exit 1
  vcrf bench                         # docs-check: skip takes an hour

Time. CI must stay well under 30 minutes on 2 cores, so long commands are scaled down by the
allow-list EXTRA_ARGS below (arguments appended unless the command already gives that option), and
each command has a time limit (--timeout, default 600 s).
"""
import argparse
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

# Extra arguments that keep a documented command short, by subcommand: option -> value (None for a
# flag, or a function of the command's words, whose False means not added). Appended when the command
# does not give the option;
# an option listed in FORCED_ARGS replaces the command's own value.
EXTRA_ARGS = {
    # The full bench takes tens of minutes (a 1M-triangle mesh, 100,000 positions) and even --quick
    # takes minutes on 2 busy cores: one repeat of one quick workload still runs every code path of
    # the command (table, baseline, accuracy series, --json).
    # A sweep runs every run of its grid: a third of them (one shard) still runs every code path of the
    # command (plan, verify, rows, CSV); `sweep merge` is left as written (False: not added).
    "sweep": {"--shard": lambda words: False if len(words) > 2 and words[2] == "merge" else "0/3"},
    "bench": {"--quick": None, "--repeats": "1",
              "--workloads": lambda words: "scale-mesh-968" if "--scaling" in words else "paper-convex-torus"},
}
FORCED_ARGS = {"bench": {"--repeats"}}

MARKER = re.compile(r"<!--\s*docs-check:\s*(skip|expect-exit|file)\b\s*(.*?)\s*-->")
LINE_MARKER = re.compile(r"#\s*docs-check:\s*(skip|expect-exit)\b\s*(.*)$")
VCRF_START = re.compile(r"^(?:build/apps/)?vcrf(?:\s|$)")
PROGRAM_OUTPUT = re.compile(r"^(?:build/apps/)?vcrf(?:\s+\S+)?:(?:\s|$)")  # "vcrf post: 1636 blocks ..."


def placeholder(command):
    """The placeholder that makes `command` a synopsis, or None if it is runnable."""
    if "..." in command:
        return "'...'"
    if re.search(r"\$\{?\w", command):
        return "a shell variable"
    try:
        words = shlex.split(command, comments=True)
    except ValueError as e:
        return f"not shell syntax ({e})"
    for w in words:
        if "[" in w or "]" in w:
            return f"optional part '{w}'"
        if "|" in w and w != "|" and w != "||":
            return f"alternatives '{w}'"
        if re.fullmatch(r"<[A-Za-z][^>]*>", w):
            return f"'{w}'"
        value = w.split("=", 1)[1] if w.startswith("--") and "=" in w else w
        for part in re.split(r"[,/]", value):
            stem = part.split(".", 1)[0]
            if re.fullmatch(r"[A-Z][A-Z0-9_]*", stem):
                return f"placeholder '{w}'"
    return None


def code_blocks(path):
    """(first line number, lines, markers) of each fenced code block of the Markdown file `path`."""
    blocks, markers, block, start, fence = [], [], None, 0, None
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    for n, line in enumerate(lines, 1):
        stripped = line.strip()
        if block is None:
            m = re.match(r"^(```+|~~~+)", stripped)
            if m:
                block, start, fence = [], n + 1, m.group(1)
                continue
            for kind, arg in MARKER.findall(line):
                markers.append((kind, arg))
            if stripped and not MARKER.search(line):
                markers = []  # a marker applies to the block right after it
        elif stripped.startswith(fence[:3]) and stripped.strip(fence[0]) == "":
            blocks.append((start, block, markers))
            block, markers = None, []
        else:
            block.append(line)
    return blocks


def split_commands(text):
    """`text` split at `&&` and `;` outside quotes, each part stripped."""
    parts, current, quote, k = [], "", None, 0
    while k < len(text):
        c = text[k]
        if quote:
            quote = None if c == quote else quote
        elif c in "'\"":
            quote = c
        elif c == ";" or text.startswith("&&", k):
            parts.append(current.strip())
            current, k = "", k + (2 if c == "&" else 1)
            continue
        current += c
        k += 1
    parts.append(current.strip())
    return [p for p in parts if p]


def commands_of(lines, first):
    """(line number, command) of each vcrf command in a block's lines."""
    out, joined, at = [], "", None
    for n, line in enumerate(lines, first):
        if at is None:
            at = n
        if line.rstrip().endswith("\\"):
            joined += line.rstrip()[:-1] + " "
            continue
        joined += line
        text, joined, number = joined.strip(), "", at
        at = None
        if text.startswith("$ "):
            text = text[2:].strip()
        marker = LINE_MARKER.search(text)
        line_marker = (marker.group(1), marker.group(2).strip()) if marker else None
        # Split at && and ; outside quotes; keep the vcrf commands (with their pipes and redirections).
        # A line such as "vcrf post: 1636 blocks written" is the program's output, not a command.
        for segment in split_commands(text):
            if VCRF_START.match(segment) and not PROGRAM_OUTPUT.match(segment):
                out.append((number, segment, line_marker))
    return out


def with_extra_args(command):
    """`command` as run: `vcrf` for build/apps/vcrf, and EXTRA_ARGS inserted after the subcommand
    (the rest of the line, pipes and redirections included, stays as written)."""
    command = re.sub(r"^build/apps/vcrf", "vcrf", command)
    words = shlex.split(command, comments=True)
    sub = words[1] if len(words) > 1 else ""
    extra = []
    for option, value in EXTRA_ARGS.get(sub, {}).items():
        text = value(words) if callable(value) else value
        if text is False:
            continue
        given = any(w == option or w.startswith(option + "=") for w in words)
        if given and option in FORCED_ARGS.get(sub, set()) and text is not None:
            command = re.sub(re.escape(option) + r"(=|\s+)\S+", option + " " + text, command)
        elif not given:
            extra += [option] if text is None else [option, text]
    if not extra:
        return command
    return re.sub(r"^vcrf\s+" + re.escape(sub), "vcrf " + sub + " " + " ".join(extra), command, count=1)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--vcrf", required=True, help="the vcrf binary to run")
    ap.add_argument("--repo", required=True, help="the repository root (README.md, docs/, meshes/)")
    ap.add_argument("--list", action="store_true", help="list the commands and skips, run nothing")
    ap.add_argument("--keep", help="run in this directory (created) and keep it")
    ap.add_argument("--timeout", type=float, default=600, help="time limit of one command, s")
    args = ap.parse_args()
    repo = os.path.abspath(args.repo)
    docs = [os.path.join(repo, "README.md")] + sorted(
        os.path.join(repo, "docs", f) for f in os.listdir(os.path.join(repo, "docs")) if f.endswith(".md"))
    docs += [os.path.join(repo, "meshes", "README.md")]

    plan, files = [], []  # plan: (where, command, expected exit or None, skip reason or None)
    for doc in docs:
        rel = os.path.relpath(doc, repo)
        for first, lines, markers in code_blocks(doc):
            block_skip = next((arg or "marked skip" for kind, arg in markers if kind == "skip"), None)
            block_exit = next((int(arg) for kind, arg in markers if kind == "expect-exit"), 0)
            for kind, arg in markers:
                if kind == "file":
                    files.append((f"{rel}:{first}", arg, "\n".join(lines) + "\n"))
            for number, command, line_marker in commands_of(lines, first):
                where = f"{rel}:{number}"
                expect, skip = block_exit, block_skip
                if line_marker and line_marker[0] == "skip":
                    skip = line_marker[1] or "marked skip"
                if line_marker and line_marker[0] == "expect-exit":
                    expect = int(line_marker[1])
                if skip is None:
                    found = placeholder(command)
                    if found:
                        skip = f"synopsis: {found}"
                plan.append((where, command, expect, skip))

    if args.list:
        for where, name, _ in files:
            print(f"file  {where}: {name}")
        for where, command, expect, skip in plan:
            print(f"{'skip' if skip else 'run '}  {where}: {command}" + (f"   [{skip}]" if skip else
                                                                         f"   [exit {expect}]" if expect else ""))
        return 0

    work = args.keep or tempfile.mkdtemp(prefix="vcrf-docs-")
    os.makedirs(work, exist_ok=True)
    for folder in ("meshes", "docs"):
        if not os.path.exists(os.path.join(work, folder)):
            shutil.copytree(os.path.join(repo, folder), os.path.join(work, folder))
    bin_dir = os.path.join(work, ".bin")
    os.makedirs(bin_dir, exist_ok=True)
    with open(os.path.join(bin_dir, "vcrf"), "w") as f:  # a wrapper: vcrf finds its plot script beside itself
        f.write(f"#!/bin/sh\nexec {shlex.quote(os.path.abspath(args.vcrf))} \"$@\"\n")
    os.chmod(os.path.join(bin_dir, "vcrf"), 0o755)
    env = dict(os.environ, PATH=bin_dir + os.pathsep + os.environ.get("PATH", ""))
    for where, name, text in files:
        target = os.path.join(work, name)
        os.makedirs(os.path.dirname(target) or work, exist_ok=True)
        with open(target, "w") as f:
            f.write(text)
        print(f"file  {where}: wrote {name}")

    failures, ran, skipped, t_all = [], 0, 0, time.monotonic()
    for where, command, expect, skip in plan:
        if skip:
            skipped += 1
            print(f"skip  {where}: {command}\n        ({skip})")
            continue
        run = with_extra_args(command)
        t0 = time.monotonic()
        try:
            p = subprocess.run(["bash", "-c", run], cwd=work, env=env, stdin=subprocess.DEVNULL,
                               capture_output=True, text=True, timeout=args.timeout)
            rc, out = p.returncode, (p.stdout + p.stderr)
        except subprocess.TimeoutExpired as e:
            rc, out = "timeout", f"more than {args.timeout:g} s\n" + str(e.stdout or "")
        ran += 1
        seconds = time.monotonic() - t0
        ok = rc == expect
        print(f"{'ok  ' if ok else 'FAIL'}  {where}: {run}   (exit {rc}, {seconds:.1f} s)")
        if not ok:
            failures.append(where)
            print("        expected exit %d; output:\n%s" % (expect, "\n".join("        | " + l for l in out.splitlines()[-30:])))
    print(f"\ndocs commands: {ran} run, {skipped} skipped, {len(failures)} failed, {time.monotonic() - t_all:.0f} s")
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    if failures:
        print("failed: " + ", ".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
