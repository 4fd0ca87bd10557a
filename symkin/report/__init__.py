"""Documents: the width estimate, the layout, :class:`Derivation` (LaTeX / Markdown / text), the
derivations of serial arms and Euler sequences, loop documents, Jupyter display and its safe Markdown.
"""

from ..lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "tex_width": ".tex_width", "Layout": ".layout", "Row": ".layout", "entry_label": ".layout",
    "Derivation": ".document", "Tex": ".document", "PAGE_WIDTHS": ".document",
    "robot_derivation": ".lecture_documents", "euler_derivation": ".lecture_documents",
    "dh_table_latex": ".lecture_documents", "dh_table_text": ".lecture_documents",
    "dh_table_markdown": ".lecture_documents", "frame_tex": ".lecture_documents",
    "WHAT": ".lecture_documents", "derivation": ".loop_documents", "init_printing": ".jupyter",
    "lecture_printer": ".jupyter", "lecture_latex": ".jupyter",
    "escape_markdown": ".markdown", "markdown_math": ".markdown", "inline_math": ".markdown",
})
