r"""XML robot files: the encoding decided as the XML parser decides it, NUL refused, no DTD.

A URDF is XML, and an XML parser does not take its bytes as UTF-8: it
decides the encoding from the first bytes (XML 1.0, Appendix F: a
byte-order mark, or the pattern ``<?xml`` makes in UTF-16 or UTF-32) and
from the ``encoding=`` of the XML declaration. Expat goes further: a NUL in
the first two bytes is UTF-16 to it, even when it was told the text is
UTF-8. A check made on the bytes read as UTF-8 can therefore miss markup
the parser sees: ``<!DOCTYPE`` in UTF-16 without a byte-order mark is
ASCII interleaved with NULs, valid UTF-8 in which no ``<!DOCTYPE`` appears,
and expat then reads it as UTF-16 and expands its entities.

So :func:`read_xml` decides the encoding as the parser would
(:func:`xml_encoding`) and reads UTF-8 only, like ROS's own URDF reader: a
file in UTF-16 or UTF-32 (with or without a byte-order mark), or declaring
another encoding, is refused, naming the encoding and how it was seen. A
NUL (U+0000, never XML text) is refused wherever it is, so the text handed
to the parser has no NUL byte and expat cannot switch away from UTF-8.
:func:`parse_xml` parses with :mod:`defusedxml` (the maintained hardening
of the standard library's parser), which refuses any DTD, entity
declaration or external reference itself, in whatever encoding, and
bounds the nesting depth. Every refusal is a one-line
:class:`~symkin.io.grammar.RobotFileError`.

Examples
--------
>>> from symkin.io.xml_text import parse_xml, read_xml, xml_encoding
>>> xml_encoding('<?xml version="1.0"?><robot/>'.encode("utf-16-le"))
('UTF-16LE', 0, 'no byte-order mark; its first bytes are 3C 00 3F 00')
>>> text, prefix = read_xml(b'\xef\xbb\xbf<robot name="r"/>')
>>> parse_xml(text, prefix, 64).get("name")
'r'
>>> read_xml('<?xml version="1.0"?><robot name="r"/>'.encode("utf-16"))
Traceback (most recent call last):
...
symkin.RobotFileError: URDF is UTF-16LE text (byte-order mark FF FE), not UTF-8: robot files must be UTF-8 (convert it, e.g. iconv -f UTF-16LE -t UTF-8)
>>> parse_xml('<!DOCTYPE robot [<!ENTITY x "y">]><robot name="&x;"/>', "", 64)
Traceback (most recent call last):
...
symkin.RobotFileError: URDF declares a DTD (<!DOCTYPE 'robot'>), which robot files may not have: DTD or entity declarations are refused (entity expansion, external files)
"""

from __future__ import annotations

import io
import re
import xml.etree.ElementTree as ET

import defusedxml.ElementTree as DET
from defusedxml import DTDForbidden, EntitiesForbidden, ExternalReferenceForbidden

from .grammar import RobotFileError, show_text
from .safe_text import read_source

__all__ = ["read_xml", "xml_encoding", "parse_xml"]

#: Byte-order marks (XML 1.0, Appendix F.1), the four-byte ones first: ``FF FE 00 00`` is UTF-32LE.
_BOMS = ((b"\x00\x00\xfe\xff", "UTF-32BE"), (b"\xff\xfe\x00\x00", "UTF-32LE"),
         (b"\x00\x00\xff\xfe", "UCS-4 (2143 byte order)"), (b"\xfe\xff\x00\x00", "UCS-4 (3412 byte order)"),
         (b"\xef\xbb\xbf", "UTF-8"), (b"\xfe\xff", "UTF-16BE"), (b"\xff\xfe", "UTF-16LE"))
#: ``<`` or ``<?`` in each encoding, without a byte-order mark (Appendix F.1).
_PATTERNS = ((b"\x00\x00\x00\x3c", "UTF-32BE"), (b"\x3c\x00\x00\x00", "UTF-32LE"),
             (b"\x00\x00\x3c\x00", "UCS-4 (2143 byte order)"), (b"\x00\x3c\x00\x00", "UCS-4 (3412 byte order)"),
             (b"\x00\x3c\x00\x3f", "UTF-16BE"), (b"\x3c\x00\x3f\x00", "UTF-16LE"), (b"\x4c\x6f\xa7\x94", "EBCDIC"))
