"""Exported C: strict C99 under gcc and clang, valid C++, callable from C++ through its header."""

import os
import shutil
import subprocess

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import coordinates, robots
from symkin.core.code_export import c_code, write_c
from support import EXACT_TOL

pytestmark = [pytest.mark.numeric, pytest.mark.slow]  # gcc, clang, g++ on exported C

STRICT = ["-Wall", "-Wextra", "-pedantic", "-Werror"]

#: (label, compiler, flags to compile the exported .c)
COMPILERS = [
    ("gcc", "gcc", ["-x", "c", "-std=c99"]),
    ("clang", "clang", ["-x", "c", "-std=c99"]),
    ("g++", "g++", ["-x", "c++", "-std=c++11"]),
    ("clang++", "clang++", ["-x", "c++", "-std=c++11"]),
    ("g++17", "g++", ["-x", "c++", "-std=c++17"]),
]


def _need(cc):
    """The compiler's path; skip (fail under CI, whose .ci/run installs it) when it is missing."""
    path = shutil.which(cc)
    if path is None:
        if os.environ.get("CI"):
            pytest.fail(f"{cc} must be installed in CI (.ci/run installs clang and g++)")
        pytest.skip(f"{cc} is not installed here (CI installs it; locally: apt-get install clang g++)")
    return path


def _exports():
    """Functions whose code exercises the printer: a full Jacobian, constants only, math.h names and macros."""
    ch = robots.puma560()
    x, y = coordinates("x y")
    return {
        "puma_jacobian": ([ch.coordinates], ch.jacobian().matrix, ch.parameters),
        "constants": ([x], sp.Matrix([[1, 0], [sp.pi, -2]]), None),  # input unused: no -Wunused-parameter
        "special": ([x, y], sp.Matrix([sp.Abs(x) + sp.sign(y) + sp.atan2(y, x) + sp.Max(x, y),
                                       sp.pi * x + sp.E * y + sp.sqrt(2) * x + x / sp.sqrt(2) + sp.pi / 2,
                                       sp.exp(x) * sp.log(2) + 2 * y / sp.pi + sp.cbrt(x ** 2 + 1)]), None),
    }


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    d = tmp_path_factory.mktemp("export")
    funcs = _exports()
    for name, (args, expr, params) in funcs.items():
        write_c(str(d), name, args, expr, params)
    return d, funcs


def test_header_has_an_extern_c_guard():
    x, = coordinates("x")
    _, h = c_code("twice", [x], 2 * x)
    assert '#ifdef __cplusplus\nextern "C" {\n#endif' in h
    assert "#ifdef __cplusplus\n}\n#endif" in h
    i, j, k = h.index('extern "C"'), h.index("void twice("), h.index("void twice_batch(")
    assert i < j < k < h.rindex("#ifdef __cplusplus") < h.rindex("#endif")


@pytest.mark.parametrize("label, cc, flags", COMPILERS, ids=[c[0] for c in COMPILERS])
@pytest.mark.parametrize("name", ["puma_jacobian", "constants", "special"])
def test_exported_c_compiles_cleanly(exported, label, cc, flags, name, tmp_path):
    d, _ = exported
    exe = _need(cc)
    p = subprocess.run([exe, *flags, *STRICT, "-c", str(d / f"{name}.c"), "-o", str(tmp_path / "o.o")],
                       capture_output=True, text=True)
    assert p.returncode == 0, f"{label}:\n{p.stderr}"


CALLER = r"""
#include <cstdio>
#include <vector>
#include "puma_jacobian.h"
#include "special.h"

int main() {
    const double q[] = {@Q@};
    const std::size_t n = sizeof q / sizeof q[0] / PUMA_JACOBIAN_N_IN;
    std::vector<double> jac(n * PUMA_JACOBIAN_N_OUT);
    puma_jacobian_batch(n, q, jac.data());
    double one[PUMA_JACOBIAN_N_OUT];
    puma_jacobian(q, one);  /* the single call agrees with the first batch entry */
    for (int k = 0; k < PUMA_JACOBIAN_N_OUT; k++) if (one[k] != jac[k]) return 3;
    const double xy[] = {@XY@};
    double s[SPECIAL_N_OUT];
    special(xy, s);
    for (double v : jac) std::printf("%.17g\n", v);
    for (double v : s) std::printf("%.17g\n", v);
    return 0;
}
"""

