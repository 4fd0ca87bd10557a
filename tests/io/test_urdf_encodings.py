"""URDF encodings (issue 24.2): the encoding as the XML parser decides it, NUL refused, no DTD in any encoding.

A UTF-16 file without a byte-order mark is ASCII interleaved with NULs,
which is valid UTF-8: read as UTF-8, a ``<!DOCTYPE`` in it was invisible to
the old check, and expat, seeing ``3C 00``, read the text as UTF-16 and
expanded its entities. Here the same two-joint robot is written in UTF-8
(with and without a byte-order mark), UTF-16LE/BE and UTF-32LE/BE (with and
without one): UTF-8 reads, every other encoding is refused by name, and
every DTD -- an internal entity in the robot's name, the classic billion
laughs, an amplification small enough for expat's own limit -- is refused
quickly and in little memory, in every encoding, from bytes and from a path.
"""

import codecs
import re
import time
import tracemalloc

import pytest

from symkin.io.grammar import RobotFileError
from symkin.io.robot_file import load
from symkin.io.urdf import from_urdf

pytestmark = pytest.mark.symbolic

DECLARATION = '<?xml version="1.0"?>\n'
BODY = """<robot name="{name}">
  <link name="base"/><link name="upper"/><link name="fore"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.5"/><axis xyz="0 0 1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 1 0"/></joint>
</robot>
"""
ROBOT = BODY.format(name="two")
#: An internal entity used in the robot's name (the reproducer of the issue).
ENTITY = '<!DOCTYPE robot [<!ENTITY x "an entity">]>\n' + BODY.format(name="&x;")
#: The classic billion laughs: 10^9 "lol" if expanded.
LAUGHS = ('<!DOCTYPE robot [<!ENTITY l0 "lol">\n'
          + "".join(f'<!ENTITY l{k} "{("&l" + str(k - 1) + ";") * 10}">\n' for k in range(1, 10))
          + "]>\n" + BODY.format(name="&l9;"))
#: An expansion below expat's own amplification limit (8 MiB before it checks): the robot's name grows
#: from a file of about 1.5 KB to 10^6 characters (the issue's 843 KB file grew to 40 MB of names).
AMPLIFIED = ('<!DOCTYPE robot [<!ENTITY a "' + "A" * 100 + '">\n<!ENTITY b "' + "&a;" * 100 + '">\n'
             '<!ENTITY c "' + "&b;" * 100 + '">]>\n' + BODY.format(name="&c;"))

BOMS = {"UTF-8": codecs.BOM_UTF8, "UTF-16LE": codecs.BOM_UTF16_LE, "UTF-16BE": codecs.BOM_UTF16_BE,
        "UTF-32LE": codecs.BOM_UTF32_LE, "UTF-32BE": codecs.BOM_UTF32_BE}
#: (label, encoding, with a byte-order mark)
ENCODINGS = [(f"{enc}{'-bom' if bom else ''}", enc, bom) for enc in BOMS for bom in (False, True)]
#: What a file in each encoding is refused with (the UTF-8 ones are read).
REFUSED = {"UTF-16LE": r"URDF is UTF-16LE text \((byte-order mark FF FE|no byte-order mark; its .*)\), not UTF-8",
           "UTF-16BE": r"URDF is UTF-16BE text \((byte-order mark FE FF|no byte-order mark; its .*)\), not UTF-8",
           "UTF-32LE": r"URDF is UTF-32LE text \((byte-order mark FF FE 00 00|no byte-order mark; its first "
                       r"bytes are 3C 00 00 00)\), not UTF-8",
           "UTF-32BE": r"URDF is UTF-32BE text \((byte-order mark 00 00 FE FF|no byte-order mark; its first "
                       r"bytes are 00 00 00 3C)\), not UTF-8"}
DTD = r"URDF declares a DTD \(<!DOCTYPE 'robot'>\), which robot files may not have: DTD or entity declarations"


def encode(text, enc, bom):
    return (BOMS[enc] if bom else b"") + text.encode(enc.replace("UTF-", "utf-").lower())


