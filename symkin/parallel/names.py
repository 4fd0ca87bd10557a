r"""The closed-loop catalogue's display names, for document titles.

Kept apart from :mod:`symkin.parallel.catalogue` (which re-exports them) so that
:mod:`symkin.report.loop_documents` can name a mechanism without importing the
catalogue, whose mechanisms import that module to write themselves into a
document: this module imports nothing.

Examples
--------
>>> DISPLAY_NAMES["stewart"]
'6-6 Stewart-Gough platform'
"""

__all__ = ["DISPLAY_NAMES", "MECHANISM_SLUGS", "display_name"]

#: The mechanisms' own names, for titles (the catalogue's names are slugs for the command line), as
#: :data:`symkin.robots.serial.DISPLAY_NAMES` for the serial robots.
DISPLAY_NAMES = {"four-bar": "Four-bar linkage", "five-bar": "Five-bar linkage (RRRRR)",
                 "3-rpr": "3-RPR planar parallel manipulator", "stewart": "6-6 Stewart-Gough platform"}

#: The name each constructor of :data:`symkin.parallel.catalogue.CATALOGUE` gives its mechanism (``ClosedLoop.name``) -> its slug.
MECHANISM_SLUGS = {"four-bar": "four-bar", "5-bar RRRRR": "five-bar", "3-RPR": "3-rpr", "6-6 Stewart-Gough": "stewart"}


def display_name(name: str) -> str:
    """A mechanism's name for a title: the display name of a catalogue slug or of a catalogue mechanism's own
    name (``four_bar().name``), else ``name`` itself.

    Examples
    --------
    >>> from symkin.parallel.catalogue import display_name, five_bar
    >>> display_name("four-bar"), display_name(five_bar().name), display_name("my linkage")
    ('Four-bar linkage', 'Five-bar linkage (RRRRR)', 'my linkage')
    """
    return DISPLAY_NAMES.get(name if name in DISPLAY_NAMES else MECHANISM_SLUGS.get(name), name)
