"""The two kinds of question, a choice and a number, and how each is shown (see ``quiz``)."""

from __future__ import annotations

import hashlib
import html
import json
from dataclasses import dataclass

__all__ = ["Choice", "Number"]

_BOX = (
    "border-left: 6px solid #2166ac; background: #eef3fa; padding: 0.4em 0.8em; "
    "margin: 0.3em 0; max-width: 52em;"
)
_RIGHT, _WRONG = "#1b7837", "#b2182b"


def _key_id(text: str) -> str:
    """A short identifier that depends only on the question (stable for nbval)."""
    return "splinelab-quiz-" + hashlib.sha1(text.encode()).hexdigest()[:10]


@dataclass(frozen=True)
class Choice:
    """A multiple-choice question: ``options[answer]`` is right; ``why[i]`` explains option i."""

    question: str
    options: tuple[str, ...]
    answer: int
    why: tuple[str, ...]

    def __post_init__(self):
        if len(self.options) < 2:
            raise ValueError(f"a choice needs at least two options, got {len(self.options)}")
        if len(self.why) != len(self.options):
            raise ValueError(
                f"why needs one explanation per option: {len(self.options)} options, "
                f"got {len(self.why)}"
            )
        if not 0 <= self.answer < len(self.options):
            raise ValueError(
                f"answer must index an option (0 … {len(self.options) - 1}), got {self.answer}"
            )

    def __repr__(self) -> str:
        lines = [f"Question: {self.question}"]
        lines += [f"  ({chr(97 + i)}) {option}" for i, option in enumerate(self.options)]
        lines.append("Open an option in the rendered output to see whether it is right.")
        return "\n".join(lines)

    def _repr_html_(self) -> str:
        items = []
        for i, (option, why) in enumerate(zip(self.options, self.why, strict=True)):
            right = i == self.answer
            verdict = (
                f'<b style="color: {_RIGHT}">✔ Right.</b>'
                if right
                else f'<b style="color: {_WRONG}">✘ Not this one.</b>'
            )
            items.append(
                '<details style="margin: 0.2em 0;">'
                f'<summary style="cursor: pointer;">({chr(97 + i)}) {html.escape(option)}</summary>'
                f'<div style="margin: 0.2em 0 0.4em 1.6em;">{verdict} {html.escape(why)}</div>'
                "</details>"
            )
        return (
            f'<div class="splinelab-quiz" style="{_BOX}">'
            f"<p><b>Question.</b> {html.escape(self.question)}</p>"
            f"<p><i>Choose, then click your option to check it.</i></p>{''.join(items)}</div>"
        )


@dataclass(frozen=True)
class Number:
    """A question with a numerical answer, right within ``tolerance``.

    ``mistakes`` pairs typical wrong numbers with a hint that names the mistake; ``explain``
    is shown once the answer is right (and in the folded answer where no script runs).
    """

    question: str
    answer: float
    explain: str
    tolerance: float = 1e-3
    mistakes: tuple[tuple[float, str], ...] = ()

    def __post_init__(self):
        if not self.tolerance > 0:
            raise ValueError(f"tolerance must be positive, got {self.tolerance}")

    def __repr__(self) -> str:
        return (
            f"Question: {self.question}\n"
            "Type your number into the box of the rendered output and press Check."
        )

    def _repr_html_(self) -> str:
        ident = _key_id(self.question)
        data = json.dumps(
            {
                "answer": self.answer,
                "tolerance": self.tolerance,
                "explain": self.explain,
                "mistakes": [[value, hint] for value, hint in self.mistakes],
            }
        )
        script = _NUMBER_SCRIPT.replace("IDENT", ident)
        return (
            f'<div class="splinelab-quiz" id="{ident}" data-quiz="{html.escape(data)}" '
            f'style="{_BOX}"><p><b>Question.</b> {html.escape(self.question)}</p>'
            '<details class="splinelab-quiz-fallback"><summary style="cursor: pointer;">'
            "Answer (work it out first)</summary>"
            f"<p>{_format(self.answer)}: {html.escape(self.explain)}</p></details></div>"
            f"<script>{script}</script>"
        )


def _format(value: float) -> str:
    return f"{value:.6g}"


# Builds the input box and the Check button; a fraction such as 1/3 is accepted. Runs once
# per copy of the output (JupyterLab can show an output twice, e.g. in the slideshow).
_NUMBER_SCRIPT = """
(function () {
  document.querySelectorAll('#IDENT').forEach(function (box) {
    if (box.dataset.ready) { return; }
    box.dataset.ready = '1';
    var quiz = JSON.parse(box.dataset.quiz);
    var fallback = box.querySelector('.splinelab-quiz-fallback');
    if (fallback) { fallback.remove(); }
    var row = document.createElement('p');
    var input = document.createElement('input');
    input.type = 'text'; input.size = 12; input.placeholder = 'your number';
    var button = document.createElement('button');
    button.textContent = 'Check';
    button.style.marginLeft = '0.5em';
    var verdict = document.createElement('span');
    verdict.style.marginLeft = '0.8em';
    row.append(input, button, verdict);
    box.append(row);
    function parse(text) {
      var parts = text.trim().replace(',', '.').split('/');
      if (parts.length > 2 || parts[0] === '') { return NaN; }
      var value = Number(parts[0]);
      return parts.length === 2 ? value / Number(parts[1]) : value;
    }
    function near(a, b) { return Math.abs(a - b) <= quiz.tolerance; }
    function check() {
      var value = parse(input.value);
      if (!isFinite(value)) {
        verdict.style.color = '#b2182b';
        verdict.textContent = 'Type a number, e.g. 0.25 or 1/4.';
        return;
      }
      if (near(value, quiz.answer)) {
        verdict.style.color = '#1b7837';
        verdict.textContent = '\\u2714 Right: ' + quiz.explain;
        return;
      }
      var hint = 'not quite; check your working.';
      quiz.mistakes.forEach(function (m) { if (near(value, m[0])) { hint = m[1]; } });
      verdict.style.color = '#b2182b';
      verdict.textContent = '\\u2718 ' + value + ': ' + hint;
    }
    button.addEventListener('click', check);
    input.addEventListener('keydown', function (e) { if (e.key === 'Enter') { check(); } });
  });
})();
"""
