#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Sampling that cannot alias (issue 27): an integrator past its stability limit alternates from
# step to step, and a stress averaged or sampled on an even stride then reads the mean plus or
# minus the alternation. So every fix ave/* of a shipped LAMMPS input that takes a stress must
# have an odd Nevery. A stress: anything from compute stress/clm, stress/clm/atom, contacts/clm,
# pair/local, pressure or stress/atom, from fix deform/stress/clm, the thermo keywords press and
# p[xyz][xyz], and whatever is computed from those (variables, compute reduce, fix ave/*).
#
# The inputs (every in.* of examples/ and tests/, and the inputs bench/run_bench.py writes) are
# read as LAMMPS reads them - index, string and equal-style variables, immediate $(...)
# expressions, include, if/elif/else - under every way the repository runs them: their
# defaults, the example tests of tests/CMakeLists.txt, every point of the studies' configs
# (examples/flowcurve/study.py, examples/stress_control/sweep.py), the runs of
# examples/flowcurve/lfdem_comparison.py, bench/timestep_scan.py and bench/strain_cost.py, and
# tests/long/long_run.py (with the arguments ctest gives it). A stride that cannot be resolved
# (a run-time value, an undefined variable) is a failure naming the file and line, and so is a
# fix ave/* that no run reaches. Thermo output is not checked: it prints snapshots for the log
# and the reference-log comparison, which no analysis averages.
#   usage: check_sampling.py [--self-test] <repository top folder>
#   --self-test: then also check copies of the repository with one stride made even, or made
#                unresolvable, at a time: each must fail, naming the file and line it changed
import argparse
import collections
import functools
import glob
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

STRESS_COMPUTES = {"stress/clm", "stress/clm/atom", "contacts/clm", "pair/local", "pressure",
                   "stress/atom"}
STRESS_FIXES = {"deform/stress/clm"}
THERMO_STRESS = re.compile(r"\b(press|p[xyz][xyz])\b")
REFERENCE = re.compile(r"\b([cfv])_([A-Za-z0-9_]+)")


class Unresolved(Exception):
    """A value that only exists at run time, or a variable that is not defined."""


class Quit(Exception):
    """The input stops here (the quit command)."""


# ---------------------------------------------------------------- reading LAMMPS input
def strip_comment(line):
    """The line up to a '#' outside quotes."""
    if "#" not in line:
        return line
    quote, i = None, 0
    while i < len(line):
        if quote:
            if line.startswith(quote, i):
                i += len(quote) - 1
                quote = None
        elif line.startswith('"""', i):
            quote, i = '"""', i + 2
        elif line[i] in "\"'":
            quote = line[i]
        elif line[i] == "#":
            return line[:i]
        i += 1
    return line


def logical_lines(text):
    """[(first line number, command)]: '&' continuations joined, comments and blanks dropped."""
    out, buf, start = [], "", None
    for number, raw in enumerate(text.splitlines(), 1):
        line = raw.rstrip()
        start = start or number
        if line.endswith("&"):
            buf += line[:-1]
            continue
        command = strip_comment(buf + line).strip()
        if command:
            out.append((start, command))
        buf, start = "", None
    return out


WORD = re.compile(r'"""(.*?)"""|"([^"]*)"|\'([^\']*)\'|([^\s"\']\S*)', re.S)


@functools.lru_cache(maxsize=None)
def commands_of(path):
    """logical_lines() of a file, read once."""
    with open(path) as f:
        return logical_lines(f.read())


def split_words(line):
    """Words as LAMMPS's Input::nextword makes them: a quoted word loses its quotes."""
    words, end = [], 0
    for m in WORD.finditer(line):
        if line[end:m.start()].strip():
            raise Unresolved(f"unbalanced quotes in: {line}")
        words.append(next(g for g in m.groups() if g is not None))
        end = m.end()
    if line[end:].strip():
        raise Unresolved(f"unbalanced quotes in: {line}")
    return words


# ---------------------------------------------------------------- LAMMPS formulas
TOKEN = re.compile(r"\s*(?:(\d+\.?\d*(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?)"
                   r"|([A-Za-z_][A-Za-z0-9_]*(?:\[[^\]]*\])?)"
                   r"|(<=|>=|==|!=|&&|\|\||\|\^|[-+*/^%<>!(),]))")
