#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# The "Errors" tables of the command pages (doc/*.rst: first column = the message, with
# *placeholders* for the values) list only messages the plugin's code prints: every literal
# piece of a documented message must occur in the source (string literals joined as the
# compiler joins them, format placeholders {} standing for the values).
# Messages printed by LAMMPS itself (rows about LAMMPS's own checks) are looked up in the LAMMPS
# source tree when one is given; a message the code composes at run time ("{}: {} must be a
# number") matches when the code's format string, values as wildcards, matches it.
#   usage: check_error_tables.py <repository top folder> [LAMMPS source tree]
import pathlib
import re
import sys

top = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
sources = sorted((top / "src/PAIR_LUBE_CLM").glob("*.[ch]*"))
if len(sys.argv) > 2:
    lammps = pathlib.Path(sys.argv[2]) / "src"
    sources += sorted(lammps.glob("*.cpp")) + sorted((lammps / "GRANULAR").glob("*.cpp"))


def source_text():
    # the contents of the C++ string literals, adjacent literals joined
    text = []
    for path in sources:
        code = path.read_text()
        code = re.sub(r'"\s*\n\s*"', "", code)      # "abc "\n  "def" -> "abc def"
        code = re.sub(r'"\s+"', "", code)
        text += re.findall(r'"((?:[^"\\\n]|\\.)*)"', code)
    return "\n".join(t.replace('\\"', '"') for t in text)


def documented_messages(page):
    lines = page.read_text().splitlines()
    out, in_errors, current = [], False, None
    for i, line in enumerate(lines):
        if line.strip() == "Errors" and i + 1 < len(lines) and lines[i + 1].startswith('"'):
            in_errors = True
            continue
        if in_errors and i + 1 < len(lines) and re.match(r'^"{4,}$', lines[i + 1]) and line.strip():
            in_errors = False           # next section
        if not in_errors:
            continue
        if line.startswith("   * - "):
            if current:
                out.append(current)
            current = line[len("   * - "):].strip()
        elif line.startswith("       ") and current is not None:
            current += " " + line.strip()
        elif line.startswith("     - "):
            if current:
                out.append(current)
            current = None
    if current:
        out.append(current)
    return [m for m in out if m != "Message"]


def pieces(message):
    # the literal parts between the *placeholders* (and ``code`` quotes, ... ellipses)
    message = message.replace("``", "").replace("\\*", "\x01")     # \* is a literal star
    parts = re.split(r"\*[^*]+\*|\.\.\.|\(usage: [^)]*\)| / ", message)
    parts = [p.replace("\x01", "*").strip(" .") for p in parts]
    return [p for p in parts if len(p) >= 12]


def format_patterns(literals):
    # format strings with at least 15 literal characters, {} as wildcards
    out = []
    for lit in literals:
        if "{" not in lit:
            continue
        parts = re.split(r"\{[^{}]*\}", re.sub(r"\s+", " ", lit))
        if sum(len(p) for p in parts) >= 15:
            out.append(re.compile(".*".join(re.escape(p) for p in parts)))
    return out


def main():
    literals = source_text()
    code = re.sub(r"\{[^{}]*\}", "\x00", literals)
    code = re.sub(r"\s+", " ", code)
    patterns = format_patterns(literals.split("\n"))
    stale = []
    for page in sorted((top / "doc").glob("*.rst")):
        for message in documented_messages(page):
            flat = re.sub(r"\s+", " ", message.replace("``", "").replace("\\*", "\x01"))
            filled = re.sub(r"\*[^* ][^*]*\*", "X", flat).replace("...", "X").replace("\x01", "*")
            if any(p.search(filled) for p in patterns):
                continue
            for piece in pieces(message):
                probe = re.sub(r"\s+", " ", piece)
                if probe not in code:
                    stale.append(f"{page.name}: '{message}' (not in the code: '{probe}')")
                    break
    for s in stale:
        print("STALE:", s)
    print(f"check_error_tables: {len(stale)} documented message(s) the code does not print")
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
