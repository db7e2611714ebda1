#!/usr/bin/env python3
"""Check that `cargo doc` output renders the doc comments' maths with KaTeX.

Run after `cargo doc --workspace --no-deps` with `--html-in-header docs/katex-header.html`:

    python3 scripts/check_doc_maths.py [target/doc]

Standard library only (it runs before the virtual environment exists). It fails (exit 1,
one line per problem) when

- a page of the workspace's crates lacks the KaTeX script tags of `docs/katex-header.html`;
- a `$...$` or `$$...$$` span, found in the rendered text the way KaTeX's auto-render finds it
  (text nodes outside `<code>`, `<pre>` and `<script>`; `$$` before `$`; braces balanced), is
  not, character for character, a span of the doc comments in `crates/*/src`: rustdoc's
  markdown changed it (a backslash escape such as `\\,` eaten, emphasis out of `_` or `*`,
  smart quotes or dashes), so KaTeX would not see the TeX that was written;
- a text node holds an unpaired `$` (math cut by an element, e.g. a link or emphasis);
- the formulas pinned below are missing from their pages.

So TeX in doc comments is written in a form markdown leaves alone: no backslash before ASCII
punctuation (`\\thinspace` for a thin space, `\\lbrace` and `\\rbrace` for braces), `^\\prime`
for a prime, `\\dots` for an ellipsis.
"""

from __future__ import annotations

import html
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CRATES = [
    "rgfacl_math",
    "fuzzy_core",
    "pe_sim",
    "pe_value",
    "rgfacl_experiment",
    "rgfacl_suite",
    "rgfacl_stats",
    "_core",
    "rgfacl",
]
HEADER_TAGS = ["katex.min.js", "contrib/auto-render.min.js", "renderMathInElement"]
# Formulas whose rendered form is checked on their page, as written in the doc comment.
PINNED = {
    "rgfacl_stats/intervals/index.html": [
        r"$$ \frac{\hat p + \frac{z^2}{2n}}{1 + \frac{z^2}{n}} \pm",
        r"$\bar x \pm t_{1-(1-c)/2,\thinspace n-1}\thinspace s/\sqrt n$",
    ],
    "rgfacl_stats/multiple/index.html": [
        r"$\tilde p_{(i)} = \max_{j \le i} \min\bigl(1, (m - j + 1)\thinspace p_{(j)}\bigr)$",
    ],
}
SKIP = ("code", "pre", "script", "style", "textarea", "title")
TOKEN = re.compile(r"<(/?)([a-zA-Z][a-zA-Z0-9]*)[^>]*?(/?)>|<!--.*?-->|([^<]+)", re.S)


def text_nodes(page: str) -> list[str]:
    """The page's body text, one string per run of text between elements, outside SKIP."""
    body = page[page.find("<body"):]
    skip, nodes = 0, []
    for m in TOKEN.finditer(body):
        close, tag, selfclose, text = m.groups()
        if text is not None:
            if not skip:
                nodes.append(html.unescape(text))
        elif tag and tag.lower() in SKIP and not selfclose:
            skip += -1 if close else 1
            skip = max(skip, 0)
    return nodes


def end_of_math(text: str, start: int, right: str) -> int:
    """auto-render's findEndOfMath: the index of `right` at brace depth 0, or -1."""
    depth, i = 0, start
    while i < len(text):
        c = text[i]
        if depth <= 0 and text.startswith(right, i):
            return i
        if c == "\\":
            i += 1
        elif c == "{":
            depth += 1
        elif c == "}":
            depth -= 1
        i += 1
    return -1


def maths(text: str) -> tuple[list[str], str]:
    """The math spans of one text node (with delimiters) and the text left over."""
    spans, rest = [], []
    i = 0
    while i < len(text):
        j = text.find("$", i)
        if j < 0:
            rest.append(text[i:])
            break
        rest.append(text[i:j])
        delim = "$$" if text.startswith("$$", j) else "$"
        k = end_of_math(text, j + len(delim), delim)
        if k < 0:
            rest.append(text[j:])
            break
        spans.append(text[j : k + len(delim)])
        i = k + len(delim)
    return spans, "".join(rest)


def squash(s: str) -> str:
    return " ".join(s.split())


def source_docs() -> str:
    """Every doc comment line of the crates' sources, prefixes removed, whitespace squashed."""
    lines = []
    for path in sorted((ROOT / "crates").glob("*/src/**/*.rs")):
        for line in path.read_text(encoding="utf-8").splitlines():
            m = re.match(r"\s*//[!/]\s?(.*)", line)
            if m:
                lines.append(m.group(1))
    return squash(" ".join(lines))


def main() -> int:
    doc = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "target" / "doc"
    source = source_docs()
    problems: list[str] = []
    pages = 0
    n_spans = 0
    for crate in CRATES:
        for page_path in sorted((doc / crate).rglob("*.html")):
            page = page_path.read_text(encoding="utf-8")
            rel = page_path.relative_to(doc).as_posix()
            if "http-equiv=\"refresh\"" in page:
                continue  # a redirect stub
            pages += 1
            missing = [t for t in HEADER_TAGS if t not in page]
            if missing:
                problems.append(f"{rel}: no KaTeX header ({', '.join(missing)})")
            for node in text_nodes(page):
                spans, rest = maths(node)
                for s in spans:
                    n_spans += 1
                    if squash(s) not in source:
                        problems.append(f"{rel}: rendered as {squash(s)!r}, not as written")
                if "$" in rest:
                    problems.append(f"{rel}: unpaired $ in {squash(rest)[:120]!r}")
    for rel, formulas in PINNED.items():
        path = doc / rel
        nodes = text_nodes(path.read_text(encoding="utf-8")) if path.exists() else []
        text = squash(" ".join(nodes))
        for f in formulas:
            if squash(f) not in text:
                problems.append(f"{rel}: missing the formula {f!r}")
    for p in dict.fromkeys(problems):
        print(p)
    if pages == 0:
        print(f"no pages under {doc}: run cargo doc first")
        return 1
    print(f"doc maths: {pages} pages, {n_spans} math spans, {len(set(problems))} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
