"""Reading a TOML file that may be hostile: bounded in time and memory before `tomllib` sees it.

Both the scenario loader (`ocp.loading.load_scenario`) and the config loader
(`verification.tolerances.load_config`) read through `read_toml`. Its limits (issue 16, item 5):

- the path must name a **regular file**; a symlink is followed only when it ends at one. A FIFO,
  a character or block device (``/dev/zero``), a socket or a directory is refused without being
  opened for reading (a FIFO is opened non-blocking, so that a race between the check and the
  open cannot hang either);
- at most ``MAX_FILE_BYTES`` (1 MB): at most that many bytes plus one are ever read, so a file
  that grows while it is read (``/proc``) cannot make the read unbounded;
- UTF-8, with a leading byte-order mark accepted (stripped);
- **nesting depth** of arrays and inline tables at most ``MAX_DEPTH`` (32), and **key paths**
  at most ``MAX_KEY_PARTS`` (32) parts, counting a table header ``[a.b.c]``, a dotted key
  ``a.b.c = …`` and the keys of the inline tables a value sits in. Both are checked by a linear
  pre-scan (`prescan`) before `tomllib` parses the text: `tomllib` recurses once per nesting level
  (a 4 KB file of ``[[[[…`` exhausts the interpreter's stack) and spends time and memory
  quadratic in the parts of a dotted key (a 339 KB key took 57 s and 3.9 GB).

`read_json` reads the verifier's own JSON files that a user or another process can replace (a
store's manifest, its best-known cache, a run's trajectories) with the same file checks, a limit
of its own and a nesting depth of at most ``MAX_DEPTH``, checked by a linear scan of the brackets
outside strings (``json`` recurses once per level: 200,000 ``[`` exhausted the stack, exit 3).

Every refusal is a `ScenarioError` naming the file and a pseudo-key (``<file>``, ``<toml>``,
``<json>``), one line, raised in well under a second.
"""
from __future__ import annotations

import json
import math
import os
import re
import stat
import tomllib
from pathlib import Path

from .errors import ScenarioError

MAX_FILE_BYTES = 1_000_000
MAX_DEPTH = 32
MAX_KEY_PARTS = 32

# The tokens the pre-scan looks at; everything else (bare keys, numbers, dates, booleans,
# whitespace) is skipped in runs. Strings and comments are consumed whole, so that brackets,
# dots and quotes inside them do not count. The string patterns are linear (their alternatives
# start with different characters). Three variants differ only in what they skip: a key needs
# its dots, a value in an inline table its commas, a value in an array neither.
_STRINGS = r'''
    | (?P<mlb>"""(?:[^"\\]|\\[\s\S]|"(?!""))*"""(?:"{1,2}(?!"))?)
    | (?P<mll>\'\'\'(?:[^']|'(?!''))*\'\'\'(?:'{1,2}(?!'))?)
    | (?P<quote>"""|\'\'\')
    | (?P<str>"(?:[^"\\\n]|\\.)*"|'[^'\n]*')
    | (?P<comment>\#[^\n]*)
    | (?P<punct>[\[\]{}=,.\n])
    | (?P<badquote>["'])
'''
_KEY_TOKEN = re.compile(r"(?P<skip>[^\"'\#\[\]{}=,.\n]+)" + _STRINGS, re.VERBOSE)
_TABLE_VALUE_TOKEN = re.compile(r"(?P<skip>[^\"'\#\[\]{}=,\n]+)" + _STRINGS, re.VERBOSE)
_ARRAY_VALUE_TOKEN = re.compile(r"(?P<skip>[^\"'\#\[\]{}\n]+)" + _STRINGS, re.VERBOSE)


def _refuse(path, key: str, message: str) -> ScenarioError:
    return ScenarioError(key, message, str(path))