LEVELS = [("||", "|^"), ("&&",), ("==", "!="), ("<", "<=", ">", ">="), ("+", "-"), ("*", "/", "%")]
FUNCTIONS = {"floor": math.floor, "ceil": math.ceil, "sqrt": math.sqrt, "exp": math.exp,
             "ln": math.log, "log": math.log10, "abs": abs,
             "round": lambda x: math.ceil(x) if x - math.floor(x) >= 0.5 else math.floor(x)}


class Formula:
    """A LAMMPS equal-style formula (or, with strings=True, the Boolean of an if command, where a
    bare word is a string): numbers, v_name of variables that resolve, PI, + - * / % ^, unary -
    and !, comparisons, && || |^, and the math functions the inputs use."""

    def __init__(self, text, variable, strings=False):
        self.tokens, pos = [], 0
        text = text.strip()
        while pos < len(text):
            m = TOKEN.match(text, pos)
            if not m or m.end() == pos:
                raise Unresolved(f"cannot read the formula {text!r}")
            self.tokens.append(float(m.group(1)) if m.group(1) else m.group(2) or m.group(3))
            pos = m.end()
        self.text, self.variable, self.strings, self.at = text, variable, strings, 0

    def value(self):
        try:
            v = self.binary(0)
        except (ZeroDivisionError, OverflowError, ValueError) as e:
            raise Unresolved(f"{self.text!r}: {e}") from None
        if self.at != len(self.tokens):
            raise Unresolved(f"cannot read the formula {self.text!r}")
        return v

    def peek(self):
        return self.tokens[self.at] if self.at < len(self.tokens) else None

    def take(self, expected=None):
        token = self.peek()
        if expected is not None and token != expected:
            raise Unresolved(f"cannot read the formula {self.text!r}")
        self.at += 1
        return token

    def binary(self, level):
        if level == len(LEVELS):
            return self.power()
        left = self.binary(level + 1)
        while self.peek() in LEVELS[level]:
            op, right = self.take(), self.binary(level + 1)
            left = self.apply(op, left, right)
        return left

    def apply(self, op, a, b):
        if isinstance(a, str) or isinstance(b, str):
            if op not in ("==", "!="):
                raise Unresolved(f"a string in arithmetic: {self.text!r}")
            return float((str(a) == str(b)) == (op == "=="))
        return {"||": lambda: float(a != 0 or b != 0), "|^": lambda: float((a != 0) != (b != 0)),
                "&&": lambda: float(a != 0 and b != 0), "==": lambda: float(a == b),
                "!=": lambda: float(a != b), "<": lambda: float(a < b), "<=": lambda: float(a <= b),
                ">": lambda: float(a > b), ">=": lambda: float(a >= b), "+": lambda: a + b,
                "-": lambda: a - b, "*": lambda: a * b, "/": lambda: a / b,
                "%": lambda: math.fmod(a, b)}[op]()

    def power(self):
        base = self.unary()
        while self.peek() == "^":
            self.take()
            base = base ** self.unary()
        return base

    def unary(self):
        if self.peek() == "-":
            self.take()
            return -self.unary()
        if self.peek() == "!":
            self.take()
            return float(self.unary() == 0)
        return self.primary()

    def primary(self):
        token = self.take()
        if isinstance(token, float):
            return token
        if token == "(":
            v = self.binary(0)
            self.take(")")
            return v
        if token is None or not re.match(r"[A-Za-z_]", token):
            raise Unresolved(f"cannot read the formula {self.text!r}")
        if self.peek() == "(":
            return self.function(token)
        if token.startswith("v_"):
            return self.variable(token[2:])
        if token.startswith(("c_", "f_")):
            raise Unresolved(f"{token} is a run-time value")
        if token == "PI":
            return math.pi
        if self.strings:
            return token
        raise Unresolved(f"{token} is a run-time value (thermo keyword) or unknown")

    def function(self, name):
        self.take("(")
        if name == "is_defined":
            kind, _, what = self.take(), self.take(","), self.take()
            self.take(")")
            if kind != "variable":
                raise Unresolved(f"is_defined({kind}, ...) is a run-time value")
            return float(self.variable(what, defined_only=True))
        args = [self.binary(0)]
        while self.peek() == ",":
            self.take()
            args.append(self.binary(0))
        self.take(")")
        if name == "ternary" and len(args) == 3:
            return args[1] if args[0] != 0 else args[2]
        if name in ("min", "max") and len(args) == 2:
            return (min if name == "min" else max)(args)
        if name in FUNCTIONS and len(args) == 1:
            return float(FUNCTIONS[name](args[0]))
        raise Unresolved(f"{name}() is not evaluated here")


