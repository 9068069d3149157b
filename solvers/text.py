"""Text that came from outside the verifier (a plugin's reply, its output, a stored file), made
safe to print and to write into every report (audit 23).

A plugin chooses the words of what it raises, prints or returns. Unfiltered, a lone surrogate
made the rows unwritable (UTF-8 cannot encode it: exit 3, no reports), a carriage return broke
out of a Markdown table (a "# Verdict: PASS" heading in the CI step summary of a failed run), a
NUL or ESC made junit.xml not well-formed, and ANSI cursor controls overwrote the verifier's own
lines in a terminal with a forged PASS.
"""
from __future__ import annotations

import re


def plain_text(text: str) -> str:
    """`text` as one line of printable characters: every character that is not printable (C0 and
    C1 controls such as NUL, CR, LF, ESC; line and paragraph separators; lone surrogates) is
    replaced by its Python escape (``\\r``, ``\\x1b``, ``\\u2028``, ``\\udcff``), so the text
    still shows what was sent, cannot move a terminal's cursor or end a line, and encodes as
    UTF-8 and as XML 1.0 characters. Spaces stay."""
    text = str(text)
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)


_TAG_START = re.compile(r"<(?=[A-Za-z/!?])")   # what a Markdown renderer would take for raw HTML


def markdown_paragraph(text: str) -> str:
    """`text` as one Markdown paragraph of the verifier's, which may quote what a solver said or a
    file held: `plain_text` (one line: a quoted line break followed by ``# Verdict`` would start a
    heading), no link or image (``](`` escaped), and no raw HTML (a ``<`` that would open a tag or
    a comment written as ``&lt;``, while a ``<`` before a space or ``=``, ``p < 0.1``, stays); the
    verifier's own emphasis (``**PASS**``) stays."""
    return _TAG_START.sub("&lt;", plain_text(text).replace("](", "]\\("))


def markdown_cell(text: str) -> str:
    r"""`text` as the content of one Markdown table cell: a `markdown_paragraph` whose ``\`` and
    ``|`` are escaped first (a ``\|`` of the text's own would read as an escaped backslash and a
    cell border)."""
    return markdown_paragraph(plain_text(text).replace("\\", "\\\\").replace("|", "\\|"))
