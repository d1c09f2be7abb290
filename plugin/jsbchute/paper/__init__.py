"""The paper's field-test and calculated data (Tables I-III) and its test canopy.

``data/heinrich-1972-tables.csv`` holds every measured row of Tables I-III
(76 drops of a 28 ft solid flat circular canopy, USAF tests, refs 10-12 of the
paper) and the calculated rows of Tables I and II, transcribed from the text
copy of the paper and checked against it. Table III's title says 800 lb; its
figures are for 820 lb. The paper's calculated columns of Table III are not in
the copy.

References
----------
.. [1] H. G. Heinrich, "A linearised theory of parachute opening dynamics",
   The Aeronautical Journal, vol. 76, no. 744, December 1972, Tables I-III.
"""

import csv
from dataclasses import dataclass
from importlib import resources

#: The field tests' canopy as the paper's Tables I and II were computed:
#: 28 ft, C_D = 0.75 on S_o, D_pmax = 0.70 D_o, L_s = D_o.
TEST_CANOPY = {"diameter_ft": 28.0, "cd": 0.75, "max_diameter_ratio": 0.70}

#: Suspended weights of the field tests [lb].
TEST_WEIGHTS_LB = (200, 440, 820)

#: Table number of each suspended weight.
TABLE_OF_WEIGHT = {200: "I", 440: "II", 820: "III"}


@dataclass(frozen=True)
class TableRow:
    """One row of Tables I-III: ``kind`` is ``"measured"`` or ``"calculated"``."""

    kind: str
    weight_lb: float
    altitude_ft: float
    velocity_fps: float
    force_lbs: float
    filling_time_s: float


def load_rows(kind=None):
    """Rows of Tables I-III, in the paper's order; ``kind`` filters them.

    Examples
    --------
    >>> len(load_rows("measured")), len(load_rows("calculated"))
    (76, 28)
    """
    text = resources.files(__package__).joinpath("data/heinrich-1972-tables.csv").read_text()
    rows = [
        TableRow(
            kind=record["kind"],
            weight_lb=float(record["suspended_weight_lb"]),
            altitude_ft=float(record["altitude_ft"]),
            velocity_fps=float(record["snatch_velocity_fps"]),
            force_lbs=float(record["opening_force_lb"]),
            filling_time_s=float(record["opening_time_s"]),
        )
        for record in csv.DictReader(text.splitlines())
    ]
    return [row for row in rows if kind is None or row.kind == kind]