# ---------------------------------------------------------------- one run of an input
class Run:
    """One LAMMPS run of an input: its variables, computes and fixes as the commands define them,
    and the Nevery of every fix ave/* that takes a stress."""

    def __init__(self, cwd, variables):
        self.cwd = cwd             # where relative include paths start, as for LAMMPS
        self.env = {k: ("index", str(v)) for k, v in variables.items()}
        self.stress = set()       # c_ID and f_ID that carry a stress
        self.found = []           # (file, line, Nevery or None, why, stress values)
        self.reached = set()      # (file, line) of every fix ave/* seen

    # variables
    def variable(self, name, defined_only=False):
        if defined_only:
            return name in self.env
        if name not in self.env:
            raise Unresolved(f"variable {name} is not defined")
        style, value = self.env[name]
        if style == "unresolved":
            raise Unresolved(value)
        if style == "equal":
            return Formula(value, self.variable).value()
        try:
            return float(value)
        except ValueError:
            raise Unresolved(f"variable {name} = {value!r} is not a number") from None

    def retrieve(self, name):
        if name not in self.env:
            raise Unresolved(f"variable {name} is not defined")
        style, value = self.env[name]
        if style == "unresolved":
            raise Unresolved(value)
        return "%.15g" % self.variable(name) if style == "equal" else value

    def substitute(self, line):
        """${name}, $x and $(formula[:format]) outside quotes, as Input::substitute."""
        try:
            return self._substitute(line)
        except (ValueError, IndexError):
            raise Unresolved(f"unbalanced braces or quotes in: {line}") from None

    def _substitute(self, line):
        if "$" not in line:
            return line
        out, i = [], 0
        while i < len(line):
            c = line[i]
            if c == "$" and line.startswith("${", i):
                end = line.index("}", i)
                out.append(self.retrieve(line[i + 2:end]))
                i = end + 1
            elif c == "$" and line.startswith("$(", i):
                depth, end = 0, i + 1
                while True:
                    depth += {"(": 1, ")": -1}.get(line[end], 0)
                    if depth == 0:
                        break
                    end += 1
                formula = line[i + 2:end]
                fmt = "%.20g"
                if ":%" in formula:
                    formula, fmt = formula.rsplit(":", 1)
                out.append(fmt % Formula(formula, self.variable).value())
                i = end + 1
            elif c == "$":
                out.append(self.retrieve(line[i + 1]))
                i += 2
            elif c in "\"'":
                quote = '"""' if line.startswith('"""', i) else c
                end = line.index(quote, i + len(quote)) + len(quote)
                out.append(line[i:end])
                i = end
            else:
                out.append(c)
                i += 1
        return "".join(out)

    def carries_stress(self, text, seen=frozenset()):
        """Whether a formula or value refers to a stress, through equal-style variables too
        (looked up now, as LAMMPS evaluates them when they are used)."""
        if THERMO_STRESS.search(text):
            return True
        for kind, name in REFERENCE.findall(text):
            if f"{kind}_{name}" in self.stress:
                return True
            style, value = self.env.get(name, ("", "")) if kind == "v" else ("", "")
            if style == "equal" and name not in seen and self.carries_stress(value, seen | {name}):
                return True
        return False

    # commands
    def run_file(self, path):
        self.run_lines(commands_of(path), path)

    def run_lines(self, lines, where):
        for line, command in lines:
            self.command(command, where, line, guarded=False)

    def command(self, command, where, line, guarded):
        raw = split_words(command)
        name = raw[0]
        if name == "fix" and len(raw) > 3 and raw[3].startswith("ave/"):
            return self.average(raw, where, line)
        try:
            words = split_words(self.substitute(command))
        except Unresolved as why:
            if name == "variable" and len(raw) > 2 and raw[2] != "delete":
                if not (raw[2] == "index" and raw[1] in self.env):
                    self.env[raw[1]] = ("unresolved", f"variable {raw[1]} ({where}:{line}): {why}")
            return
        if name == "variable":
            self.define(words)
        elif name == "include":
            path = os.path.join(self.cwd, words[1])
            if os.path.exists(path):
                self.run_file(os.path.normpath(path))
        elif name == "if":
            self.branch(words, where, line, guarded)
        elif name == "compute" and len(words) > 3:
            if words[3] in STRESS_COMPUTES or self.carries_stress(" ".join(words[4:])):
                self.stress.add(f"c_{words[1]}")
        elif name == "fix" and len(words) > 3:
            if words[3] in STRESS_FIXES:
                self.stress.add(f"f_{words[1]}")
        elif name == "quit" and not guarded:
            raise Quit

    def define(self, words):
        name, style, args = words[1], words[2], words[3:]
        if style == "delete":
            self.env.pop(name, None)
        elif style == "index":
            self.env.setdefault(name, ("index", args[0]))
        elif style in ("string", "equal"):
            self.env[name] = (style, " ".join(args))
        else:
            self.env[name] = ("unresolved", f"variable {name} is {style}-style")

    def branch(self, words, where, line, guarded):
        """if COND then CMD... [elif COND CMD...]... [else CMD...]: the branch the conditions
        choose, or every branch when a condition cannot be evaluated (then a quit is ignored)."""
        branches, condition, i = [], words[1], 3
        while True:
            start = i
            while i < len(words) and words[i] not in ("elif", "else"):
                i += 1
            branches.append((condition, words[start:i]))
            if i >= len(words):
                break
            if words[i] == "elif":
                condition, i = words[i + 1], i + 2
            else:
                condition, i = None, i + 1
        try:
            chosen = next(cmds for cond, cmds in branches
                          if cond is None or Formula(self.substitute(cond), self.variable,
                                                     strings=True).value() != 0)
            todo = [chosen]
        except StopIteration:
            todo = []
        except Unresolved:
            todo, guarded = [cmds for _, cmds in branches], True
        for cmds in todo:
            for cmd in cmds:
                self.command(cmd, where, line, guarded)

    def average(self, raw, where, line):
        """A fix ave/*: Nevery resolved, and checked when it takes a stress."""
        self.reached.add((where, line))
        stress = [w for w in raw[4:] if (REFERENCE.match(w) or THERMO_STRESS.fullmatch(w))
                  and self.carries_stress(w)]
        if not stress:
            return
        self.stress.add(f"f_{raw[1]}")
        try:
            nevery, why = int(float(self.substitute(raw[4]))), ""
        except (Unresolved, ValueError, IndexError) as e:
            nevery, why = None, str(e) or f"Nevery {raw[4]!r} is not a number"
        self.found.append((where, line, nevery, why, stress))


