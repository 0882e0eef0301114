"""Physical constants shared by every layer (one definition each)."""

# Standard acceleration of gravity (m/s^2): the CGPM 1901 value, OpenFAST's default Gravity
# (InflowWind/ElastoDyn primary files of the r-test decks) and the paper's g.
G = 9.80665
GRAVITY = (0.0, 0.0, -G)        # global frame, z up (OpenFAST's inertial frame)
