"""The lesson parameters an explorer offers, and the ipywidgets control of each."""

from __future__ import annotations

from dataclasses import dataclass

import ipywidgets
import numpy as np

from .._validation import as_int, as_real

__all__ = ["Slider", "Choice", "Toggle"]

#: The longest description that fits the controls' fixed label column (80 px); a longer
#: one gets the width it needs instead of an ellipsis ("view angl…").
LABEL_COLUMN = 10


def _description(label: str) -> dict:
    style = {"description_width": "initial"} if len(label) > LABEL_COLUMN else {}
    return {"description": label, "style": style}


@dataclass(frozen=True)
class Slider:
    """A number in ``[low, high]`` (an integer if ``integer``), set with a slider."""

    name: str
    low: float
    high: float
    step: float
    default: float
    label: str = ""
    integer: bool = False

    def validate(self, value):
        value = as_int(value, self.name) if self.integer else as_real(value, self.name)
        if not self.low <= value <= self.high:
            raise ValueError(f"{self.name} must lie in [{self.low}, {self.high}], got {value!r}")
        return value

    def make_widget(self, value) -> ipywidgets.Widget:
        kind = ipywidgets.IntSlider if self.integer else ipywidgets.FloatSlider
        options = {} if self.integer else {"readout_format": ".2f"}
        return kind(
            value=value,
            min=self.low,
            max=self.high,
            step=self.step,
            continuous_update=True,
            **_description(self.label or self.name),
            **options,
        )


@dataclass(frozen=True)
class Choice:
    """One of a few named options, set with a dropdown."""

    name: str
    options: tuple
    default: object
    label: str = ""

    def validate(self, value):
        if value not in self.options:
            options = ", ".join(repr(option) for option in self.options)
            raise ValueError(f"{self.name} must be one of {options}; got {value!r}")
        return value

    def make_widget(self, value) -> ipywidgets.Widget:
        return ipywidgets.Dropdown(
            options=list(self.options), value=value, **_description(self.label or self.name)
        )


@dataclass(frozen=True)
class Toggle:
    """On or off, set with a checkbox."""

    name: str
    default: bool
    label: str = ""

    def validate(self, value):
        if not isinstance(value, bool | np.bool_):
            raise TypeError(f"{self.name} must be True or False, got {value!r}")
        return bool(value)

    def make_widget(self, value) -> ipywidgets.Widget:
        return ipywidgets.Checkbox(value=value, description=self.label or self.name, indent=False)