def read(data, how, tmp_path):
    """from_urdf on the bytes, or on a file holding them (then the message names the file)."""
    if how == "bytes":
        return from_urdf(data), ""
    path = tmp_path / "robot.urdf"
    path.write_bytes(data)
    return from_urdf(str(path)), f"{path}: "


def refused(data, how, tmp_path):
    """The message of the RobotFileError, checked to be one line naming the file, within 0.5 s and 2 MB."""
    tracemalloc.start()
    t = time.perf_counter()
    try:
        with pytest.raises(RobotFileError) as info:
            read(data, how, tmp_path)
        seconds = time.perf_counter() - t
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    msg = str(info.value)
    assert "\n" not in msg and len(msg) < 300, msg
    assert seconds < 0.5, (seconds, msg)
    assert peak < 2_000_000, (peak, msg)
    if how == "path":
        assert msg.startswith(f"{tmp_path / 'robot.urdf'}: "), msg
    return msg


@pytest.mark.parametrize("how", ["bytes", "path"])
@pytest.mark.parametrize("declared", [True, False], ids=["declaration", "no-declaration"])
@pytest.mark.parametrize("label,enc,bom", ENCODINGS, ids=[e[0] for e in ENCODINGS])
def test_a_valid_robot_reads_in_utf8_and_every_other_encoding_is_refused_by_name(label, enc, bom, declared,
                                                                                  how, tmp_path):
    text = (DECLARATION if declared else "") + ROBOT
    data = encode(text, enc, bom)
    if enc == "UTF-8":
        chain, _ = read(data, how, tmp_path)
        reference = from_urdf(ROBOT)
        assert chain.name == reference.name == "two"
        assert chain.kinds == reference.kinds == ("R", "R")
        assert [s.name for s in chain.steps] == [s.name for s in reference.steps] == ["upper", "fore"]
        assert chain.jacobian().matrix == reference.jacobian().matrix
    else:
        msg = refused(data, how, tmp_path)
        assert re.search(REFUSED[enc], msg), msg


@pytest.mark.parametrize("how", ["bytes", "path"])
@pytest.mark.parametrize("doc", ["entity", "laughs", "amplified"])
@pytest.mark.parametrize("declared", [True, False], ids=["declaration", "no-declaration"])
@pytest.mark.parametrize("label,enc,bom", ENCODINGS, ids=[e[0] for e in ENCODINGS])
def test_a_dtd_is_refused_in_every_encoding_quickly(label, enc, bom, declared, doc, how, tmp_path):
    text = (DECLARATION if declared else "") + {"entity": ENTITY, "laughs": LAUGHS, "amplified": AMPLIFIED}[doc]
    msg = refused(encode(text, enc, bom), how, tmp_path)
    assert re.search(DTD if enc == "UTF-8" else REFUSED[enc], msg), msg
    assert "an entity" not in msg and "lol" not in msg and "AAAA" not in msg


def test_the_issue_reproducer_utf16_without_bom_is_refused_not_expanded():
    """The file of the issue: UTF-16LE, no byte-order mark, a robot titled by an entity."""
    data = (DECLARATION + ENTITY).encode("utf-16-le")
    assert data.decode("utf-8").count("\0") > 100   # valid UTF-8: what the old check read
    with pytest.raises(RobotFileError, match=r"UTF-16LE text \(no byte-order mark; its first bytes are "
                                             r"3C 00 3F 00\), not UTF-8"):
        from_urdf(data)


def test_an_amplified_name_is_never_built():
    """Expat's own limit lets 10^6 characters through: the old reader built a robot of that name."""
    data = (DECLARATION + AMPLIFIED).encode("utf-16-le")
    assert len(data) < 4000
    with pytest.raises(RobotFileError, match="UTF-16LE text"):
        from_urdf(data)
    with pytest.raises(RobotFileError, match=DTD):
        from_urdf(DECLARATION + AMPLIFIED)