#: The encodings ``iconv`` can convert from under that name.
_ICONV = {"UTF-16LE", "UTF-16BE", "UTF-32LE", "UTF-32BE"}
_S = rb"[ \t\r\n]"
#: An XML declaration's version and encoding (``<?xml version="1.0" encoding="UTF-8"?>``).
_DECLARATION = re.compile(rb"<\?xml" + _S + rb"+version" + _S + rb"*=" + _S + rb"*(?:\"[^\"<>]*\"|'[^'<>]*')"
                          rb"(?:" + _S + rb"+encoding" + _S + rb"*=" + _S + rb"*(?:\"([^\"<>]*)\"|'([^'<>]*)'))?")


def _hex(data: bytes) -> str:
    return " ".join(f"{b:02X}" for b in data)


def xml_encoding(data: bytes) -> tuple[str, int, str]:
    """The encoding an XML parser reads a file's bytes in, as decided from its first bytes.

    XML 1.0, Appendix F.1: a byte-order mark (UTF-8, UTF-16LE/BE,
    UTF-32LE/BE, the two unusual UCS-4 orders), else the bytes ``<?`` (or
    ``<``) make in UTF-16, UTF-32 or EBCDIC; else, as expat decides, a NUL
    first byte is UTF-16BE and a NUL second byte UTF-16LE; anything else is
    UTF-8 (or what its XML declaration says, see :func:`read_xml`).

    Parameters
    ----------
    data : bytes
        The file's bytes (only the first four are looked at).

    Returns
    -------
    encoding : str
        ``"UTF-8"``, ``"UTF-16LE"``, ``"UTF-16BE"``, ``"UTF-32LE"``,
        ``"UTF-32BE"``, ``"UCS-4 (2143 byte order)"``, ``"UCS-4 (3412 byte
        order)"`` or ``"EBCDIC"``.
    bom : int
        The length of the byte-order mark (0 without one).
    how : str
        How it was seen, for a message (``"byte-order mark FF FE"``).

    Examples
    --------
    >>> from symkin.io.xml_text import xml_encoding
    >>> xml_encoding(b'<robot/>')
    ('UTF-8', 0, 'no byte-order mark')
    >>> xml_encoding('<robot/>'.encode("utf-32"))
    ('UTF-32LE', 4, 'byte-order mark FF FE 00 00')
    >>> xml_encoding(' <robot/>'.encode("utf-16-be"))
    ('UTF-16BE', 0, 'no byte-order mark; its first byte is NUL')
    """
    head = bytes(data[:4])
    for mark, name in _BOMS:
        if head.startswith(mark):
            return name, len(mark), f"byte-order mark {_hex(mark)}"
    for pattern, name in _PATTERNS:
        if head == pattern:
            return name, 0, f"no byte-order mark; its first bytes are {_hex(pattern)}"
    if head[:1] == b"\x00":
        return "UTF-16BE", 0, "no byte-order mark; its first byte is NUL"
    if head[1:2] == b"\x00":
        return "UTF-16LE", 0, "no byte-order mark; its second byte is NUL"
    return "UTF-8", 0, "no byte-order mark"


