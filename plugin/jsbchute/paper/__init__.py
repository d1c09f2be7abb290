"""What the paper gives as data: Tables I-V, its test vehicles and canopy, and the
numbers of its figures and section 9's claims. Every module takes them from here.

``data/heinrich-1972-tables.csv`` holds every measured row of Tables I-III
(76 drops of a 28 ft solid flat circular canopy, USAF tests, refs 10-12 of the
paper) and the calculated rows of Tables I and II, transcribed from the text
copy of the paper and checked against it. Table III's title says 800 lb; its
figures are for 820 lb. The paper's calculated columns of Table III are not in
the copy.

References
----------
.. [1] H. G. Heinrich, "A linearised theory of parachute opening dynamics",
   The Aeronautical Journal, vol. 76, no. 744, December 1972, Tables I-V.
"""

import csv
from dataclasses import dataclass
from importlib import resources

#: The field tests' canopy as the paper's Tables I and II were computed:
#: 28 ft, C_D = 0.75 on S_o, D_pmax = 0.70 D_o, L_s = D_o.
TEST_CANOPY = {"diameter_ft": 28.0, "cd": 0.75, "max_diameter_ratio": 0.70}

#: Suspended weights of the field tests [lb].
TEST_WEIGHTS_LB = (200, 440, 820)

#: Altitudes of the field tests [ft].
TEST_ALTITUDES_FT = (6000.0, 13000.0, 21000.0)

#: Table number of each suspended weight.
TABLE_OF_WEIGHT = {200: "I", 440: "II", 820: "III"}

#: Table IV, effective porosity used for Figs 3-8, by suspended weight [lb], at
#: :data:`TEST_ALTITUDES_FT`. The OCR of the table's heading is ambiguous; the
#: 440 lb rows of Table II are reproduced with the second column, which Table V
#: also gives for 820 lb.
TABLE_IV = {
    200: (0.0505, 0.050, 0.046),
    440: (0.054, 0.051, 0.048),
    820: (0.054, 0.051, 0.048),
}

#: Table V, averaged porosity c-bar for the 820 lb canopy:
#: altitude [ft] -> (snatch velocities [ft/s], c-bar).
TABLE_V = {
    6000.0: ((250.0, 300.0, 350.0), (0.0453, 0.0448, 0.0443)),
    13000.0: ((300.0, 325.0, 350.0), (0.0409, 0.0404, 0.0399)),
    21000.0: ((300.0, 350.0, 400.0), (0.0360, 0.0355, 0.0348)),
}

#: The paper's figure numbers for each weight: (forces, filling times), Figs 3-8.
FIGURES = {200: (3, 6), 440: (4, 7), 820: (5, 8)}

#: Section 9's sensitivity claims: case -> (the paper's words, its force change at 400 fps [%]).
SECTION_9_CLAIMS = {
    "D_pmax 0.68 D_o": ("about 10 % more force at 400 fps", 10.0),
    "C_D 0.80": ("about 3 % more force at 400 fps (C_D 0.7 to 0.8)", 3.0),
    "Table V porosity (820 lb)": ("5 % more force or less (820 lb)", 5.0),
}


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
