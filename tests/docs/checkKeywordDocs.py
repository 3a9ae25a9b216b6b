#!/usr/bin/python3
# checkKeywordDocs: every dictionary keyword the readers accept must be documented in docs/user.
"""Check that every dictionary keyword read by the code is documented.

Usage: checkKeywordDocs.py [--list] [--stale] SOURCE_DIR [SOURCE_DIR ...] DOCS_DIR

Scans every file under each SOURCE_DIR (recursively, so files may move between folders)
and collects the literal keyword names of

  * keyword lists, in OpenFOAM sources (*.C, *.H) and dpmLib sources (*.cpp, *.hpp):
      checkKeywords(<dict>, {"a", "b", model + "Coeffs"})       (may span several lines)
      checkCoefficientNames("Law", coeffs, {"n", "alpha"})      (a drag law's <law>Coeffs)
    A list passed by name (checkKeywords(dict, allowed)) is resolved to the nearest
    `wordList allowed({...})` before it in the same file, plus `allowed.append({...})`.
    An item `x + "Coeffs"` is the pattern <x>Coeffs: documented by any code span that
    ends in Coeffs (e.g. `<dragModel>Coeffs`); other non-literal items are skipped.
  * dictionary reads, in OpenFOAM sources only (dpmLib has no OpenFOAM dictionaries):
      .get<T>("key"  (the template argument is required: StateReader::get("x") is not a
      dictionary read)  .getOrDefault("key"  .getCheck  .getCheckOrDefault  .found("key"
      .readEntry  .readIfPresent  .subDict("key"  .subOrEmptyDict  .optionalSubDict
      .isDict  .lookup  lookupOrDefault("key"  Function1<T>::New("key"
    Keys that are not plain identifiers ("U.*", "coupling.statistics") are skipped.

Comments are ignored. A keyword counts as documented when some inline code span of a
Markdown file in DOCS_DIR is the keyword itself or starts with it followed by a space
(`faceMomentum yes;`). Spans inside fenced code blocks do not count: every keyword needs
its own entry in a table or in the text.

Exit status 0 when every keyword is documented; 1 (listing each missing keyword with the
file and line where it is read) when one is not, or when no source file, no keyword or no
Markdown file is found (a moved folder must not make the test pass vacuously); 2 on bad
usage. --list prints every keyword found with where it is read. --stale also prints (as
warnings, without failing) the first-column keywords of tables headed `Keyword` that no
reader reads.
"""

import os
import re
import sys

FOAM_SUFFIXES = (".C", ".H")
LIB_SUFFIXES = (".cpp", ".hpp")
SKIP_DIRS = {"lnInclude", ".git"}          # lnInclude: wmake's links to the same files
LIST_CALLS = {"checkKeywords": 1, "checkCoefficientNames": 2}   # call: position of its list
IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")
STRING = r'"((?:[^"\\\n]|\\.)*)"'
TEMPLATE = r"(?:<[^()\";]*>)?"
READS = [
    re.compile(r"(?:\.|->)\s*get\s*<[^()\";]*>\s*\(\s*" + STRING),
    re.compile(r"(?:\.|->)\s*(?:getOrDefault|getCheck|getCheckOrDefault|lookupOrDefault|readEntry"
               r"|readIfPresent|found|subDict|subOrEmptyDict|optionalSubDict|isDict|lookup)\s*"
               + TEMPLATE + r"\s*\(\s*" + STRING),
    re.compile(r"\blookupOrDefault\s*" + TEMPLATE + r"\s*\(\s*" + STRING),
    re.compile(r"\bFunction1\s*<[^()\";]*>\s*::\s*New\s*\(\s*" + STRING),
]