def prescan(text: str, path="<text>") -> None:
    """Refuse `text` when its nesting depth or a key path exceeds the limits (module docstring).

    A linear scan of the TOML token structure, not a parser: it tracks the stack of open arrays
    and inline tables, whether the next token is a key or a value, and how many parts the key
    being read has. Anything it cannot make sense of (an unterminated string) is left to
    `tomllib`, which stops with a syntax error at that point, before any deeper structure.

    Raises
    ------
    ScenarioError
        Key ``<toml>``, naming the line and the limit.
    """
    stack: list[tuple[str, int]] = []   # open containers: ('[' or '{', key parts it adds)
    outer = 0           # key parts added by the enclosing inline tables (sum over the stack)
    header = 0          # parts of the current [table] header
    in_header = 0       # brackets of a [header] / [[header]] still to close, 0 outside one
    expect_key = True   # reading a key (line start at depth 0, after '{' or ',' in an inline table)
    parts = 0           # parts of the key being read (dots + 1; 0 before its first part)
    line, pos, n = 1, 0, len(text)
    while pos < n:
        if expect_key or in_header:
            pattern = _KEY_TOKEN
        else:
            pattern = _ARRAY_VALUE_TOKEN if stack and stack[-1][0] == "[" else _TABLE_VALUE_TOKEN
        m = pattern.match(text, pos)
        kind, tok = m.lastgroup, m.group()
        pos = m.end()
        if kind in ("quote", "badquote"):
            return  # an unterminated string: a syntax error that tomllib reports right there
        if kind in ("mlb", "mll", "comment"):
            line += tok.count("\n")
            continue
        if kind in ("skip", "str"):
            if (expect_key or in_header) and parts == 0 and tok.strip():
                parts = 1
            continue
        if tok == "\n":
            line += 1
            if not stack:
                expect_key, parts, in_header = True, 0, 0
            continue
        if in_header:
            if tok == "[" and in_header == 1 and parts == 0:
                in_header = 2
            elif tok == ".":
                parts += 1
                if parts > MAX_KEY_PARTS:
                    raise _refuse(path, "<toml>", f"line {line}: a table header of more than {MAX_KEY_PARTS} "
                                                  f"key parts; at most {MAX_KEY_PARTS} are supported")
            elif tok == "]":
                header, in_header = parts, in_header - 1
                if not in_header:
                    expect_key, parts = False, 0
            continue
        if expect_key:
            if tok == "[" and not stack and parts == 0:
                in_header = 1
                continue
            if tok == "}" and parts == 0 and stack and stack[-1][0] == "{":  # '{}' or '{ a = 1, }'
                outer -= stack.pop()[1]
                expect_key = False
                continue
            if tok == ".":
                parts += 1
            elif tok == "=":
                expect_key = False
            if header + outer + max(parts, 1) > MAX_KEY_PARTS:
                raise _refuse(path, "<toml>", f"line {line}: a key path of more than {MAX_KEY_PARTS} parts "
                                              "(table header, dotted key and enclosing inline tables); "
                                              f"at most {MAX_KEY_PARTS} are supported")
            continue
        # in a value
        if tok in "[{":
            stack.append((tok, parts))  # the key it is the value of (0 inside an array)
            outer += parts
            if len(stack) > MAX_DEPTH:
                raise _refuse(path, "<toml>", f"line {line}: arrays and inline tables nested more than "
                                              f"{MAX_DEPTH} deep; at most {MAX_DEPTH} levels are supported")
            expect_key, parts = tok == "{", 0
        elif tok in "]}":
            if stack:
                outer -= stack.pop()[1]
        elif tok == "," and stack and stack[-1][0] == "{":
            expect_key, parts = True, 0


def _a(what: str) -> str:
    """`what` with its indefinite article."""
    return f"{'an' if what[:1] in 'aeiou' else 'a'} {what}"


