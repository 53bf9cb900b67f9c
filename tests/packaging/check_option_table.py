#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Every keyword of every command page's Syntax block (doc/*.rst, the parsed-literal lines
# "*keyword* value = ...") has a row in doc/robustness.rst's option table, under the table of
# its style ("list-table:: <command> <style>..."), and so does every value of an enumerated
# keyword ("*kw* value = *a* or *b*"): the row's item names it as ``kw a`` (a placeholder
# keyword as ``kw``), and every style of a page (stress/clm/atom too) has a table. A keyword added
# to a page without its row, and the test it names, fails.
# With --self-test, the parser is checked on a page and a table written here.
#   usage: check_option_table.py <repository top folder> | --self-test
import pathlib
import re
import sys

KEYWORD_LINE = re.compile(r"^\s+\*([a-z][a-z0-9/_]*)\*\s+value\s*=\s*(.*)$")


def styles_of(page):
    """['pair_style lubricate/clm', ...] from the page's index lines (accelerator variants,
    which share the table of their style, left out)"""
    return [f"{c} {s}" for c, s in re.findall(r"^\.\. index:: (pair_style|compute|fix) (\S+)$",
                                              page, re.M) if not s.endswith("/omp")]


def keywords(page):
    """{keyword: [values of an enumeration, or []]} of the Syntax block's parsed-literal."""
    syntax = page.split('Syntax\n""""""', 1)[-1].split('Examples\n""""""""', 1)[0]
    out = {}
    in_literal = False
    for line in syntax.splitlines():
        if line.strip() == ".. parsed-literal::":
            in_literal = True
            continue
        if in_literal and line and not line.startswith(" "):
            in_literal = False
        m = KEYWORD_LINE.match(line) if in_literal else None
        if m:
            rest = m.group(2).split("(")[0]
            values = re.findall(r"\*([a-z0-9/_.]+)\*", rest) if " or " in rest else []
            out[m.group(1)] = values
    return out


def tables(robustness):
    """{caption: text} of the option table's list-tables."""
    out = {}
    for block in re.split(r"^\.\. list-table:: ", robustness, flags=re.M)[1:]:
        caption, _, body = block.partition("\n")
        out[caption.strip()] = body.split("\n\n\n")[0] if "\n\n\n" in body else body
    return out


def missing_rows(style, kws, captions):
    body = "\n".join(text for cap, text in captions.items()
                     if cap == style or cap.startswith(style + ":") or cap.startswith(style + " "))
    if not body:
        return [f"{style}: no table in doc/robustness.rst"]
    items = [line.split("* - ", 1)[1] for line in body.splitlines() if "* - " in line]
    out = []
    for kw, values in kws.items():
        wanted = [f"``{kw} {v}``" for v in values] or [f"``{kw}"]
        for w in wanted:
            if not any(w in item for item in items):
                out.append(f"{style}: keyword {w.strip('`')} has no row")
    return out


def check(top):
    doc = top / "doc"
    captions = tables((doc / "robustness.rst").read_text())
    problems, count = [], 0
    for path in sorted(doc.glob("*.rst")):
        page = path.read_text()
        styles = styles_of(page)
        if not styles:
            continue
        # the Syntax block's keywords are those of the page's first style; every style of the
        # page (stress/clm and stress/clm/atom) has a table of its own
        kws = keywords(page)
        count += len(kws)
        problems += missing_rows(styles[0], kws, captions)
        for style in styles[1:]:
            problems += missing_rows(style, {}, captions)
    return problems, count


def self_test():
    page = ('.. index:: fix demo/clm\n\nSyntax\n""""""\n\n  .. parsed-literal::\n\n'
            '       *mode* value = *fast* or *slow* (only here)\n         fast = ...\n'
            '       *tol* value = t\n         t = a tolerance\n\nExamples\n""""""""\n')
    assert styles_of(page) == ["fix demo/clm"]
    assert styles_of(".. index:: pair_style x/clm\n.. index:: pair_style x/clm/omp\n"
                     ".. index:: compute y/clm/atom\n") == ["pair_style x/clm", "compute y/clm/atom"]
    assert keywords(page) == {"mode": ["fast", "slow"], "tol": []}, keywords(page)
    table = ('.. list-table:: fix demo/clm\n   :header-rows: 1\n\n   * - item\n     - test\n'
             '   * - ``mode fast`` (default)\n     - T.A\n   * - ``tol`` set\n     - T.B\n')
    caps = tables(table)
    assert missing_rows("fix demo/clm", keywords(page), caps) == \
        ["fix demo/clm: keyword mode slow has no row"], missing_rows("fix demo/clm", keywords(page), caps)
    assert missing_rows("fix other/clm", {"x": []}, caps) == ["fix other/clm: no table in doc/robustness.rst"]
    print("check_option_table: self-test passed")


def main():
    if sys.argv[1:] == ["--self-test"]:
        self_test()
        return 0
    problems, count = check(pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "."))
    for p in problems:
        print("MISSING:", p)
    print(f"check_option_table: {count} keywords, {len(problems)} without a row")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
