"""TurbSim input files of the campaign's wind fields (IEC Kaimal, Eq. B.1 of the paper).

IECKAI with the IEC 61400-1 ed. 3 length scales gives exactly Eq. B.1's spectra at a 150 m hub
(Lambda = 42 m: 8.1 Lambda = 340.2 m, 2.7 Lambda = 113.4 m, 0.66 Lambda = 27.72 m) and the
sigma_v = 0.8 sigma_u, sigma_w = 0.5 sigma_u ratios; the normal turbulence model ("NTM") with
the turbulence intensity given in percent sets sigma_u itself, so both DLCs use it with their own
sigma_u.  The grid (21 x 21 points, 252 m wide, 280 m high, 0.1 s) covers the 240 m rotor and reaches
down to 10 m above the sea, below the tower base (15 m) whose aerodynamics AeroDyn computes; the series are
periodic (UsableTime "ALL") and 720 s long, more than the 700 s run.
"""
GRID_POINTS, GRID_WIDTH, GRID_HEIGHT, TIME_STEP, ANALYSIS_TIME = 21, 252.0, 280.0, 0.1, 720.0


def input_file(dlc, rand_seed, *, hub_height=150.0, analysis_time=ANALYSIS_TIME):
    """The text of a TurbSim input file for ``dlc`` (a dlcs.Dlc) with RandSeed1 ``rand_seed``
    (``analysis_time`` in s: shorter fields for smoke tests)."""
    rows = [
        ("False", "Echo", "echo the input to <RootName>.ech"),
        (str(int(rand_seed)), "RandSeed1", "first random seed"),
        ('"RANLUX"', "RandSeed2", "second seed: the RANLUX generator"),
        ("False", "WrBHHTP", ""), ("False", "WrFHHTP", ""), ("False", "WrADHH", ""),
        ("True", "WrADFF", "full field .bts for InflowWind"),
        ("False", "WrBLFF", ""), ("False", "WrADTWR", ""), ("False", "WrFMTFF", ""), ("False", "WrACT", ""),
        ("True", "Clockwise", "rotor turns clockwise looking downwind"),
        ("0", "ScaleIEC", "no scaling beyond the IEC model"),
        None,
        (str(GRID_POINTS), "NumGrid_Z", "vertical grid points"),
        (str(GRID_POINTS), "NumGrid_Y", "horizontal grid points"),
        (repr(TIME_STEP), "TimeStep", "s"),
        (repr(float(analysis_time)), "AnalysisTime", "s"),
        ('"ALL"', "UsableTime", "periodic series"),
        (repr(hub_height), "HubHt", "m"),
        (repr(GRID_HEIGHT), "GridHeight", "m"),
        (repr(GRID_WIDTH), "GridWidth", "m"),
        ("0.0", "VFlowAng", "deg"), ("0.0", "HFlowAng", "deg"),
        None,
        ('"IECKAI"', "TurbModel", "IEC Kaimal (Eq. B.1)"),
        ('"unused"', "UserFile", ""),
        ('"1-ED3"', "IECstandard", "IEC 61400-1 ed. 3"),
        (f"{dlc.turbulence_intensity:.6f}", "IECturbc", "turbulence intensity (%) = 100 sigma_u / U_hub"),
        ('"NTM"', "IEC_WindType", "sigma_u from IECturbc"),
        ('"default"', "ETMc", ""),
        ('"PL"', "WindProfileType", "power law"),
        ('"unused"', "ProfileFile", ""),
        (repr(hub_height), "RefHt", "m"),
        (repr(dlc.wind_speed), "URef", "mean wind speed at RefHt (m/s)"),
        ('"default"', "ZJetMax", ""),
        (repr(dlc.shear), "PLExp", "power-law exponent"),
        ('"default"', "Z0", ""),
        None,
        ('"default"', "Latitude", ""), ("0.05", "RICH_NO", ""), ('"default"', "UStar", ""),
        ('"default"', "ZI", ""), ('"default"', "PC_UW", ""), ('"default"', "PC_UV", ""), ('"default"', "PC_VW", ""),
        None,
        ('"default"', "SCMod1", "IEC coherence"), ('"default"', "SCMod2", ""), ('"default"', "SCMod3", ""),
        ('"default"', "InCDec1", ""), ('"default"', "InCDec2", ""), ('"default"', "InCDec3", ""),
        ('"default"', "CohExp", ""),
        None,
        ('"unused"', "CTEventPath", ""), ('"random"', "CTEventFile", ""), ("True", "Randomize", ""),
        ("1.0", "DistScl", ""), ("0.5", "CTLy", ""), ("0.5", "CTLz", ""), ("30.0", "CTStartTime", ""),
    ]
    sections = ["Runtime Options", "Turbine/Model Specifications", "Meteorological Boundary Conditions",
                "Non-IEC Meteorological Boundary Conditions", "Spatial Coherence Parameters",
                "Coherent Turbulence Scaling Parameters"]
    out = ["---------TurbSim v2.00.* Input File------------------------",
           f"stc_tmdi openfast-study: DLC {dlc.name}, U_hub {dlc.wind_speed} m/s, sigma_u {dlc.sigma_u:.4f} m/s",
           f"---------{sections.pop(0)}-----------------------------------"]
    for row in rows:
        if row is None:
            out += ["", f"--------{sections.pop(0)}-----------------------------------"]
        else:
            value, label, what = row
            out.append(f"{value:<14} {label:<15} - {what}")
    out += ["", "====================================================",
            "! NOTE: Do not add or remove any lines in this file!",
            "===================================================="]
    return "\n".join(out) + "\n"