#: (label, compiler of the exported .c and its flags, C++ compiler of the caller and linker)
LINKS = [
    ("gcc+g++", "gcc", ["-x", "c", "-std=c99"], "g++"),
    ("clang+clang++", "clang", ["-x", "c", "-std=c99"], "clang++"),
    ("all g++", "g++", ["-x", "c++", "-std=c++11"], "g++"),
    ("gcc+clang++", "gcc", ["-x", "c", "-std=c99"], "clang++"),
]


@pytest.mark.parametrize("label, cc, flags, cxx", LINKS, ids=[c[0] for c in LINKS])
def test_cxx_caller_links_the_exported_c_and_gets_the_values(exported, label, cc, flags, cxx, tmp_path, rng):
    d, funcs = exported
    cc_exe, cxx_exe = _need(cc), _need(cxx)
    Q = rng.uniform(-3, 3, (5, 6))
    xy = np.array([0.7, -1.2])
    caller = tmp_path / "caller.cpp"
    caller.write_text(CALLER.replace("@Q@", ", ".join(map(repr, Q.ravel().tolist())))
                      .replace("@XY@", ", ".join(map(repr, xy.tolist()))))
    objs = []
    for name in ("puma_jacobian", "special"):
        obj = tmp_path / f"{name}.o"
        p = subprocess.run([cc_exe, *flags, *STRICT, "-O2", "-c", str(d / f"{name}.c"), "-o", str(obj)],
                           capture_output=True, text=True)
        assert p.returncode == 0, p.stderr
        objs.append(str(obj))
    exe = tmp_path / "caller"
    p = subprocess.run([cxx_exe, "-std=c++11", *STRICT, f"-I{d}", str(caller), *objs, "-o", str(exe), "-lm"],
                       capture_output=True, text=True)
    assert p.returncode == 0, f"{label}: the C++ caller does not compile or link (extern \"C\"?):\n{p.stderr}"
    run = subprocess.run([str(exe)], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, f"rc={run.returncode} (3: single call differs from the batch)"
    got = np.array([float(v) for v in run.stdout.split()])
    ch_args, J, params = funcs["puma_jacobian"]
    ref_j = symkin.lambdify(ch_args, J, params=params)(Q).ravel()
    args, expr, _ = funcs["special"]
    ref_s = symkin.lambdify(args, expr)(*xy).ravel()
    exact_s = np.array(expr.subs(dict(zip(args, xy))).evalf(30), dtype=float).ravel()
    assert got.shape == (ref_j.size + ref_s.size,)
    assert np.allclose(got[:ref_j.size], ref_j, atol=EXACT_TOL, rtol=0)
    assert np.allclose(got[ref_j.size:], exact_s, atol=EXACT_TOL, rtol=0)
    assert np.allclose(ref_s, exact_s, atol=EXACT_TOL, rtol=0)


@pytest.mark.parametrize("name", ["double", "class", "new", "sin", "pow", "in", "out", "n", "i", "main"])
def test_c_export_refuses_names_that_do_not_compile(name):
    x, = coordinates("x")
    with pytest.raises(ValueError, match="identifier"):
        c_code(name, [x], x)


def test_math_constants_defined_only_where_used():
    x, = coordinates("x")
    c, _ = c_code("f", [x], sp.pi * x + sp.sqrt(2))
    assert "#ifndef M_PI\n#define M_PI 3.14159265358979323846\n#endif" in c
    assert "#define M_SQRT2 1.41421356237309504880" in c and "M_E " not in c
    c, _ = c_code("g", [x], 2 * x)
    assert "#ifndef" not in c
