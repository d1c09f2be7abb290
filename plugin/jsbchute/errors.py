"""Input limits and the error raised when an input is outside them."""

from dataclasses import dataclass

import numpy as np


class InputError(ValueError):
    """An input outside the range the model accepts.

    The message names the parameter, the offending value and the accepted
    range, so that it can be shown to a user as it is.
    """


class DropError(InputError):
    """A drop that could not be set up or did not reach snatch.

    ``status`` is the drop's :class:`~jsbchute.coupling.drop.Status` (None when
    the drop could not be set up at all) and ``result`` what was simulated.
    """

    def __init__(self, message, result=None, status=None):
        super().__init__(message)
        self.result = result
        self.status = status


@dataclass(frozen=True)
class Limit:
    """The accepted range of one input.

    Parameters
    ----------
    low, high : float
        Bounds; ``-np.inf``/``np.inf`` for an open side.
    unit : str
        Unit shown after the numbers in messages.
    low_inclusive, high_inclusive : bool
        Whether the bounds themselves are accepted.
    """

    low: float
    high: float
    unit: str = ""
    low_inclusive: bool = True
    high_inclusive: bool = True

    def violated(self, array):
        """Boolean mask of the values outside the range (NaN is outside)."""
        array = np.asarray(array, dtype=float)
        too_low = array < self.low if self.low_inclusive else array <= self.low
        too_high = array > self.high if self.high_inclusive else array >= self.high
        return too_low | too_high | np.isnan(array)

    def describe(self):
        """The range as text, for example ``(0, inf) lb``."""
        left = "[" if self.low_inclusive and np.isfinite(self.low) else "("
        right = "]" if self.high_inclusive and np.isfinite(self.high) else ")"
        suffix = f" {self.unit}" if self.unit else ""
        return f"{left}{self.low:g}, {self.high:g}{right}{suffix}"

    def message(self, name, value):
        """The error message for ``name = value``."""
        suffix = f" {self.unit}" if self.unit else ""
        return f"{name} = {value:g}{suffix} is outside the accepted range {self.describe()}"

    def check(self, name, value):
        """Return ``value`` as a float array, or raise :class:`InputError`."""
        array = np.asarray(value, dtype=float)
        bad = self.violated(array)
        if np.any(bad):
            raise InputError(self.message(name, float(array[bad].flat[0] if array.ndim else array)))
        return array


def check_range(name, value, low, high, unit="", low_inclusive=True, high_inclusive=True):
    """Return ``value`` as a float array, or raise :class:`InputError` (see :class:`Limit`)."""
    return Limit(low, high, unit, low_inclusive, high_inclusive).check(name, value)