@pytest.mark.parametrize("how", ["bytes", "path"])
def test_a_nul_byte_in_utf8_is_refused_naming_nul(how, tmp_path):
    data = (DECLARATION + ROBOT).replace('name="two"', 'name="t\0wo"').encode()
    at = data.index(b"\0")
    msg = refused(data, how, tmp_path)
    assert re.search(rf"URDF contains a NUL character \(U\+0000\) at byte {at}, which XML text may not hold$", msg), msg


def test_a_nul_character_in_text_is_refused_naming_nul():
    text = ROBOT.replace('name="fore"/>', 'name="fore"/>\0')
    with pytest.raises(RobotFileError, match=rf"NUL character \(U\+0000\) at character {text.index(chr(0))}"):
        from_urdf(text)


def test_a_nul_first_byte_is_utf16_as_expat_reads_it():
    with pytest.raises(RobotFileError, match=r"UTF-16BE text \(no byte-order mark; its first byte is NUL\)"):
        from_urdf(b"\0" + ROBOT.encode())


@pytest.mark.parametrize("declaration", ['<?xml version="1.0" encoding="ISO-8859-1"?>\n',
                                         "<?xml version='1.0' encoding='windows-1252'?>\n",
                                         '<?xml version="1.0" encoding="UTF-16"?>\n'])
def test_a_declared_encoding_other_than_utf8_is_refused(declaration, tmp_path):
    if "UTF-16" not in declaration:  # ASCII text reads the same in an ASCII-compatible encoding it declares
        assert from_urdf((declaration + ROBOT).encode()).kinds == ("R", "R")
        text = (declaration + ROBOT).replace('name="r2"', 'name="r\u00e92"') if 'name="r2"' in ROBOT else \
            (declaration + ROBOT).replace("</robot>", "<!-- \u00e9 --></robot>")
        msg = refused(text.encode("latin-1"), "path", tmp_path)  # ... but not other bytes
    else:
        msg = refused((declaration + ROBOT).encode(), "path", tmp_path)
    declared = declaration.split("encoding=")[1][1:].split(declaration.split("encoding=")[1][0])[0]
    assert re.search(rf"URDF declares encoding '{declared}' in its XML declaration, not UTF-8", msg), msg


@pytest.mark.parametrize("declaration", ['<?xml version="1.0" encoding="UTF-8"?>\n',
                                         "<?xml version='1.0' encoding='utf-8' standalone='yes'?>\n"])
def test_a_utf8_declaration_reads(declaration):
    assert from_urdf((declaration + ROBOT).encode()).kinds == ("R", "R")
    assert from_urdf(codecs.BOM_UTF8 + (declaration + ROBOT).encode()).kinds == ("R", "R")


def test_bytes_that_are_not_utf8_are_refused_naming_the_byte():
    data = ROBOT.replace("two", "tw\xe9").encode("latin-1")
    with pytest.raises(RobotFileError, match=rf"not UTF-8 text \(byte 0xE9 at byte {data.index(0xE9)} "):
        from_urdf(data)


def test_load_reads_a_utf8_bom_file_and_refuses_a_utf16_one(tmp_path):
    good, bad = tmp_path / "bom.urdf", tmp_path / "wide.urdf"
    good.write_bytes(codecs.BOM_UTF8 + (DECLARATION + ROBOT).encode())
    bad.write_bytes((DECLARATION + ENTITY).encode("utf-16-be"))
    assert load(str(good)).kinds == ("R", "R")
    with pytest.raises(RobotFileError, match="^" + re.escape(f"{bad}: URDF is UTF-16BE text")):
        load(str(bad))


@pytest.mark.parametrize("doc", [ENTITY, LAUGHS, AMPLIFIED, '<!DOCTYPE robot SYSTEM "robot.dtd">' + ROBOT],
                         ids=["entity", "laughs", "amplified", "system"])
def test_the_parser_itself_refuses_a_dtd(doc):
    """defusedxml, not a pattern searched in the text: the parser refuses the DTD it meets."""
    from symkin.io.xml_text import parse_xml

    for text in (doc, DECLARATION + doc, "\ufeff" + DECLARATION + doc):
        with pytest.raises(RobotFileError, match=DTD):
            parse_xml(text, "", 64)
