"""The parameters a figure offers: each is drawn as a control in the page (a slider, a
dropdown, a checkbox) and checked here when it is set."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validation import as_int, as_real

__all__ = ["Slider", "Choice", "Toggle"]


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