# ---------------------------------------------------------------- how the repository runs them
def cmake_calls(path, known):
    """The commands of a CMake file, in order, with ${VAR} expanded from set() and foreach();
    function bodies are skipped. Yields (command, arguments)."""
    text = "\n".join(strip_cmake_comment(line) for line in open(path).read().splitlines())
    calls = re.findall(r"([A-Za-z_][A-Za-z0-9_]*)\s*\(((?:[^()\"]|\"[^\"]*\"|\([^()]*\))*)\)", text)
    variables = dict(known)

    def expand(args):
        out = []
        for word in re.findall(r'"[^"]*"|[^\s"]+', args):
            quoted = word.startswith('"')
            word = re.sub(r"\$\{([A-Za-z0-9_]+)\}",
                          lambda m: ";".join(variables.get(m.group(1), ["${%s}" % m.group(1)])), word)
            out += [word.strip('"')] if quoted else [w for w in word.split(";") if w]
        return out

    def run(commands):
        i = 0
        while i < len(commands):
            name, args = commands[i]
            lname = name.lower()
            if lname in ("function", "macro"):
                while commands[i][0].lower() not in ("endfunction", "endmacro"):
                    i += 1
            elif lname == "foreach":
                words = expand(args)
                body, depth, j = [], 1, i + 1
                while True:
                    depth += {"foreach": 1, "endforeach": -1}.get(commands[j][0].lower(), 0)
                    if depth == 0:
                        break
                    body.append(commands[j])
                    j += 1
                for item in words[1:]:
                    variables[words[0]] = [item]
                    yield from run(body)
                i = j
            elif lname == "set":
                words = expand(args)
                if words:
                    variables[words[0]] = words[1:]
            else:
                yield lname, expand(args)
            i += 1

    yield from run(calls)


