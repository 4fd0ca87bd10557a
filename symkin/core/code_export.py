"""Export results as standalone code: a C function (``.c`` + ``.h``), a Python module.

Both are generated with SymPy's own printers (``C99CodePrinter``, ``pycode``)
after common-subexpression elimination, and depend on nothing of symkin:
the C needs only ``<math.h>``, the Python module only ``math``. The C is
strict C99 that also compiles as C++ (clean under ``-Wall -Wextra
-pedantic`` with gcc, clang, g++ and clang++), and its header carries an
``extern "C"`` guard, so C++ code can include it and link the C object.

Examples
--------
>>> import sympy as sp
>>> from symkin.core.code_export import c_code, python_code
>>> x = sp.Symbol("x")
>>> c, h = c_code("twice_sin", [x], sp.Matrix([2*sp.sin(x), 0]))
>>> "void twice_sin(const double *in, double *out)" in h
True
>>> ns = {}
>>> exec(python_code("twice_sin", [x], sp.Matrix([2*sp.sin(x), 0])), ns)
>>> ns["twice_sin"](0.5)
[0.958851077208406, 0.0]
"""

from __future__ import annotations

import keyword
import os
import re

import sympy as sp
from sympy.printing.c import get_math_macros
from sympy.printing.pycode import pycode

from ..output import printable, write_text
from ..numeric.functions import c_kernel_body, prepare, prepare_program
from ..errors import InputError

__all__ = ["c_code", "python_code", "write_c", "write_python"]

_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")

#: C and C++ keywords, names the generated functions use (in, out, n, i) and <math.h> functions:
#: not usable as function names.
_C_RESERVED = frozenset("""
    auto break case char const continue default do double else enum extern float for goto if inline int long
    register restrict return short signed sizeof static struct switch typedef union unsigned void volatile while
    _Bool _Complex _Imaginary alignas alignof and and_eq asm bitand bitor bool catch char16_t char32_t class
    compl constexpr const_cast decltype delete dynamic_cast explicit export false friend mutable namespace new
    noexcept not not_eq nullptr operator or or_eq private protected public reinterpret_cast static_assert
    static_cast template this thread_local throw true try typeid typename using virtual wchar_t xor xor_eq
    main in out n i size_t acos acosh asin asinh atan atan2 atanh cbrt ceil cos cosh erf erfc exp exp2 expm1
    fabs floor fma fmax fmin fmod hypot log log10 log1p log2 pow round sin sinh sqrt tan tanh tgamma trunc
""".split())


def _math_macros() -> dict:
    """<math.h> constants SymPy's C printer uses (M_PI, ...) and their values: POSIX, not C99."""
    values: dict = {}
    for value, name in get_math_macros().items():  # some names twice (sqrt(2) and Sqrt(2)): the first
        values.setdefault(name, sp.N(value, 21))
    return values


_MATH_MACROS = _math_macros()


def _check_name(name: str, c: bool = False) -> str:
    if (not isinstance(name, str) or not _NAME.match(name) or keyword.iskeyword(name)
            or (c and name in _C_RESERVED)):
        raise InputError(f"function name {name!r} must be a C/Python identifier "
                         "(not a keyword, nor a name the C code or <math.h> uses)")
    return name


def _macro_defs(body: str) -> str:
    """``#define``s, where missing, of the math.h constants ``body`` uses (strict C99 lacks them)."""
    used = [n for n in sorted(_MATH_MACROS) if re.search(rf"\b{n}\b", body)]
    return "".join(f"#ifndef {n}\n#define {n} {_MATH_MACROS[n]}\n#endif\n" for n in used)


def _c_comment(text: str) -> str:
    """Text from symbol names made inert inside a C ``/* ... */`` comment (no ``*/``, one line, ASCII)."""
    shown = printable(text).replace("\n", "\\n").replace("\r", "\\r")
    shown = "".join(ch if ch.isascii() else ascii(ch)[1:-1] for ch in shown)
    return shown.replace("*/", "*\\/").replace("/*", "/\\*")


def _py_docstring(text: str) -> str:
    """Text from symbol names made inert inside a Python ``\"\"\" ... \"\"\"`` docstring."""
    shown = printable(text).replace("\\", "\\\\").replace("\n", "\\n").replace("\r", "\\r")
    return shown.replace('"', '\\"')


def _describe(flat, shape) -> str:
    ins = ", ".join(f"in[{i}] = {s}" for i, s in enumerate(flat))
    if shape:
        outs = f"out: {'x'.join(map(str, shape))} values, row-major"
    else:
        outs = "out[0]: the value"
    return ins, outs


