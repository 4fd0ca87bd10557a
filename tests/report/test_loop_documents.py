"""Closed-loop documents are titled with the mechanism's display name, as serial documents (issue 25, rough edges).

Tier 1: the title of every catalogue mechanism's document (text, LaTeX,
Markdown, the command line) is its :data:`DISPLAY_NAMES` entry, not its
slug; a mechanism of another name keeps its own.
"""

import dataclasses
import subprocess
import sys

import pytest

from symkin.parallel.catalogue import CATALOGUE, DISPLAY_NAMES, MECHANISM_SLUGS, display_name, four_bar, get
from symkin.report.loop_documents import derivation
from symkin.report.markdown import escape_markdown

pytestmark = pytest.mark.symbolic

SUFFIX = ": loop-closure velocity analysis"


def test_every_catalogue_mechanism_has_a_display_name_and_its_own_name_is_known():
    assert set(DISPLAY_NAMES) == set(CATALOGUE) == set(MECHANISM_SLUGS.values())
    for slug, make in CATALOGUE.items():
        mech = make()
        assert MECHANISM_SLUGS[mech.name] == slug                        # the table follows the constructors
        assert display_name(slug) == display_name(mech.name) == DISPLAY_NAMES[slug] != slug


@pytest.mark.parametrize("slug", ["four-bar", "five-bar", "3-rpr"])
def test_the_document_title_is_the_display_name(slug):
    doc = derivation(get(slug)(), "jacobian")
    title = DISPLAY_NAMES[slug] + SUFFIX
    assert doc.title == title
    assert doc.to_text().splitlines()[0] == title
    assert f"\\title{{{title}}}" in doc.to_latex()
    assert doc._repr_markdown_().startswith(f"## {escape_markdown(title)}\n")
    assert not doc.to_text().startswith(slug + ":")


def test_numeric_mechanisms_are_named_alike():
    assert derivation(four_bar(numeric=True), "constraints").title == "Four-bar linkage" + SUFFIX


def test_another_mechanism_keeps_its_own_name():
    mech = dataclasses.replace(four_bar(), name="my crank-rocker")
    assert derivation(mech, "jacobian").title == "my crank-rocker" + SUFFIX
    assert display_name("five_bar") == "five_bar"          # a name that is neither a slug nor a catalogue name


@pytest.mark.slow  # a subprocess
def test_the_command_line_title():
    p = subprocess.run([sys.executable, "-m", "symkin", "derive", "five-bar", "--what", "jacobian"],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert p.stdout.splitlines()[0] == "Five-bar linkage (RRRRR)" + SUFFIX
