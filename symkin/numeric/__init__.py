"""Numbers from expressions: lambdify dispatch, :class:`NumericFunction`, C kernels and their build cache,
JAX / PyTorch / CasADi array functions, sweeps over grids. Knows no robots.
"""

from ..lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "lambdify": ".dispatch", "NumericFunction": ".functions", "RECIPE_VERSION": ".functions",
    "from_recipe": ".functions", "as_real_array": ".functions", "build_c": ".functions",
    "c_available": ".functions", "CompileError": ".functions", "prepare": ".functions",
    "prepare_program": ".functions", "param_map": ".functions", "c_kernel_body": ".functions",
    "c_block_body": ".functions", "C_FLAGS": ".c_build", "C_BLOCK": ".c_build", "compiler": ".c_build",
    "cache_dir": ".c_cache", "extension_source": ".c_build", "load_extension": ".c_build",
    "ArrayFunction": ".array_backends", "array_function": ".array_backends",
    "casadi_function": ".array_backends", "CasadiCall": ".array_backends", "BACKENDS": ".array_backends",
    "require": ".array_backends", "SweepResult": ".sweep", "sweep": ".sweep", "memory_mb": ".sweep",
})
