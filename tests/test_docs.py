"""Citations of documents point at files of this repository, and at sections that exist.

Code, tests, benchmarks and docs cite `docs/NAME.md`, `ARCHITECTURE.md` or `CONTRIBUTING.md`,
optionally with a section title in quotes (`docs/conventions.md, "Height, depth and scale"`).
A renamed or removed document or heading breaks those citations silently; these tests make it
loud.
"""

from __future__ import annotations

import re

import pytest

from conftest import REPO

CITED = re.compile(r'(?<![\w./-])(docs/[\w-]+\.md|ARCHITECTURE\.md|CONTRIBUTING\.md)'
                   r'(?:,?\s+"([^"]+)")?')
SOURCES = [p for folder in ("surfmaps", "cli", "tests", "benchmarks")
           for p in sorted((REPO / folder).rglob("*")) if p.suffix in (".py", ".glsl", ".js")
           and "node_modules" not in p.parts and p.name != "test_docs.py"]
DOCUMENTS = sorted((REPO / "docs").glob("*.md")) + sorted(REPO.glob("*.md"))


def _text(path) -> str:
    text = path.read_text(encoding="utf-8")
    # Markdown wraps a citation and its section title over lines; code comments do not.
    return re.sub(r"\s+", " ", text) if path.suffix == ".md" else text


def _headings(path) -> list[str]:
    """Heading texts of a Markdown file without '#'s and section numbers ("7. ")."""
    lines = path.read_text(encoding="utf-8").splitlines()
    return [re.sub(r"^\d+(\.\d+)*\.?\s+", "", line.lstrip("#").strip())
            for line in lines if line.startswith("#")]


def _citations():
    for path in SOURCES + DOCUMENTS:
        for match in CITED.finditer(_text(path)):
            yield path.relative_to(REPO), match.group(1), match.group(2)


def test_the_pattern_finds_citations_and_their_sections():
    text = 'see docs/conventions.md, "Encodings", and ARCHITECTURE.md; not ../docs/x.md'
    found = [(m.group(1), m.group(2)) for m in CITED.finditer(text)]
    assert found == [("docs/conventions.md", "Encodings"), ("ARCHITECTURE.md", None)]


def test_every_cited_document_exists():
    missing = sorted({(str(source), cited) for source, cited, _ in _citations()
                      if not (REPO / cited).is_file()})
    assert not missing, missing


#: A test or benchmark file named in code or docs ("tests/test_ktx2_gpu.py").
NAMED_FILE = re.compile(r"(?<![\w./-])((?:tests|benchmarks)/[\w/]+\.py)\b")


def test_every_named_test_and_benchmark_file_exists():
    assert NAMED_FILE.findall("checked by tests/test_io.py and benchmarks/mips.py.") == [
        "tests/test_io.py", "benchmarks/mips.py"]
    missing = sorted({(str(path.relative_to(REPO)), named) for path in SOURCES + DOCUMENTS
                      for named in NAMED_FILE.findall(_text(path))
                      if not (REPO / named).is_file()})
    assert not missing, missing


@pytest.mark.parametrize("document", ["docs/conventions.md", "docs/methods.md", "docs/peers.md",
                                      "docs/measurements.md", "ARCHITECTURE.md",
                                      "CONTRIBUTING.md"])
def test_the_plan_documents_are_in_the_repository(document):
    assert (REPO / document).is_file()


def test_every_cited_section_exists():
    """A quoted title after a citation must start one of that document's headings."""
    bad = []
    for source, cited, title in _citations():
        if title is None or not (REPO / cited).is_file():
            continue
        if not any(h.startswith(title) for h in _headings(REPO / cited)):
            bad.append((str(source), cited, title))
    assert not bad, bad


def test_code_cites_no_document_outside_the_repository():
    outside = [str(p.relative_to(REPO)) for p in SOURCES
               if "shared/docs" in p.read_text(encoding="utf-8")]
    assert not outside, outside