def read_xml(source) -> tuple[str, str]:
    r"""The text of an XML robot file (a path, bytes or the text), decoded as its parser would.

    Parameters
    ----------
    source : str, os.PathLike, bytes or bytearray
        A path, the file's bytes, or the text itself (anything
        :func:`~symkin.io.safe_text.read_source` reads).

    Returns
    -------
    text : str
        The text, without its byte-order mark.
    prefix : str
        ``"<path>: "`` for a file read from a path, else ``""``: the start
        of every message about it.

    Raises
    ------
    RobotFileError
        For a file the parser would read as other than UTF-8 (UTF-16,
        UTF-32, with or without a byte-order mark, EBCDIC), an XML
        declaration of another encoding, a NUL character, bytes that are
        not UTF-8, or anything :func:`~symkin.io.safe_text.read_source`
        refuses.

    Examples
    --------
    >>> from symkin.io.xml_text import read_xml
    >>> read_xml(b'<?xml version="1.0" encoding="UTF-8"?><robot/>')
    ('<?xml version="1.0" encoding="UTF-8"?><robot/>', '')
    >>> read_xml(b'<robot name="a\x00b"/>')
    Traceback (most recent call last):
    ...
    symkin.RobotFileError: URDF contains a NUL character (U+0000) at byte 14, which XML text may not hold
    """
    data, path = read_source(source)
    prefix = f"{path}: " if path else ""
    if isinstance(data, str):
        nul = data.find("\0")
        if nul >= 0:
            raise RobotFileError(f"{prefix}URDF contains a NUL character (U+0000) at character {nul}, "
                                 "which XML text may not hold")
        return data, prefix
    encoding, bom, how = xml_encoding(data)
    if encoding != "UTF-8":
        convert = f"e.g. iconv -f {encoding} -t UTF-8" if encoding in _ICONV else "to UTF-8"
        raise RobotFileError(f"{prefix}URDF is {encoding} text ({how}), not UTF-8: robot files must be UTF-8 "
                             f"(convert it, {convert})")
    declaration = _DECLARATION.match(data, bom)
    declared = declaration and (declaration.group(1) or declaration.group(2))
    # an ASCII-only file reads the same in any ASCII-compatible encoding it declares (us-ascii, ISO-8859-1)
    wide = declared is not None and declared.lower().startswith((b"utf-16", b"utf-32", b"ucs", b"utf16", b"utf32"))
    if declared is not None and declared.lower() not in (b"utf-8", b"utf8") and (wide or not data.isascii()):
        raise RobotFileError(f"{prefix}URDF declares encoding "
                             f"{show_text(declared.decode('ascii', 'backslashreplace'))} in its XML declaration, "
                             "not UTF-8: robot files must be UTF-8 (convert it and declare encoding=\"UTF-8\")")
    nul = data.find(b"\0")
    if nul >= 0:
        raise RobotFileError(f"{prefix}URDF contains a NUL character (U+0000) at byte {nul}, "
                             "which XML text may not hold")
    try:
        return data[bom:].decode("utf-8"), prefix
    except UnicodeDecodeError as exc:
        at = bom + exc.start
        raise RobotFileError(f"{prefix}URDF is not UTF-8 text (byte 0x{data[at]:02X} at byte {at} "
                             "starts no UTF-8 character)") from None


def parse_xml(text: str, prefix: str, max_depth: int):
    """The root element of XML text, parsed by :mod:`defusedxml` with no DTD, entity or deep nesting.

    Parameters
    ----------
    text : str
        The text, as :func:`read_xml` returns it (no NUL).
    prefix : str
        The start of every message (``"<path>: "`` or ``""``).
    max_depth : int
        The deepest element nesting allowed (checked while parsing).

    Returns
    -------
    xml.etree.ElementTree.Element

    Raises
    ------
    RobotFileError
        For a DTD (``<!DOCTYPE``), an entity declaration or external
        reference, XML that is not well-formed or has no element, or
        elements nested deeper than ``max_depth``.

    Examples
    --------
    >>> from symkin.io.xml_text import parse_xml
    >>> parse_xml('<robot name="r"><link name="a"/></robot>', "", 64).find("link").get("name")
    'a'
    >>> parse_xml('<a><b><c/></b></a>', "arm.urdf: ", 2)
    Traceback (most recent call last):
    ...
    symkin.RobotFileError: arm.urdf: URDF elements nested deeper than 2 (<c>)
    """
    if "\0" in text:   # read_xml refuses it; a NUL byte would let expat take the text for UTF-16
        raise RobotFileError(f"{prefix}URDF contains a NUL character (U+0000) at character {text.index(chr(0))}, "
                             "which XML text may not hold")
    root, depth = None, 0
    try:
        for event, elem in DET.iterparse(io.StringIO(text), events=("start", "end"), forbid_dtd=True,
                                         forbid_entities=True, forbid_external=True):
            if event == "end":
                depth -= 1
                continue
            depth += 1
            root = elem if root is None else root
            if depth > max_depth:
                raise RobotFileError(f"{prefix}URDF elements nested deeper than {max_depth} (<{elem.tag}>)")
    except DTDForbidden as exc:
        raise RobotFileError(f"{prefix}URDF declares a DTD (<!DOCTYPE {show_text(exc.name)}>), which robot "
                             "files may not have: DTD or entity declarations are refused "
                             "(entity expansion, external files)") from None
    except EntitiesForbidden as exc:
        raise RobotFileError(f"{prefix}URDF declares the entity {show_text(exc.name)}, which robot files may not "
                             "have: DTD or entity declarations are refused (entity expansion)") from None
    except ExternalReferenceForbidden as exc:
        raise RobotFileError(f"{prefix}URDF refers to the external entity {show_text(exc.sysid)}, which robot "
                             "files may not do: DTD or entity declarations are refused (external files)") from None
    except ET.ParseError as exc:
        raise RobotFileError(f"{prefix}URDF is not well-formed XML: {exc}") from None
    if root is None:
        raise RobotFileError(f"{prefix}URDF is empty: no <robot> element")
    return root
