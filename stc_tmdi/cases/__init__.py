"""The verification kinematics of the paper (Section 3): tower, blade and semi-submersible.

``tower_case``, ``blade_case`` and ``semisub_case`` return a ``Kinematics`` (stc_tmdi.cases.kinematics):
the exact motion of P and T of every mesh point.  The IEA 15 MW data they use are in
``stc_tmdi/data/iea15mw.json`` (stc_tmdi.cases.iea15), with their sources.
"""
from .blade import BLADE_DEFAULTS, blade_case
from .iea15 import (BLADE_MODAL_LOAD, BLADE_MODAL_MASS, BLADE_MODE_COEFFS, IEA15_HUB_RAD, IEA15_RNA_MASS,
                    IEA15_TIP_RAD, IEA15_TOWER_BS_HT, IEA15_TOWER_HT, TOWER_MASS_DEN, TOWER_MODE_COEFFS)
from .kinematics import GRAVITY, KIN_FIELDS, Kinematics
from .semisub import SEMISUB_DEFAULTS, semisub_case
from .tower import TOWER_DEFAULTS, TOWER_MODES, tower_case, tower_modal_mass

__all__ = ["BLADE_DEFAULTS", "blade_case", "BLADE_MODAL_LOAD", "BLADE_MODAL_MASS", "BLADE_MODE_COEFFS",
           "IEA15_HUB_RAD", "IEA15_RNA_MASS", "IEA15_TIP_RAD", "IEA15_TOWER_BS_HT", "IEA15_TOWER_HT",
           "TOWER_MASS_DEN", "TOWER_MODE_COEFFS", "GRAVITY", "KIN_FIELDS", "Kinematics", "SEMISUB_DEFAULTS",
           "semisub_case", "TOWER_DEFAULTS", "TOWER_MODES", "tower_case", "tower_modal_mass"]
