"""docs/reference.md is made from the case schema and must match it (it cannot drift)."""
from pathlib import Path

from lisse.case.reference import reference_markdown


def test_reference_page_matches_the_schema():
    page = Path(__file__).parents[2] / "docs" / "reference.md"
    assert page.read_text() == reference_markdown(), "regenerate: python -m lisse.case.reference > docs/reference.md"


def test_every_case_field_is_documented():
    import dataclasses

    from lisse.case import Case

    for f in dataclasses.fields(Case):
        assert f.metadata.get("doc"), f.name