def strip_cmake_comment(line):
    quoted = False
    for i, c in enumerate(line):
        if c == '"':
            quoted = not quoted
        elif c == "#" and not quoted:
            return line[:i]
    return line


def var_pairs(args):
    """(the -in file, {name: value} of the -var NAME VALUE pairs) of an lmp command line."""
    pairs, source = {}, None
    for i, a in enumerate(args):
        if a == "-var" and i + 2 < len(args):
            pairs[args[i + 1]] = args[i + 2]
        elif a == "-in":
            source = args[i + 1]
    return source, pairs


def contexts(top):
    """(input file or None, text or None, -var values, origin) of every run the repository makes."""
    try:
        import yaml
    except ModuleNotFoundError:
        sys.exit("check_sampling.py: needs the Python module 'yaml' (Debian: python3-yaml, "
                 "or scripts/install-deps.sh)")
    examples = os.path.join(top, "examples")
    for sub in ("flowcurve", "stress_control", "workflow"):
        sys.path.insert(0, os.path.join(examples, sub))
    sys.path.insert(0, os.path.join(top, "bench"))
    sys.path.insert(0, os.path.join(top, "tests", "long"))
    import lfdem_comparison
    import long_run
    import run_bench
    import strain_cost
    import study
    import sweep
    import timestep_scan

    base = dict(plugin="plugin.so", packing=os.path.join(examples, "shear", "in.packing"))
    yield from ((path, None, dict(base), "its defaults") for path in top_inputs(top))

    known = {"LUBECLM_EXAMPLES": [examples], "PROJECT_SOURCE_DIR": [top],
             "CMAKE_CURRENT_SOURCE_DIR": [os.path.join(top, "tests")]}
    cmake = os.path.join(top, "tests", "CMakeLists.txt")
    for name, args in cmake_calls(cmake, known):
        if name == "lubeclm_example_test":
            test, folder, source = args[:3]
            _, pairs = var_pairs(args[4:])
            yield (os.path.join(examples, folder, source), None, dict(base, **pairs),
                   f"tests/CMakeLists.txt example test {test}")
        elif name == "add_test" and any(a.endswith("long/long_run.py") for a in args):
            at = next(i for i, a in enumerate(args) if a.endswith("long/long_run.py"))
            opts, _ = long_run.parser().parse_known_args(args[at + 1:])
            if opts.self_test:
                continue
            yield (os.path.join(top, "tests", "long", "in.long_shear"), None,
                   dict(base, N=opts.N, steps=opts.steps, every=long_run.every_of(opts.steps),
                        kn=opts.kn, rate=opts.rate),
                   f"tests/CMakeLists.txt {args[1]} (long_run.py)")
    opts = long_run.parser().parse_args([])
    yield (os.path.join(top, "tests", "long", "in.long_shear"), None,
           dict(base, steps=opts.steps, every=long_run.every_of(opts.steps)), "long_run.py defaults")

    for config in sorted(glob.glob(os.path.join(examples, "flowcurve", "config", "*.yaml"))):
        with open(config) as f:
            points = study.points_of(study.study_of(yaml.safe_load(f)))
        for p in points:
            source, pairs = var_pairs(study.lmp_args(p, "plugin.so"))
            yield source, None, pairs, f"flow-curve study {os.path.basename(config)}, point {p['name']}"
    for run in lfdem_comparison.runs():
        source, pairs = var_pairs(study.lmp_args(lfdem_comparison.point_of(*run), "plugin.so"))
        yield source, None, pairs, f"lfdem_comparison.py run {run[0]}"
    for config in sorted(glob.glob(os.path.join(examples, "stress_control", "config", "*.yaml"))):
        with open(config) as f:
            points = sweep.points_of(yaml.safe_load(f))
        for p in points:
            source, pairs = var_pairs(sweep.lmp_args(p, "plugin.so"))
            yield source, None, pairs, f"stress-control sweep {os.path.basename(config)}, point {p['name']}"

    scan = timestep_scan.parser().parse_args([])
    for dt in scan.dts:
        yield (os.path.join(examples, "shear", "in.shear_phi0.55"), None,
               dict(base, **timestep_scan.example_vars(scan, dt)), f"bench/timestep_scan.py at dt {dt:g}")
    for name, (folder, source, fixed, knob, lengths, _) in strain_cost.EXAMPLES.items():
        for length in lengths:
            yield (os.path.join(examples, folder, source), None, dict(base, **fixed, **{knob: length}),
                   f"bench/strain_cost.py {name}")
    bench = run_bench.parser().parse_args([])
    data = os.path.join(top, "bench", "work", "packing.data")
    yield None, run_bench.packing_input(1000, 0.55, data), dict(base), "bench/run_bench.py packing"
    for style in ("stock", "clm", "clm/omp", "clm/seed", "clm/implicit"):
        yield (None, run_bench.bench_input(bench, data, style, bench.steps), dict(base),
               f"bench/run_bench.py style {style}")


