"""The tree of a URDF's links and joints, checked, and the path of the chain through it (see :mod:`symkin.io.urdf`).

* :func:`read_tree` -- the links and joints of a parsed ``<robot>``, checked
  to form one tree (names, ends, one root, no loop, no xacro);
* :func:`chain_joints` -- the joints from the root link to a tip link.

Examples
--------
>>> import xml.etree.ElementTree as ET
>>> from symkin.io.urdf_tree import chain_joints, read_tree
>>> robot = ET.fromstring(
...     '<robot name="y"><link name="base"/><link name="left"/><link name="right"/>'
...     '<joint name="jl" type="revolute"><parent link="base"/><child link="left"/></joint>'
...     '<joint name="jr" type="revolute"><parent link="base"/><child link="right"/></joint></robot>')
>>> links, joints, child_of, children, root_link = read_tree(robot)
>>> chain_joints(joints, child_of, children, root_link, links, "right")
['jr']
>>> chain_joints(joints, child_of, children, root_link, links, None)
Traceback (most recent call last):
...
symkin.RobotFileError: link 'base' has 2 child joints; pass tip= to choose a branch (the leaf links are 'left', 'right')
"""

from __future__ import annotations

from .grammar import RobotFileError, check_label

__all__ = ["MAX_JOINTS", "MAX_LINKS"]

#: Most ``<joint>`` elements a URDF may hold (a chain of 200 joints already
#: takes minutes of symbolic work; real arms and hands have a few dozen).
MAX_JOINTS = 200
#: Most ``<link>`` elements a URDF may hold.
MAX_LINKS = MAX_JOINTS + 1

_XACRO = "{http://www.ros.org/wiki/xacro}"


def show_name(name) -> str:
    """``repr`` of a name from the file, cut short (messages stay one line).

    Parameters
    ----------
    name : object
        A name as the file gives it (usually a str).

    Returns
    -------
    str
        Its ``repr`` if at most 60 characters, else its first 57 and ``...'``.

    Examples
    --------
    >>> from symkin.io.urdf_tree import show_name
    >>> show_name("tool0"), len(show_name("x" * 100))
    ("'tool0'", 61)
    """
    r = repr(name)
    return r if len(r) <= 60 else r[:57] + "...'"


def _names(elems, what):
    out = {}
    for i, e in enumerate(elems, start=1):
        name = e.get("name")
        if name is None or not name.strip():
            raise RobotFileError(f"<{what}> number {i} has no name")
        check_label(name, f"the name of <{what}> number {i}")
        if name in out:
            raise RobotFileError(f"two <{what}> elements are named {show_name(name)}")
        out[name] = e
    return out


def _end(j, jn, which, links):
    found = j.findall(which)
    if len(found) != 1:
        raise RobotFileError(f"joint {show_name(jn)} needs exactly one <{which} link=...>, has {len(found)}")
    name = found[0].get("link")
    if name is None or not name.strip():
        raise RobotFileError(f"joint {show_name(jn)}: <{which}> has no link name")
    if name not in links:
        raise RobotFileError(f"joint {show_name(jn)} refers to link {show_name(name)}, which is not defined")
    return name


