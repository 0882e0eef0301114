"""The paper's Section 4.3 campaign: DLCs (Appendix B, Table B.1), devices (Table 2) and seeds.

DLC 1.2: power production, normal turbulence (IEC Kaimal, sigma_u = 0.096 (0.75 U + 5.6) m/s,
Eq. B.1), U_hub = 10.59 m/s, JONSWAP Hs 0.75 m, Tp 10.5 s, gamma 1.0; ROSCO.
DLC 6.1: parked and idling (blades feathered at 90 deg, generator off, rotor free), extreme
turbulence sigma_u = 0.11 U, U_hub = 40.55 m/s (50-year), JONSWAP Hs 9.25 m, Tp 15.79 s,
gamma 1.708.  Wind and waves aligned (0 deg), 700 s, the first 100 s discarded.

The paper gives no shear exponent: DLC 1.2 takes IEC 61400-3's offshore normal wind profile
(0.14), DLC 6.1 the extreme wind model's 0.11 (IEC 61400-1).  Seeds are paired: seed s of a DLC
has the same wind field and the same waves for every device.
"""
from dataclasses import dataclass

TMAX, DT, DT_OUT, TRANSIENT = 700.0, 0.005, 0.025, 100.0
HUB_HEIGHT = 150.0                      # m above MSL (the paper's 4.1; ElastoDyn's TowerHt + offsets)
STROKE_LIMIT = 3.0                      # m, the paper's permissible stroke (Fig. 18)


@dataclass(frozen=True)
class Dlc:
    name: str
    wind_speed: float        # mean at hub height (m/s)
    sigma_u: float           # longitudinal turbulence std at hub height (m/s), Eq. B.1
    shear: float             # power-law exponent
    hs: float                # significant wave height (m)
    tp: float                # peak period (s)
    gamma: float             # JONSWAP peak shape
    parked: bool             # True: feathered, generator off, idling; False: ROSCO

    @property
    def turbulence_intensity(self):
        """TurbSim's IECturbc: sigma_u / U in percent."""
        return 100.0 * self.sigma_u / self.wind_speed


DLCS = {
    "1.2": Dlc("1.2", 10.59, 0.096 * (0.75 * 10.59 + 5.6), 0.14, 0.75, 10.5, 1.0, False),
    "6.1": Dlc("6.1", 40.55, 0.11 * 40.55, 0.11, 9.25, 15.79, 1.708, True),
}

# Table 2's devices as decks of inputs/ (tower-top FA + SS; a TMDI's T 28.9 m below P)
DEVICE_DECKS = {
    "none": None,
    "tmd": "TMD-Twr-Table2-mu1.dat",
    "tmdi:0.05": "TMDI-Twr-Table2-beta05.dat",
    "tmdi:0.1": "TMDI-Twr-Table2-beta10.dat",
    "tmdi:0.2": "TMDI-Twr-Table2-beta20.dat",
    "tmdi:0.3": "TMDI-Twr-Table2-beta30.dat",
    "tmdi:0.4": "TMDI-Twr-Table2-beta40.dat",
}
MAIN_DEVICES = ("none", "tmd", "tmdi:0.1", "tmdi:0.4")   # the ones every seed runs
# The no-device cases carry this deck with StC_DOF_MODE 0: a tower StC that applies no load.  At
# OpenFAST 2895884 the mere presence of a tower StC removes part of AeroDyn's tower loads from
# ElastoDyn (with TwrAero off, a null StC and none are bit-identical; with it on, they are not:
# docs/openfast-study.md, "A tower StC changes OpenFAST's tower loads").  With it, every device is
# compared with a baseline that went through the same glue code.
NULL_STC_DECK = "TMD-Twr-Table2-mu1.dat"


def seeds(dlc, seed):
    """(TurbSim RandSeed1, SeaState WaveSeed(1)) of seed number ``seed`` of ``dlc``: fixed numbers,
    different per DLC and seed, the same for every device (paired comparisons)."""
    base = {"1.2": 1200, "6.1": 6100}[dlc]
    return 1_000_003 * (base + seed) % 2_147_483_647, 7_000_001 * (base + seed) % 2_147_483_647


def plan(dlcs=("1.2", "6.1"), n_seeds=3, n_seeds_others=1, devices=tuple(DEVICE_DECKS)):
    """The campaign's (dlc, device, seed) triples, in the order to run them: every device on seed
    0 first, so that a stopped campaign has complete paired comparisons soonest."""
    out = []
    for s in range(max(n_seeds, n_seeds_others)):
        for d in dlcs:
            for dev in devices:
                if s < (n_seeds if dev in MAIN_DEVICES else n_seeds_others):
                    out.append((d, dev, s))
    return out
