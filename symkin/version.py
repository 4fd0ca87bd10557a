"""The version of symkin (one place: the package, the command and the documents read it)."""

__version__ = "0.1.0"