def top_inputs(top):
    """The LAMMPS inputs of examples/ and tests/ that are not only included by others."""
    files = sorted(glob.glob(os.path.join(top, "examples", "*", "in.*")) +
                   glob.glob(os.path.join(top, "tests", "*", "in.*")))
    included = set()
    for path in files:
        for _, command in logical_lines(open(path).read()):
            m = re.match(r"include\s+(\S+)", command)
            if m:
                included.add(os.path.basename(m.group(1)))
    return [p for p in files if os.path.basename(p) not in included]


def averages_in(top):
    """(file, line) of every fix ave/* of the inputs."""
    out = set()
    for path in glob.glob(os.path.join(top, "examples", "*", "in.*")) + \
            glob.glob(os.path.join(top, "tests", "*", "in.*")):
        for line, command in logical_lines(open(path).read()):
            words = command.split()
            if words[0] == "fix" and len(words) > 3 and words[3].startswith("ave/"):
                out.add((os.path.normpath(path), line))
    return out


def check(top):
    """({problem: [the runs that have it]}, {(file, line): Counter(Nevery)}, number of runs)."""
    problems, strides, reached, runs = {}, {}, set(), 0
    seen = set()
    for source, text, pairs, origin in contexts(top):
        key = (source, text, tuple(sorted((k, str(v)) for k, v in pairs.items())))
        if key in seen:
            continue
        seen.add(key)
        runs += 1
        where = os.path.dirname(source) if source else os.path.join(top, "bench", "work")
        run = Run(where, pairs)
        try:
            if source:
                run.run_file(os.path.normpath(source))
            else:
                run.run_lines(logical_lines(text), origin)
        except Quit:
            pass
        reached |= run.reached
        for path, line, nevery, why, values in run.found:
            rel = os.path.relpath(path, top) if os.path.isabs(path) else path
            strides.setdefault((rel, line), collections.Counter())[nevery] += 1
            if nevery is None:
                problem = (f"{rel}:{line}: the stride (Nevery) of the average of "
                           f"{' '.join(values)} cannot be resolved ({why})")
            elif nevery % 2 == 0:
                problem = (f"{rel}:{line}: the average of {' '.join(values)} samples every "
                           f"{nevery} steps, an even stride")
            else:
                continue
            problems.setdefault(problem, []).append(origin)
    for path, line in sorted(averages_in(top) - reached):
        problems[f"{os.path.relpath(path, top)}:{line}: a fix ave/* that no run of the "
                 "repository reaches, so its stride is not checked"] = []
    return problems, strides, runs


