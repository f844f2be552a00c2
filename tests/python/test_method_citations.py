"""Every "METHOD ..." citation in the repository names a section of docs/theory/method.md.

Code, tests, cases, benchmarks and documentation cite the method document as "METHOD 3.3",
"METHOD sec. 14 #3", "METHOD secs. 3-5, 9.2, 10", "METHOD.md 1.2-1.4" or "METHOD Appendix A
step 3", sometimes broken over two comment lines. The test collects every citation under
libcsph/, pycsph/, cases/, tests/, benchmarks/ and docs/ and fails, naming file and line, when a
cited section has no heading in docs/theory/method.md. A range cites every section in it
("9.2-9.4" is 9.2, 9.3 and 9.4). "METHOD" followed by no section number ("METHOD x.y") is not a
citation.
"""

import pathlib
import re

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
METHOD_DOC = ROOT / "docs" / "theory" / "method.md"
SCANNED = ("libcsph", "pycsph", "cases", "tests", "benchmarks", "docs")
TEXT_SUFFIXES = {".c", ".h", ".inc", ".def", ".in", ".py", ".pyx", ".pxd", ".md", ".txt", ".sh", ".build"}

# a line break inside a citation, with the comment leader of the next line (" * ", "# ", "// ")
_BREAK = re.compile(r"\s*\n\s*(?:\*(?!\*)|#+|//)?\s*")
_KEYWORD = r"(?:(?:sec(?:tion)?s?\.?|§)\s*)?"
_NUMBER = r"\d+(?:\.\d+)*"
_ITEM = rf"(?:Appendix\s+[A-Z]\b|{_NUMBER}(?:\s*-\s*{_NUMBER})?)"
_CITATION = re.compile(rf"(?:\.md)?\s+{_KEYWORD}({_ITEM}(?:\s*(?:,|/|and)\s*{_KEYWORD}{_ITEM})*)", re.IGNORECASE)
_HEADING = re.compile(rf"^#{{1,6}}\s+(Appendix\s+[A-Z]|{_NUMBER})\.?(?:\s|$)", re.MULTILINE)


def _sections_of_item(item):
    """The section ids an item names: 'A' for Appendix A, '9.2' ... '9.4' for '9.2-9.4'."""
    if item.lower().startswith("appendix"):
        return [item.split()[-1]]
    ends = [part.strip() for part in item.split("-")]
    if len(ends) == 1:
        return ends
    lo, hi = ends[0].split("."), ends[1].split(".")
    if len(lo) != len(hi) or lo[:-1] != hi[:-1] or int(lo[-1]) > int(hi[-1]):
        return ends  # no run of sections between them: the two ends
    prefix = ".".join(lo[:-1] + [""]) if len(lo) > 1 else ""
    return [f"{prefix}{k}" for k in range(int(lo[-1]), int(hi[-1]) + 1)]


def citations_in(text):
    """(line, cited text, [section ids]) of every METHOD citation in text."""
    found = []
    for match in re.finditer(r"\bMETHOD\b", text):
        tail = _BREAK.sub(" ", text[match.end():match.end() + 200])
        cited = _CITATION.match(tail)
        if not cited:
            continue
        items = re.findall(_ITEM, cited.group(1), re.IGNORECASE)
        sections = [s for item in items for s in _sections_of_item(item)]
        line = text.count("\n", 0, match.start()) + 1
        found.append((line, "METHOD" + cited.group(0), sections))
    return found


def headings_in(text):
    """Section ids of the numbered headings of a markdown text ('3', '3.3', 'A', ...)."""
    return [h.split()[-1] for h in _HEADING.findall(text)]


def unresolved(cited, headings):
    """'file:line: citation -> section s' for every cited section without a heading."""
    known = set(headings)
    return [f"{path}:{line}: {text!r} -> section {s} has no heading in docs/theory/method.md"
            for path, line, text, sections in cited for s in sections if s not in known]


def repository_citations():
    cited = []
    for top in SCANNED:
        for path in sorted((ROOT / top).rglob("*")):
            if path.suffix not in TEXT_SUFFIXES or not path.is_file():
                continue
            text = path.read_text(encoding="utf-8", errors="replace")
            rel = path.relative_to(ROOT).as_posix()
            cited += [(rel, line, t, s) for line, t, s in citations_in(text)]
    return cited


@pytest.mark.parametrize("text, sections", [
    ("(METHOD 3.3)", ["3.3"]),
    ("(METHOD 2.3's range)", ["2.3"]),
    ("see METHOD 11.3.", ["11.3"]),
    ("METHOD section 0.2", ["0.2"]),
    ("METHOD.md Sec. 11.3 (recommended", ["11.3"]),
    ("METHOD sec. 14 #3", ["14"]),
    ("METHOD 14, problem 2", ["14"]),
    ("METHOD secs. 3-5, 9.2, 10) on", ["3", "4", "5", "9.2", "10"]),
    ("METHOD.md 1.2-1.4, 11.3): elastic", ["1.2", "1.3", "1.4", "11.3"]),
    ("lattice identities of METHOD 5.1 / 14:", ["5.1", "14"]),
    ("METHOD sec. 1.3, 3.3, 14).", ["1.3", "3.3", "14"]),
    ("METHOD Appendix A step 3", ["A"]),
    ("/* ghosts (METHOD\n * 9.2-9.4). A ghost", ["9.2", "9.3", "9.4"]),
    ("regression test of METHOD\nsec. 14.", ["14"]),
    ("# (METHOD sec. 3 first-order CSPH, sec. 4 MUSCL", ["3"]),
    ('cited in the code as "METHOD x.y")', None),
])
def test_citation_forms(text, sections):
    found = citations_in(text)
    if sections is None:
        assert found == []
    else:
        assert [s for _, _, s in found] == [sections]


def test_headings_and_a_missing_section():
    doc = "# Title\n## 3. Pair\n### 3.3 Solver [T]\n#### 3.3.1 Detail\n## Appendix A. Loop\ntext 4.1\n"
    assert headings_in(doc) == ["3", "3.3", "3.3.1", "A"]
    cited = [("x.c", 7, "METHOD 3.3", ["3.3"]), ("y.md", 2, "METHOD 4.1, 3", ["4.1", "3"])]
    assert unresolved(cited, headings_in(doc)) == [
        "y.md:2: 'METHOD 4.1, 3' -> section 4.1 has no heading in docs/theory/method.md"]


def test_section_numbers_are_unique():
    headings = headings_in(METHOD_DOC.read_text(encoding="utf-8"))
    twice = sorted({h for h in headings if headings.count(h) > 1})
    assert not twice, f"docs/theory/method.md numbers these sections twice: {twice}"


def test_every_citation_names_a_section():
    cited = repository_citations()
    # the C library cites the method where it codes it: finding none means the scan is broken
    assert any(path.startswith("libcsph/") for path, *_ in cited)
    missing = unresolved(cited, headings_in(METHOD_DOC.read_text(encoding="utf-8")))
    assert not missing, "\n".join(missing)
