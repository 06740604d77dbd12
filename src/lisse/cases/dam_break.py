"""The dam break of Koshizuka & Oka (1996): a water column 1 m wide and 2 m high against the
left wall of a tank 4 m long and 3 m high, dp = 0.0175 m (about 6.5 k fluid particles), 1.5 s.

Compared with Martin & Moyce (1952), Table 2 (n^2 = 2): Z = x / a against T = t sqrt(2 g / a),
a = 1 m the column width. Probes: `front` (probes/surge_front.py) and `height_left`
(probes/column_height.py, the height of the column at the left wall).
"""
from ..case import Case, FluidBlock
from ..geometry import Box, Tank
from ..probes import ColumnHeight, SurgeFront

DESCRIPTION = "2D dam break (Koshizuka & Oka 1996), surge front against Martin & Moyce 1952"


def build() -> Case:
    return Case(
        name="dam-break", dim=2, dp=0.0175, t_end=1.5, description=DESCRIPTION,
        fluids=(FluidBlock(Box((0.0, 0.0), (1.0, 2.0))),),
        walls=(Tank((0.0, 0.0), (4.0, 3.0)),),
        gravity=(0.0, -9.81), coef_sound=20.0,
        probes=(SurgeFront("front", floor=0.0), ColumnHeight("height_left", wall=0.0)),
    )