def read_text(path, *, limit: int = MAX_FILE_BYTES, what: str = "scenario file") -> str:
    """The text of a regular file of at most `limit` bytes (module docstring), BOM stripped."""
    path = Path(path)
    try:
        info = os.stat(path)  # follows symlinks: a link is judged by what it ends at
    except OSError as exc:
        raise _refuse(path, "<file>", f"cannot read: {exc.strerror or exc}") from None
    if not stat.S_ISREG(info.st_mode):
        kind = ("a directory" if stat.S_ISDIR(info.st_mode) else "a FIFO" if stat.S_ISFIFO(info.st_mode)
                else "a device" if stat.S_ISCHR(info.st_mode) or stat.S_ISBLK(info.st_mode)
                else "a socket" if stat.S_ISSOCK(info.st_mode) else "not a regular file")
        link = " (through a symlink)" if path.is_symlink() else ""
        raise _refuse(path, "<file>", f"is {kind}{link}; {_a(what)} must be a regular file")
    if info.st_size > limit:
        raise _refuse(path, "<file>", f"is {info.st_size} bytes; {_a(what)} is at most {limit}")
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0))
    except OSError as exc:
        raise _refuse(path, "<file>", f"cannot read: {exc.strerror or exc}") from None
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):  # swapped for something else since the stat
            raise _refuse(path, "<file>", f"is not a regular file; {_a(what)} must be one")
        chunks, size = [], 0
        while size <= limit:
            chunk = os.read(fd, limit + 1 - size)
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
    except OSError as exc:
        raise _refuse(path, "<file>", f"cannot read: {exc.strerror or exc}") from None
    finally:
        os.close(fd)
    if size > limit:
        raise _refuse(path, "<file>", f"is more than {limit} bytes; {_a(what)} is at most {limit}")
    data = b"".join(chunks)
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise _refuse(path, "<file>", f"is not UTF-8: byte {exc.start} cannot be decoded") from None


def read_toml(path, *, limit: int = MAX_FILE_BYTES, what: str = "scenario file") -> dict:
    """Parse a TOML file read by `read_text`, after the `prescan` of its depth and key paths.

    Raises
    ------
    ScenarioError
        One line naming the file: ``<file>`` for what it is and how big, ``<toml>`` for its
        structure and syntax.
    """
    text = read_text(path, limit=limit, what=what)
    prescan(text, path)
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise _refuse(path, "<toml>", f"not valid TOML: {exc}") from None
    except ValueError as exc:   # an integer of more than 4300 digits (sys.get_int_max_str_digits): audit 19
        raise _refuse(path, "<toml>", f"a number too long to read: {str(exc)[:120]}") from None
    except (RecursionError, MemoryError):  # the pre-scan should make these unreachable
        raise _refuse(path, "<toml>", "too deeply nested or too large to parse") from None


_JSON_STRING = re.compile(r'"(?:[^"\\\n]|\\.)*"')
_JSON_BRACKET = re.compile(r"[\[\]{}]")


def read_json(path, *, limit: int, what: str):
    """Parse a JSON file read by `read_text` (at most `limit` bytes), its nesting depth at most
    `MAX_DEPTH` (module docstring); ScenarioError naming the file otherwise."""
    text = read_text(path, limit=limit, what=what)
    level = 0
    for bracket in _JSON_BRACKET.finditer(_JSON_STRING.sub('""', text)):
        level += 1 if bracket.group() in "[{" else -1
        if level > MAX_DEPTH:
            raise _refuse(path, "<json>", f"nested deeper than {MAX_DEPTH} levels")
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise _refuse(path, "<json>", f"not valid JSON: {exc}") from None
    except ValueError as exc:   # an integer of more than 4300 digits (sys.get_int_max_str_digits): audit 19
        raise _refuse(path, "<json>", f"a number too long to read: {str(exc)[:120]}") from None
    except (RecursionError, MemoryError):  # the scan should make these unreachable
        raise _refuse(path, "<json>", "too deeply nested or too large to parse") from None


def is_finite(value) -> bool:
    """Whether the number `value` (int or float) is a finite float. An integer too large for a
    float is not: its math.isfinite raised OverflowError, an internal error (audit 18)."""
    try:
        return math.isfinite(value)
    except OverflowError:
        return False


def shown(value, width: int = 60) -> str:
    """`value` for an error message: its repr, cut to `width` characters (an integer read from a
    file may have thousands of digits)."""
    text = repr(value)
    return text if len(text) <= width else text[:width - 3] + "..."