def read_tree(root):
    """``(links, joints, child_of, children, root_link)`` of the checked tree of a parsed ``<robot>``.

    Checks what a serial chain needs of the file: no xacro elements, at most
    :data:`MAX_JOINTS` joints and :data:`MAX_LINKS` links, at least one link,
    unique non-empty names, every joint with one parent and one child that
    are defined links, no link the child of two joints, one root link and
    every link reached from it.

    Parameters
    ----------
    root : xml.etree.ElementTree.Element
        The parsed ``<robot>`` element.

    Returns
    -------
    links : dict
        Link name → ``<link>`` element, in file order.
    joints : dict
        Joint name → ``<joint>`` element, in file order.
    child_of : dict
        Link name → the name of the joint whose child it is (all but the root).
    children : dict
        Link name → the names of the joints whose parent it is (links with any).
    root_link : str
        The one link that is no joint's child.

    Raises
    ------
    symkin.io.grammar.RobotFileError
        Naming what is wrong: a missing or repeated name, an undefined link,
        a loop, several roots, a xacro element, too many elements.

    Examples
    --------
    >>> import xml.etree.ElementTree as ET
    >>> from symkin.io.urdf_tree import read_tree
    >>> robot = ET.fromstring(
    ...     '<robot name="arm"><link name="base"/><link name="upper"/><link name="tool"/>'
    ...     '<joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/></joint>'
    ...     '<joint name="flange" type="fixed"><parent link="upper"/><child link="tool"/></joint></robot>')
    >>> links, joints, child_of, children, root_link = read_tree(robot)
    >>> list(links), list(joints), root_link
    (['base', 'upper', 'tool'], ['shoulder', 'flange'], 'base')
    >>> child_of, children
    ({'upper': 'shoulder', 'tool': 'flange'}, {'base': ['shoulder'], 'upper': ['flange']})
    """
    xacro = next((e for e in root.iter() if str(e.tag).startswith(_XACRO) or str(e.tag).startswith("xacro:")), None)
    if xacro is not None:
        raise RobotFileError(f"URDF holds the xacro element <{str(xacro.tag).replace(_XACRO, 'xacro:')}>: "
                             "expand the file with xacro first")
    link_elems, joint_elems = root.findall("link"), root.findall("joint")
    if len(joint_elems) > MAX_JOINTS:
        raise RobotFileError(f"URDF has {len(joint_elems)} joints; at most {MAX_JOINTS} are read")
    if len(link_elems) > MAX_LINKS:
        raise RobotFileError(f"URDF has {len(link_elems)} links; at most {MAX_LINKS} are read")
    if not link_elems:
        raise RobotFileError(f"URDF robot {show_name(root.get('name', ''))} has no links: an empty <robot> "
                             "(a xacro file expanded without its macros or arguments?)")
    links, joints = _names(link_elems, "link"), _names(joint_elems, "joint")
    child_of, children = {}, {}
    for jn, j in joints.items():
        pl, cl = _end(j, jn, "parent", links), _end(j, jn, "child", links)
        if pl == cl:
            raise RobotFileError(f"joint {show_name(jn)} joins link {show_name(pl)} to itself")
        if cl in child_of:
            raise RobotFileError(f"link {show_name(cl)} is the child of two joints ({show_name(child_of[cl])}, {show_name(jn)}): "
                                 "a closed loop is not a serial chain")
        child_of[cl] = jn
        children.setdefault(pl, []).append(jn)
    roots = [name for name in links if name not in child_of]
    if not roots:
        raise RobotFileError(f"URDF has no root link: every link is a child (the joints form a loop, "
                             f"e.g. joint {show_name(next(iter(joints)))})")
    if len(roots) > 1:
        shown = ", ".join(show_name(r) for r in roots[:4]) + (", ..." if len(roots) > 4 else "")
        raise RobotFileError(f"URDF has {len(roots)} root links ({shown}): a chain needs one; "
                             "attach the others with joints or remove them")
    reached, stack = {roots[0]}, [roots[0]]
    while stack:
        for jn in children.get(stack.pop(), ()):
            c = joints[jn].find("child").get("link")
            reached.add(c)
            stack.append(c)
    lost = next((name for name in links if name not in reached), None)
    if lost is not None:
        raise RobotFileError(f"link {show_name(lost)} (joint {show_name(child_of[lost])}) is not connected to the root "
                             f"link {show_name(roots[0])}: its joints form a loop")
    return links, joints, child_of, children, roots[0]


def chain_joints(joints, child_of, children, root_link, links, tip):
    """The joints from the root to ``tip`` (or to the only leaf), in order.

    Parameters
    ----------
    joints, child_of, children, root_link, links
        The tree as :func:`read_tree` returns it.
    tip : str or None
        The name of the link the chain ends in; ``None`` follows the tree to
        its only leaf.

    Returns
    -------
    list of str
        The names of the joints from ``root_link`` to the tip, fixed ones
        included.

    Raises
    ------
    symkin.io.grammar.RobotFileError
        ``tip`` is not a link name of the file or is the root link, or, with
        no ``tip``, the tree branches (the message lists the leaf links).

    Examples
    --------
    >>> import xml.etree.ElementTree as ET
    >>> from symkin.io.urdf_tree import chain_joints, read_tree
    >>> robot = ET.fromstring(
    ...     '<robot name="arm"><link name="base"/><link name="upper"/><link name="tool"/>'
    ...     '<joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/></joint>'
    ...     '<joint name="flange" type="fixed"><parent link="upper"/><child link="tool"/></joint></robot>')
    >>> links, joints, child_of, children, root_link = read_tree(robot)
    >>> chain_joints(joints, child_of, children, root_link, links, None)
    ['shoulder', 'flange']
    >>> chain_joints(joints, child_of, children, root_link, links, "upper")
    ['shoulder']
    """
    child = {jn: j.find("child").get("link") for jn, j in joints.items()}
    if tip is not None:
        if not isinstance(tip, str):
            raise RobotFileError(f"tip must be a link name, not {type(tip).__name__}")
        if tip not in links:
            shown = ", ".join(show_name(x) for x in list(links)[:8]) + (", ..." if len(links) > 8 else "")
            raise RobotFileError(f"tip {show_name(tip)} is not a link of this URDF (links: {shown})")
        if tip == root_link:
            raise RobotFileError(f"tip {show_name(tip)} is the root link: the chain would have no joints")
        order, link = [], tip
        while link != root_link:
            order.append(child_of[link])
            link = joints[child_of[link]].find("parent").get("link")
        return order[::-1]
    order, link = [], root_link
    while children.get(link):
        kids = children[link]
        if len(kids) > 1:
            leaves = [name for name in links if name not in children]
            shown = ", ".join(show_name(x) for x in leaves[:6]) + (", ..." if len(leaves) > 6 else "")
            raise RobotFileError(f"link {show_name(link)} has {len(kids)} child joints; pass tip= to choose a branch "
                                 f"(the leaf links are {shown})")
        order.append(kids[0])
        link = child[kids[0]]
    return order
