"""A planted extension module: the expected init function, a marker when imported, 42 for every output."""

import subprocess
import sysconfig
import textwrap

from symkin.numeric.c_build import compiler


def foreign_module(path, modname, marker):
    """A module with the expected init function that leaves a marker when imported and computes 42."""
    src = path.with_suffix(".c")
    src.write_text(textwrap.dedent(f"""
        #define PY_SSIZE_T_CLEAN
        #include <Python.h>
        #include <stdio.h>
        static PyObject *eval(PyObject *self, PyObject *const *args, Py_ssize_t n) {{
            Py_buffer b; if (PyObject_GetBuffer(args[1], &b, PyBUF_WRITABLE) < 0) return NULL;
            for (Py_ssize_t i = 0; i < b.len / 8; i++) ((double *)b.buf)[i] = 42;
            PyBuffer_Release(&b); Py_RETURN_NONE;
        }}
        static PyMethodDef m[] = {{{{"eval", (PyCFunction)(void (*)(void))eval, METH_FASTCALL, ""}},
                                  {{NULL, NULL, 0, NULL}}}};
        static struct PyModuleDef d = {{PyModuleDef_HEAD_INIT, "{modname}", NULL, -1, m}};
        PyMODINIT_FUNC PyInit_{modname}(void) {{
            FILE *f = fopen("{marker}", "w"); if (f) {{ fputs("planted code ran", f); fclose(f); }}
            return PyModule_Create(&d);
        }}
    """))
    cmd = [compiler(), "-shared", "-fPIC", f"-I{sysconfig.get_paths()['include']}", str(src), "-o", str(path)]
    subprocess.run(cmd, check=True, capture_output=True)
