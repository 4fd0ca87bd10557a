"""Robot files: the expression grammar (no eval), safe file text, TOML robot and mechanism files, URDF.
"""

from ..lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "RobotFileError": ".grammar", "parse_expr": ".grammar", "parse_number": ".grammar",
    "tokenize": ".grammar", "expr_text": ".grammar", "expr_text_any": ".grammar", "check_name": ".grammar",
    "show_text": ".grammar", "FUNCTIONS": ".grammar", "NAME_PATTERN": ".grammar",
    "RESERVED_NAMES": ".grammar", "MAX_NAME_CHARS": ".grammar", "MAX_FILE_BYTES": ".grammar",
    "MAX_EXPR_CHARS": ".grammar", "MAX_DEPTH": ".grammar", "MAX_POWER": ".grammar", "MAX_DEGREE": ".grammar",
    "MAX_TERMS": ".grammar", "MAX_ROWS": ".grammar", "MAX_NUMBER_EXPONENT": ".grammar",
    "MAX_NUMBER_DIGITS": ".grammar", "MAX_CONSTANT_DIGITS": ".grammar", "read_text": ".safe_text",
    "load_toml": ".safe_text", "name_list": ".safe_text", "toml_string": ".safe_text",
    "from_toml": ".robot_file", "to_toml": ".robot_file", "load": ".robot_file", "from_urdf": ".robot_file",
    "MAX_ANGLE": ".robot_file", "URDFChain": ".urdf", "URDFJoint": ".urdf", "Snap": ".urdf", "SNAP_TOL": ".urdf",
    "SNAP_STEP": ".urdf", "TINY": ".urdf", "MAX_JOINTS": ".urdf", "MAX_LINKS": ".urdf",
    "MAX_XML_DEPTH": ".urdf", "MAX_ABS_NUMBER": ".urdf", "MAX_NUMBER_CHARS": ".urdf", "MAX_EXPONENT": ".urdf",
})