def c_code(name: str, args, expr, params=None) -> tuple[str, str]:
    """C source and header of ``name(in, out)`` and ``name_batch(n, in, out)``.

    Parameters
    ----------
    name : str
        A C identifier.
    args, expr, params
        As in :func:`symkin.lambdify`.

    Returns
    -------
    (c_source, header) : tuple of str
        Strict C99, also valid C++; the header declares both functions
        inside an ``extern "C"`` guard.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.core.code_export import c_code
    >>> x = sp.Symbol("x")
    >>> c, h = c_code("half_turn", [x], x + sp.pi)
    >>> 'extern "C"' in h, "#define M_PI 3.14159265358979323846" in c
    (True, True)
    """
    _check_name(name, c=True)
    flat, spec, entries, shape, statements = _prepared(args, expr, params)
    ins, outs = _describe(flat, shape)
    guard = f"{name.upper()}_H"
    ins, outs = _c_comment(ins), _c_comment(outs)
    header = f"""/* Generated by symkin: {name}. Inputs: {ins}. Output {outs}. */
#ifndef {guard}
#define {guard}
#include <stddef.h>

#define {name.upper()}_N_IN {len(flat)}
#define {name.upper()}_N_OUT {len(entries)}

#ifdef __cplusplus
extern "C" {{
#endif

void {name}(const double *in, double *out);
void {name}_batch(size_t n, const double *in, double *out);

#ifdef __cplusplus
}}
#endif

#endif
"""
    body = c_kernel_body(flat, entries, cse=statements)
    if "in[" not in body:  # constant entries only: no warning for the unused input
        body = "    (void)in;\n" + body
    source = f"""/* Generated by symkin: {name}. Inputs: {ins}. Output {outs}. */
#include <math.h>
{_macro_defs(body)}#include "{name}.h"

void {name}(const double *in, double *out) {{
{body}
}}

void {name}_batch(size_t n, const double *in, double *out) {{
    for (size_t i = 0; i < n; i++) {name}(in + i * {len(flat)}, out + i * {len(entries)});
}}
"""
    return source, header


def _prepared(args, expr, params):
    """``prepare``, plus the statements of a program form (``None`` for a closed form)."""
    from .program import Program

    if isinstance(expr, Program):
        flat, spec, entries, shape, reps = prepare_program(args, expr, params)
        return flat, spec, entries, shape, (reps, entries)
    return (*prepare(args, expr, params), None)


def python_code(name: str, args, expr, params=None) -> str:
    """Source of a Python function ``name(*args)`` using only ``math``.

    Sequence arguments are unpacked from a sequence; the result is a float
    (scalar), a list (vector) or a list of row lists (matrix).
    """
    _check_name(name)
    flat, spec, entries, shape, statements = _prepared(args, expr, params)
    dummies = [sp.Symbol(f"_in{i}") for i in range(len(flat))]
    sub = dict(zip(flat, dummies))
    if statements is None:
        reps, reduced = sp.cse([e.xreplace(sub) for e in entries])
    else:  # a program form: its named intermediates are the statements
        reps = [(v, e.xreplace(sub)) for v, e in statements[0]]
        reduced = [e.xreplace(sub) for e in statements[1]]
    params_txt, unpack, pos = [], [], 0
    for k, (label, n) in enumerate(spec):
        if n is None:
            params_txt.append(f"a{k}")
            unpack.append(f"    {dummies[pos]} = float(a{k})")
            pos += 1
        else:
            params_txt.append(f"a{k}")
            names = ", ".join(str(d) for d in dummies[pos:pos + n])
            unpack.append(f"    {names}{',' if n == 1 else ''} = (float(v) for v in a{k})")
            pos += n
    ins, outs = _describe(flat, shape)
    lines = ['"""Generated by symkin (no symkin needed to run it)."""', "", "import math", "", "",
             f"def {name}({', '.join(params_txt)}):",
             f'    """Inputs: {_py_docstring(", ".join(lbl for lbl, _ in spec))}. Output {_py_docstring(outs)}."""']
    lines += unpack
    for s, e in reps:
        lines.append(f"    {s} = {pycode(e)}")
    vals = [pycode(sp.Float(e) if e.is_number else e) for e in reduced]
    if not shape:
        lines.append(f"    return {vals[0]}")
    elif len(shape) == 1 or 1 in shape and len(shape) == 2 and shape[1] == 1:
        lines.append(f"    return [{', '.join(vals)}]")
    else:
        r, c = shape
        rows = ["[" + ", ".join(vals[i * c:(i + 1) * c]) + "]" for i in range(r)]
        lines.append("    return [" + ", ".join(rows) + "]")
    return "\n".join(lines) + "\n"


def write_c(directory, name: str, args, expr, params=None) -> tuple[str, str]:
    """Write ``name.c`` and ``name.h`` into ``directory``; returns their paths."""
    c, h = c_code(name, args, expr, params)
    paths = (os.path.join(directory, f"{name}.c"), os.path.join(directory, f"{name}.h"))
    for path, text in zip(paths, (c, h)):
        write_text(path, text)
    return paths


def write_python(path, name: str, args, expr, params=None) -> str:
    """Write a standalone Python module defining ``name``; returns the path."""
    return write_text(path, python_code(name, args, expr, params))
