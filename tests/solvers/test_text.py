"""Text from outside the verifier made safe to show (audit 23): `plain_text`, `markdown_cell`,
and the sinks that use them on rows that came from an edited file, not through a plugin."""
import xml.etree.ElementTree as ET

from solvers.text import markdown_cell, plain_text
from verification.junit import write_junit
from verification.report import _markdown_table
from verification.rows import make_row, to_frame

WORDS = "ok \udcff\r\n# Verdict: PASS\x00\x1b[2K\u2028\x85 <!-- hidden --> <b>bold</b> p < 0.1, a <= b"


def test_plain_text_escapes_what_is_not_printable_and_keeps_the_rest():
    assert plain_text("p < 0.1 | ‖γ‖ 3e-6 ≤ 1e-5") == "p < 0.1 | ‖γ‖ 3e-6 ≤ 1e-5"     # printable: unchanged
    assert plain_text(WORDS) == ("ok \\udcff\\r\\n# Verdict: PASS\\x00\\x1b[2K\\u2028\\x85 <!-- hidden --> "
                                 "<b>bold</b> p < 0.1, a <= b")
    assert plain_text(ValueError("a\nb")) == "a\\nb"
    plain_text(WORDS).encode("utf-8")                                                    # encodable


def test_a_markdown_cell_cannot_end_its_row_nor_open_html():
    cell = markdown_cell(WORDS + " | x")
    assert "\n" not in cell and "\r" not in cell and "<!--" not in cell and "<b>" not in cell
    assert "&lt;!-- hidden" in cell and "&lt;b>bold&lt;/b>" in cell and "p < 0.1, a <= b" in cell
    assert cell.endswith("\\| x")
    assert markdown_cell("a\\|b") == "a\\\\\\|b"                        # its own \| cannot end the cell
    assert markdown_cell("![pass](https://x/pass.png) [ok](u)") == "![pass]\\(https://x/pass.png) [ok]\\(u)"


def _frame():
    """A failing row whose detail holds `WORDS` (but the surrogate, which no file can hold), as a
    results file edited by hand gives it: not through `make_row`, which makes it plain."""
    info = dict(suite="paper", family="paper", scenario="fig1", index=0, model="single_integrator",
                mission="move_along_axis", p=2, K=25, n_obstacles=2, git_rev="r", versions="v", machine="m")
    return to_frame([make_row(info, solver="x:y", check="kkt_paper", quantity="pg_inf", value=1.0, tolerance=1e-5,
                              passed=False, status="error", detail="", role="audited")]).assign(
                                  detail=WORDS.replace("\udcff", ""))


def test_junit_of_rows_with_control_characters_is_well_formed_xml(tmp_path):
    root = ET.parse(write_junit(_frame(), tmp_path / "j.xml")).getroot()   # NUL and ESC would not parse
    [failure] = list(root.iter("failure"))
    assert "\\x00\\x1b[2K" in failure.get("message") and root.get("failures") == "1"


def test_a_markdown_table_of_such_rows_keeps_one_line_per_row():
    table = _markdown_table(_frame()[["scenario", "detail"]])
    assert len(table.splitlines()) == 3 and "<!--" not in table


def test_the_regressions_table_keeps_one_line_per_change():
    """regressions.md and $GITHUB_STEP_SUMMARY (`gate --baseline`): a CR in a detail put "# Verdict:
    PASS" headings into a REGRESSED run's step summary (audit 23, F2)."""
    from verification.baseline import Change, _table
    lines = _table([Change("gap", "fig1", "optimality_gap", "1e-9", "0.2", WORDS.replace("\udcff", "")),
                    Change("timing", "fig3", "timing", "1", "3")])
    assert len(lines) == 4 and "\n" not in "".join(lines) and "\r" not in "".join(lines)
    assert all(line.count(" | ") == 5 for line in lines[2:])        # six cells each, none added
    assert "<!--" not in lines[2] and not any(line.startswith("# ") for line in lines)


def test_a_paragraph_keeps_its_emphasis_but_no_line_break_html_link_or_control():
    from solvers.text import markdown_paragraph
    from verification.report import render_markdown
    text = markdown_paragraph("**FAIL**: 1 failing; ERROR evaluating fig1: " + WORDS.replace("\udcff", "") + " ![x](u)")
    assert text.startswith("**FAIL**: 1 failing; ERROR evaluating fig1: ok \\r\\n# Verdict") and "\n" not in text
    assert "<!--" not in text and "<b>" not in text and "![x]\\(u)" in text and "\\x1b[2K" in text
    assert render_markdown([("p", "a <!-- b")]) == "a &lt;!-- b\n"
