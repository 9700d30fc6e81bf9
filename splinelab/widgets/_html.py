"""Names of readouts as HTML: sub- and superscripts for the notation of the lessons."""

from __future__ import annotations

import re
from html import escape

_SUBSCRIPT = re.compile(r"_(\{[^}]*\}|\([^)]*\)|[A-Za-z0-9]+(?:[+-][A-Za-z0-9]+)?)")
_SUPERSCRIPT = re.compile(r"\^(\{[^}]*\}|\([^)]*\)|[A-Za-z0-9]+)")


def _scripts(html: str) -> str:
    """``_x`` and ``^x`` of (escaped) text as ``<sub>``/``<sup>``, minus signs as −.

    The script is one word, a word ``±`` a word (``P_i+1``, ``P_N-1``), ``(…)`` or
    ``{…}`` (whose braces go).
    """

    def script(tag):
        def replace(match):
            body = match[1][1:-1] if match[1].startswith("{") else match[1]
            return f"<{tag}>{body.replace('-', '−')}</{tag}>"

        return replace

    html = _SUPERSCRIPT.sub(script("sup"), _SUBSCRIPT.sub(script("sub"), html))
    html = html.replace(" - ", " − ").replace("(1-t)", "(1−t)")
    return html.replace("&#x27;(", "′(")  # c'(t) as c′(t)


def readout_name_html(name: str) -> str:
    """A readout's name as HTML: ``P_i+1`` as P<sub>i+1</sub>, ``B_i^N(t)`` as
    B<sub>i</sub><sup>N</sup>(t)."""
    return _scripts(escape(name))
