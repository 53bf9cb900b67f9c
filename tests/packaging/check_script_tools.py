#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Every program the project's shell scripts call is provided on a fresh Debian machine by
# scripts/install-deps.sh: by a package of its list, by a direct dependency of one, or by an
# Essential package (always installed). The commands are read from scripts/*.sh, .ci/run and
# examples/**/*.sh (first word of each simple command, outside quotes and here-documents);
# each is looked up on this machine and its package found with dpkg -S. A program that is not
# installed here at all fails too.
#   usage: check_script_tools.py <repository top folder>
import os
import pathlib
import re
import shutil
import subprocess
import sys

KEYWORDS = set("""if then else elif fi case esac for select while until do done in function time
  { } [[ ]] ! coproc""".split())
BUILTINS = set("""alias bg bind break builtin caller cd command compgen complete compopt continue
  declare dirs disown echo enable eval exec exit export false fc fg getopts hash help history jobs
  kill let local logout mapfile popd printf pushd pwd read readarray readonly return set shift
  shopt source suspend test times trap true type typeset ulimit umask unalias unset wait . : [
  """.split())
# the package manager install-deps.sh itself runs (present wherever it can run), and sudo,
# used only by a user who is not root
EXEMPT = {"apt-get", "apt-cache", "dpkg-query", "dpkg", "sudo"}
NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_.+-]*$")


def segments(text):
    """Command segments of a script, split at | & ; ( ) $( ` and newlines outside quotes; a
    quoted word, $((arithmetic)), ${parameter} and array=( ... ) become the token @."""
    out, cur, stack = [], [], ["code"]
    i = 0

    def skip_balanced(start, open_, close):
        depth, j = 0, start
        while j < len(text):
            if text[j] == open_:
                depth += 1
            elif text[j] == close:
                depth -= 1
                if depth == 0:
                    return j
            j += 1
        return len(text) - 1

    while i < len(text):
        c, state = text[i], stack[-1]
        if state == "single":
            if c == "'":
                stack.pop()
        elif state == "double":
            if c == '"':
                stack.pop()
            elif c == "\\":
                i += 1
            elif text.startswith("$((", i):
                i = skip_balanced(i + 1, "(", ")")
            elif text.startswith("$(", i):
                out.append("".join(cur)); cur = []
                stack.append("code"); i += 1
        else:
            if c == "'":
                stack.append("single"); cur.append("@")
            elif c == '"':
                stack.append("double"); cur.append("@")
            elif c == "\\" and i + 1 < len(text):
                i += 1
                cur.append(" " if text[i] == "\n" else "@")
            elif c == "#" and (i == 0 or text[i - 1] in " \t\n;"):
                while i < len(text) and text[i] != "\n":
                    i += 1
                continue
            elif text.startswith("$((", i):
                i = skip_balanced(i + 1, "(", ")"); cur.append("@")
            elif text.startswith("${", i):
                i = skip_balanced(i + 1, "{", "}"); cur.append("@")
            elif text.startswith("$(", i):
                out.append("".join(cur)); cur = []
                stack.append("code"); i += 1
            elif c == "(" and cur and cur[-1] == "=":       # array=( ... )
                i = skip_balanced(i, "(", ")"); cur.append("@")
            elif c == ")" and len(stack) > 1:
                out.append("".join(cur)); cur = []
                stack.pop()
            elif c in "|&;()`\n":
                out.append("".join(cur)); cur = []
            else:
                cur.append(c)
        i += 1
    out.append("".join(cur))
    return out


def strip_heredocs(text):
    lines, out, end = text.splitlines(), [], None
    for line in lines:
        if end is not None:
            if line.strip() == end:
                end = None
            continue
        m = re.search(r"<<-?\s*['\"]?([A-Za-z_]+)['\"]?", line)
        if m:
            end = m.group(1)
            line = line[:m.start()]
        out.append(line)
    return "\n".join(out)


def commands(path):
    text = strip_heredocs(path.read_text())
    functions = set(re.findall(r"^\s*([A-Za-z_][A-Za-z0-9_-]*)\s*\(\)\s*\{", text, re.M))
    found = set()
    for seg in segments(text):
        words = seg.split()
        while words and (words[0] in ("{", "}", "!", "then", "do", "else", "elif", "exec", "time",
                                      "nice", "env") or re.match(r"^[A-Za-z_][A-Za-z0-9_]*=", words[0])
                         or (words[0].startswith("-") and found)):
            if words[0] == "nice" and len(words) > 2 and words[1] == "-n":
                words = words[3:]
                continue
            words = words[1:]
        if not words:
            continue
        w = words[0]
        if w in KEYWORDS or w in BUILTINS or w in functions or not NAME.match(w):
            continue
        found.add(w)
    return found


def package_list(top):
    text = (top / "scripts/install-deps.sh").read_text()
    m = re.search(r"packages=\((.*?)\)", text, re.S)
    return set(re.sub(r"#.*", "", m.group(1)).split())


def dpkg_field(pkg, field):
    r = subprocess.run(["dpkg-query", "-W", "-f", "${" + field + "}", pkg], capture_output=True,
                       text=True)
    return r.stdout if r.returncode == 0 else ""


def owner(program):
    # where a fresh Debian machine has it (not a user's pyenv, conda, /usr/local ...)
    path = shutil.which(program, path="/usr/sbin:/usr/bin:/sbin:/bin")
    if not path:
        return None, None
    for candidate in (path, os.path.realpath(path)):
        for p in (candidate, candidate.replace("/usr/bin/", "/bin/"),
                  candidate.replace("/bin/", "/usr/bin/", 1)):
            r = subprocess.run(["dpkg", "-S", p], capture_output=True, text=True)
            if r.returncode == 0:
                return path, r.stdout.split(":")[0].split(",")[0].strip()
    return path, ""


def main():
    top = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
    listed = package_list(top)
    provided = set(listed)
    for pkg in listed:
        for dep in re.split(r"[,|]", dpkg_field(pkg, "Depends")):
            provided.add(dep.split("(")[0].split(":")[0].strip())
    scripts = sorted(top.glob("scripts/*.sh")) + [top / ".ci/run"] + \
        sorted(top.glob("examples/**/*.sh"))
    problems, seen = [], {}
    for script in scripts:
        for program in sorted(commands(script)):
            seen.setdefault(program, []).append(str(script.relative_to(top)))
    for program, where in sorted(seen.items()):
        if program in EXEMPT:
            continue
        path, pkg = owner(program)
        if path is None:
            problems.append(f"{program} (called by {', '.join(where)}) is not installed here")
        elif pkg and (pkg in provided or dpkg_field(pkg, "Essential") == "yes"):
            continue
        else:
            problems.append(f"{program} (called by {', '.join(where)}) comes from package "
                            f"'{pkg or '?'}' ({path}), which install-deps.sh does not install")
    for p in problems:
        print("MISSING:", p)
    print(f"check_script_tools: {len(seen)} programs called by {len(scripts)} scripts, "
          f"{len(problems)} not provided by install-deps.sh")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
