r"""Two details of how :class:`symkin.LectureLatexPrinter` sets a formula, as the lecture's slides do.

* A sum is not printed with a subtracted term first where an added one can
  lead (``c_{2} l_{2} - s_{1} l_{1}``): :func:`positive_first`.
* ``\left( … \right)`` only around tall content (fractions, roots,
  matrices); around letters, indices and dotted rates plain parentheses, as
  eq. 18's ``(\dot{\theta}_{1} + \dot{\theta}_{2})``: :func:`plain_parentheses`.

Neither changes the expression, only its printing.

Examples
--------
>>> from symkin.core.latex_layout import plain_parentheses
>>> print(plain_parentheses(r"s_{1} \left(\dot{\theta}_{2} + \dot{\theta}_{3}\right) \left(\frac{a}{2}\right)"))
s_{1} (\dot{\theta}_{2} + \dot{\theta}_{3}) \left(\frac{a}{2}\right)
"""

from __future__ import annotations

import re

__all__ = ["positive_first", "plain_parentheses"]


def positive_first(terms, key):
    """``terms`` with an added term first, if the leading group of ``key`` has one.

    Parameters
    ----------
    terms : list of Expr
        The terms of a sum in printing order.
    key : callable
        The grouping the order must keep (the printer's: by first joint rate).

    Returns
    -------
    list of Expr
        The same terms; if the first is subtracted, the first added one of
        the same ``key`` moved before it.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.core.latex_layout import positive_first
    >>> a, b = sp.symbols("a b")
    >>> positive_first([-a, b], key=lambda t: 0), positive_first([-a, -b], key=lambda t: 0)
    ([b, -a], [-a, -b])
    """
    if not terms or not terms[0].could_extract_minus_sign():
        return terms
    lead = key(terms[0])
    for k, t in enumerate(terms):
        if key(t) != lead:
            break
        if not t.could_extract_minus_sign():
            return [t] + terms[:k] + terms[k + 1:]
    return terms


_DELIMS = re.compile(r"\\(left|right)(?![A-Za-z])\s*(\\[{}|]|\\[A-Za-z]+|.)")
#: Content that needs a delimiter grown to its height.
_TALL = re.compile(r"\\(?:frac|dfrac|tfrac|sqrt|begin|sum|prod|int|oint|binom|overset|underset|substack|"
                   r"left|middle|overbrace|underbrace|stackrel)(?![A-Za-z])")
_PLAIN = {"(": ")"}  # brackets stay SymPy's (lists, ``mat_delim="["``)


def plain_parentheses(tex: str) -> str:
    r"""``\left(x\right)`` → ``(x)`` where the content is not tall (innermost first).

    Parameters
    ----------
    tex : str
        Math-mode LaTeX.

    Returns
    -------
    str
        ``tex`` with every ``\left( … \right)`` pair around content without
        fractions, roots, matrices, big operators or a grown pair inside
        made plain. Unbalanced or mismatched ``\left``/``\right`` (trusted
        names given through ``symbol_names``) leave the string as it is.

    Examples
    --------
    >>> from symkin.core.latex_layout import plain_parentheses
    >>> print(plain_parentheses(r"\left(x + \left(y\right)\right) \left(\sqrt{x}\right) \left(z"))
    \left(x + \left(y\right)\right) \left(\sqrt{x}\right) \left(z
    >>> print(plain_parentheses(r"\left(x + \left(y\right)\right) \left(\sqrt{x}\right)"))
    (x + (y)) \left(\sqrt{x}\right)
    """
    if r"\left" not in tex:
        return tex
    stack, pos = [[]], 0  # the pieces of each open \left group, the outermost (the whole) first
    for m in _DELIMS.finditer(tex):
        stack[-1].append(tex[pos:m.start()])
        pos = m.end()
        if m.group(1) == "left":
            stack.append([m.group(2)])
            continue
        if len(stack) < 2:
            return tex
        left, *body = stack.pop()
        inner = "".join(body)
        if _PLAIN.get(left) == m.group(2) and not _TALL.search(inner):
            if inner.endswith(" ") and not inner.endswith("\\ "):  # SymPy's "\cos{\left(x \right)}"
                inner = inner[:-1]
            stack[-1].append(left + inner + m.group(2))
        else:
            stack[-1].append(r"\left%s%s\right%s" % (left, inner, m.group(2)))
    if len(stack) != 1:
        return tex
    return "".join(stack[0]) + tex[pos:]
