"""IEA 15 MW reference turbine data of the verification cases, read from stc_tmdi/data/iea15mw.json.

The file names its sources (the ElastoDyn decks of tests/data/rosco-iea15 and the IEA Wind Task 37
blade file, Gaertner et al. 2020); the names below keep the ElastoDyn keywords in comments.
"""
import json

import numpy as np

from .._paths import data_file

with open(data_file("iea15mw.json"), encoding="utf-8") as _fh:
    DATA = json.load(_fh)

IEA15_TOWER_HT = DATA["tower_height"]          # TowerHt (m above MSL)
IEA15_TOWER_BS_HT = DATA["tower_base_height"]  # TowerBsHt (m above MSL)
IEA15_HUB_RAD = DATA["hub_radius"]             # HubRad (m)
IEA15_TIP_RAD = DATA["tip_radius"]             # TipRad (m)
# HubMass + NacMass + YawBrMass + 3 blades (kg)
IEA15_RNA_MASS = DATA["hub_mass"] + DATA["nacelle_mass"] + DATA["yaw_bearing_mass"] + 3 * DATA["blade_mass"]
TOWER_MODE_COEFFS = {k: tuple(v) for k, v in DATA["tower_mode_coeffs"].items()}   # TwFAM1Sh(2..6) ...
TOWER_MASS_DEN = np.column_stack([DATA["tower_mass_density"]["height_fraction"],     # HtFract, TMassDen (kg/m)
                                  DATA["tower_mass_density"]["kg_per_m"]])
BLADE_MODE_COEFFS = {k: tuple(v) for k, v in DATA["blade_mode_coeffs"].items()}   # BldFl1Sh, BldEdgSh (2..6)
BLADE_MODAL_MASS = DATA["blade_modal_mass"]    # int(mu phi^2) dr (kg): copied, not re-derivable here (source.blade_modal)
BLADE_MODAL_LOAD = DATA["blade_modal_load"]    # int(mu phi) dr (kg)
