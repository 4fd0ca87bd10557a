"""What every derivation shares: coordinates and their rates, simplification, determinants and
singular sets, the lecture's LaTeX printer, the result protocol, the program form and code export.
"""

from ..lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "Coordinate": ".coordinates", "Rate": ".coordinates", "coordinates": ".coordinates",
    "coordinate": ".coordinates", "dot": ".coordinates", "time_derivative": ".coordinates",
    "coordinates_of": ".coordinates", "rate_coefficients": ".coordinates", "trig_reduce": ".simplification",
    "trig_reduce_matrix": ".simplification", "simplify": ".simplification",
    "simplify_with": ".simplification", "CHAIN": ".simplification", "is_trig_zero": ".simplification",
    "trig_equal": ".simplification", "cse": ".simplification", "count_ops_cse": ".simplification",
    "block_det": ".determinants", "maximal_minors": ".determinants", "factor_pieces": ".determinants",
    "generic_rank": ".determinants", "numeric_samples": ".determinants", "RANK_TOL": ".determinants",
    "RANK_SAMPLES": ".determinants", "RANK_SEED": ".determinants", "Singularity": ".singular_sets",
    "Conjunction": ".singular_sets", "SingularFamily": ".singular_sets", "SingularSet": ".singular_sets",
    "singular_conditions": ".singular_sets", "split_factors": ".singular_sets",
    "never_zero": ".vanishing", "factors_of": ".vanishing", "LectureLatexPrinter": ".latex",
    "SafeLatexPrinter": ".latex", "latex": ".latex", "quantity": ".latex", "escape_text": ".latex",
    "escape_math": ".latex", "name_latex": ".latex", "compact_index": ".latex", "as_printable": ".latex",
    "MatrixResult": ".results", "ArrayResult": ".results", "FrameVector": ".results",
    "AngularQuantity": ".results", "Program": ".program", "c_code": ".code_export",
    "python_code": ".code_export", "write_c": ".code_export", "write_python": ".code_export",
})