def strip_comments(text):
    """The text with // and /* */ comments blanked (newlines kept), string literals intact."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if c == '"' or c == "'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        elif text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def matching(text, i, open_c, close_c):
    """Index just past the bracket that closes the one at text[i] (string-aware)."""
    depth, j, n = 0, i, len(text)
    while j < n:
        c = text[j]
        if c == '"':
            m = re.compile(STRING).match(text, j)
            j = m.end() if m else j + 1
            continue
        if c == open_c:
            depth += 1
        elif c == close_c:
            depth -= 1
            if depth == 0:
                return j + 1
        j += 1
    return n


def split_top(text):
    """Comma-separated items of text at bracket depth 0."""
    items, depth, start, j = [], 0, 0, 0
    while j < len(text):
        c = text[j]
        if c == '"':
            m = re.compile(STRING).match(text, j)
            j = m.end() if m else j + 1
            continue
        if c in "([{<":
            depth += 1
        elif c in ")]}>":
            depth -= 1
        elif c == "," and depth == 0:
            items.append(text[start:j])
            start = j + 1
        j += 1
    items.append(text[start:])
    return [s.strip() for s in items if s.strip()]


def brace_items(body):
    """Keywords and patterns of the items of a {...} list body: (kind, name) pairs."""
    found = []
    for item in split_top(body):
        m = re.fullmatch(STRING, item)
        if m:
            found.append(("keyword", m.group(1)))
            continue
        suffix = re.fullmatch(r"[A-Za-z_][\w:.()]*\s*\+\s*" + STRING, item)
        if suffix:
            found.append(("suffix", suffix.group(1)))
            continue
        prefix = re.fullmatch(STRING + r"\s*\+\s*[A-Za-z_][\w:.()]*", item)
        if prefix:
            found.append(("prefix", prefix.group(1)))
        # anything else (a variable, a call) names no literal keyword: skipped
    return found


def brace_lists(text):
    """Bodies of the {...} lists in text."""
    bodies, j = [], 0
    while True:
        j = text.find("{", j)
        if j < 0:
            return bodies
        end = matching(text, j, "{", "}")
        bodies.append(text[j + 1:end - 1])
        j = end


def resolve_list(text, name, before):
    """Items of the wordList `name` declared before offset `before` (and its appends)."""
    decl = None
    for m in re.finditer(r"\bwordList\s+" + re.escape(name) + r"\s*[({=]", text[:before]):
        decl = m
    if decl is None:
        return None
    start = decl.end() - 1
    end = matching(text, start, "(", ")") if text[start] == "(" else None
    if text[start] == "{":
        end = matching(text, start, "{", "}")
    elif text[start] == "=":
        semi = text.find(";", start)
        end = len(text) if semi < 0 else semi
    items = []
    for body in brace_lists(text[start:end]):
        items += brace_items(body)
    for m in re.finditer(r"\b" + re.escape(name) + r"\s*\.\s*append\s*\(", text[decl.end():before]):
        open_at = decl.end() + m.end() - 1
        for body in brace_lists(text[open_at:matching(text, open_at, "(", ")")]):
            items += brace_items(body)
    return items


def by_place(where):
    """Locations `file:line` sorted by file, then line number, without repeats."""
    def key(w):
        path, _, line = w.rpartition(":")
        return (path, int(line))
    return sorted(set(where), key=key)


def line_of(text, offset):
    return text.count("\n", 0, offset) + 1


def scan_file(path, rel, keywords, patterns, notes):
    with open(path, encoding="utf-8", errors="replace") as f:
        text = strip_comments(f.read())
    foam = path.endswith(FOAM_SUFFIXES)

    def record(kind, name, offset):
        where = f"{rel}:{line_of(text, offset)}"
        if kind == "keyword":
            if IDENT.match(name):
                keywords.setdefault(name, []).append(where)
        else:
            patterns.setdefault((kind, name), []).append(where)

    for m in re.finditer(r"\b(" + "|".join(LIST_CALLS) + r")\s*\(", text):
        open_at = m.end() - 1
        args = split_top(text[open_at + 1:matching(text, open_at, "(", ")") - 1])
        k = LIST_CALLS[m.group(1)]
        arg = args[k] if len(args) > k else ""
        if arg.startswith("{") and arg.endswith("}"):
            for kind, name in brace_items(arg[1:-1]):
                record(kind, name, m.start())
        elif IDENT.match(arg):
            items = resolve_list(text, arg, m.start())
            if items is None:
                notes.append(f"{rel}:{line_of(text, m.start())}: {m.group(1)} list `{arg}` "
                             "not resolved in this file (its keywords must be read elsewhere)")
            for kind, name in items or []:
                record(kind, name, m.start())
    if foam:
        for rx in READS:
            for m in rx.finditer(text):
                record("keyword", m.group(1), m.start())


def scan_sources(roots):
    keywords, patterns, notes, nfiles = {}, {}, [], 0
    absolute = [os.path.abspath(r) for r in roots]
    base = os.path.commonpath(absolute)
    if base in absolute:
        base = os.path.dirname(base)     # name files from the folder above the root
    for root in roots:
        for dirpath, dirnames, filenames in os.walk(root):
            dirnames[:] = sorted(d for d in dirnames if d not in SKIP_DIRS and not d.startswith("linux64"))
            for name in sorted(filenames):
                if name.endswith(FOAM_SUFFIXES + LIB_SUFFIXES):
                    path = os.path.join(dirpath, name)
                    rel = os.path.relpath(os.path.abspath(path), base)
                    scan_file(path, rel, keywords, patterns, notes)
                    nfiles += 1
    return keywords, patterns, notes, nfiles


def doc_spans(docs):
    """Inline code spans of the Markdown files under docs (fenced blocks left out), and
    the first-column keywords of tables headed `Keyword` as (file, keyword) pairs."""
    spans, table_keys, nfiles = set(), [], 0
    for dirpath, dirnames, filenames in os.walk(docs):
        dirnames.sort()
        for name in sorted(filenames):
            if not name.endswith(".md"):
                continue
            nfiles += 1
            path = os.path.join(dirpath, name)
            with open(path, encoding="utf-8") as f:
                text = f.read()
            text = re.sub(r"^(```|~~~).*?^\1[^\n]*$", "", text, flags=re.S | re.M)
            for m in re.finditer(r"(`+)(.+?)\1", text):
                spans.add(m.group(2).strip())
            in_table = False
            for line in text.splitlines():
                cells = [c.strip() for c in line.strip().strip("|").split("|")] if line.startswith("|") else []
                if not cells:
                    in_table = False
                elif cells[0].lower() == "keyword":
                    in_table = True
                elif in_table and not set(cells[0]) <= set("-: "):
                    m = re.match(r"`([A-Za-z_]\w*)", cells[0])
                    if m:
                        table_keys.append((os.path.relpath(path, docs), m.group(1)))
    return spans, table_keys, nfiles


def documented(name, spans, kind="keyword"):
    if kind == "suffix":
        return any(s.endswith(name) and s != name for s in spans)
    if kind == "prefix":
        return any(s.startswith(name) and s != name for s in spans)
    return any(s == name or s.startswith(name + " ") for s in spans)


def main(argv):
    flags = {a for a in argv if a.startswith("--")}
    args = [a for a in argv if not a.startswith("--")]
    if len(args) < 2 or flags - {"--list", "--stale"}:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    roots, docs = args[:-1], args[-1]
    for d in args:
        if not os.path.isdir(d):
            print(f"checkKeywordDocs: {d} is not a folder", file=sys.stderr)
            return 1
    keywords, patterns, notes, nfiles = scan_sources(roots)
    spans, table_keys, ndocs = doc_spans(docs)
    for note in notes:
        print("note: " + note)
    if "--list" in flags:
        for name in sorted(keywords, key=str.lower):
            print(f"{name}: {', '.join(by_place(keywords[name]))}")
        for (kind, name), where in sorted(patterns.items()):
            print(f"<{kind} {name}>: {', '.join(by_place(where))}")
    if nfiles == 0 or not keywords or ndocs == 0:
        print(f"checkKeywordDocs: found {nfiles} source files, {len(keywords)} keywords and {ndocs} "
              f"Markdown files under {', '.join(roots)} and {docs}: nothing to check")
        return 1
    missing = [(n, keywords[n]) for n in sorted(keywords, key=str.lower) if not documented(n, spans)]
    missing += [(f"<x>{n}" if kind == "suffix" else f"{n}<x>", where)
                for (kind, n), where in sorted(patterns.items()) if not documented(n, spans, kind)]
    if "--stale" in flags:
        for path, name in table_keys:
            if name not in keywords:
                print(f"warning: {path} documents `{name}`, which no reader in {', '.join(roots)} reads")
    if missing:
        for name, where in missing:
            print(f"undocumented keyword `{name}`: read at {', '.join(by_place(where))}")
        print(f"checkKeywordDocs: {len(missing)} of {len(keywords) + len(patterns)} keywords are not "
              f"documented as a code span in {docs}/*.md")
        return 1
    print(f"checkKeywordDocs: all {len(keywords)} keywords (and {len(patterns)} patterns) read in "
          f"{nfiles} source files are documented in {docs}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