MUTATIONS = [
    # (file, text, replacement, what the failure must name): an even stride as an equal-style
    # literal, an immediate expression, an index default, from a study's Python; unresolvable
    ("examples/stress_control/in.stress_control", "variable        ne        equal 5",
     "variable        ne        equal 4", "examples/stress_control/in.stress_control:"),
    ("examples/shear/in.measure", "variable        ne equal $(ternary(",
     "variable        ne equal $(2*ternary(", "examples/shear/in.measure:"),
    ("tests/long/in.long_shear", "variable        every  index 625", "variable        every  index 1000",
     "tests/long/in.long_shear:"),
    ("tests/long/long_run.py", "run_rules.odd_stride(steps, min(1000, steps // 100))",
     "min(1000, steps // 100)", "tests/long/in.long_shear:"),
    ("examples/stress_control/in.stress_control", "ave/time ${ne} $(1000/v_ne) 1000",
     "ave/time ${nevery_of_nothing} $(1000/v_ne) 1000", "cannot be resolved"),
]


def self_test(top):
    """check() on copies of the repository, one mutation at a time: each must fail and say
    where; the unchanged copy must pass."""
    failures = []
    with tempfile.TemporaryDirectory() as work:
        copy = os.path.join(work, "repo")
        for sub in ("examples", "tests", "bench", "potentials"):
            shutil.copytree(os.path.join(top, sub), os.path.join(copy, sub),
                            ignore=shutil.ignore_patterns("runs_*", "__pycache__", "work", "*.png"))
        shutil.copy(os.path.join(top, "VERSION"), copy)
        me = os.path.abspath(__file__)
        for path, old, new, named in [(None, None, None, None)] + MUTATIONS:
            original = None
            if path:
                target = os.path.join(copy, path)
                with open(target) as f:
                    original = f.read()
                if old not in original:
                    failures.append(f"self-test: {path} no longer has {old!r}")
                    continue
                with open(target, "w") as f:
                    f.write(original.replace(old, new, 1))
            r = subprocess.run([sys.executable, me, copy], capture_output=True, text=True, timeout=600)
            caught = [line for line in r.stdout.splitlines() if line.startswith("FAIL:") and named
                      and named in line]
            if path is None and r.returncode != 0:
                failures.append(f"self-test: the unchanged copy fails:\n{r.stdout}{r.stderr}")
            elif path and (r.returncode == 0 or not caught):
                failures.append(f"self-test: {path} with {new!r} was not caught as {named!r} "
                                f"(exit {r.returncode}):\n{r.stdout[-1500:]}{r.stderr[-1500:]}")
            elif path is None:
                print("self-test: the unchanged copy passes")
            else:
                print(f"self-test: {path} with {new!r} caught: {caught[0][:200]}")
            if original is not None:
                with open(target, "w") as f:
                    f.write(original)
    return failures


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--self-test", action="store_true",
                    help="also check that copies with an even or unresolvable stride fail")
    ap.add_argument("top", nargs="?", default=".")
    args = ap.parse_args()
    top = os.path.abspath(args.top)
    problems, strides, runs = check(top)
    for (path, line), counts in sorted(strides.items()):
        shown = ", ".join(f"{'?' if v is None else v} ({n} runs)"
                          for v, n in sorted(counts.items(), key=lambda t: (t[0] is None, t[0] or 0)))
        print(f"{path}:{line}: a stress averaged with Nevery {shown}")
    for problem, origins in problems.items():
        runs_of = f" [{origins[0]}" + (f", and {len(origins) - 1} other runs]" if len(origins) > 1 else "]")
        print("FAIL:", problem + (runs_of if origins else ""))
    print(f"check_sampling: {runs} runs of {len({p for p, _ in strides})} inputs, "
          f"{len(strides)} stress averages, {len(problems)} problem(s)")
    failures = self_test(top) if args.self_test and not problems else []
    for f in failures:
        print("FAIL:", f)
    return 1 if problems or failures else 0


if __name__ == "__main__":
    sys.exit(main())
