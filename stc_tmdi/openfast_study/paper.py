"""The numbers the paper's Section 4.3 states in its text (Figs. 14-19 are bar charts whose values
the text quotes only in part): reductions against no device in percent, strokes in m, inerter
forces in N.  Each entry keeps the sentence it comes from; "derived" marks a value computed from
a stated ratio, which the comment gives.  Keys: (dlc, device, metric) with the metrics of
``structure.study`` ("red_std_ss": the reduction of the side-side displacement std)."""

PAPER = {
    # DLC 1.2: "The FA response shows minimal sensitivity ..., with standard deviation reductions of
    # 0.8% - 3.6% for beta = 5 - 40%"
    ("1.2", "tmdi:0.05", "red_std_fa"): 0.8,
    ("1.2", "tmdi:0.4", "red_std_fa"): 3.6,
    # "the SS response reduces substantially ..., with TMD achieving 62% standard deviation
    # reduction and a 17.5% peak reduction, while TMDIs attain reductions up to 67.3% for standard
    # deviation and up to 18.9% for peak response" (the largest inertance: beta 40 %)
    ("1.2", "tmd", "red_std_ss"): 62.0,
    ("1.2", "tmd", "red_peak_ss"): 17.5,
    ("1.2", "tmdi:0.4", "red_std_ss"): 67.3,
    ("1.2", "tmdi:0.4", "red_peak_ss"): 18.9,
    # DLC 6.1: "the TMDI with beta = 40% achieve 65.0% standard deviation reduction and 27.9% peak
    # reduction compared to 52.8% and 7.4% for TMD"
    ("6.1", "tmdi:0.4", "red_std_fa"): 65.0,
    ("6.1", "tmdi:0.4", "red_peak_fa"): 27.9,
    ("6.1", "tmd", "red_std_fa"): 52.8,
    ("6.1", "tmd", "red_peak_fa"): 7.4,
    # "the TMDI with beta = 40% achieves reductions in the standard deviation acceleration of 60.8%
    # and 46.2% in FA and SS directions, respectively, which are 30% and 70% higher than the
    # corresponding reductions that TMD achieves" (TMD derived: 60.8 / 1.3, 46.2 / 1.7)
    ("6.1", "tmdi:0.4", "red_std_acc_fa"): 60.8,
    ("6.1", "tmdi:0.4", "red_std_acc_ss"): 46.2,
    ("6.1", "tmd", "red_std_acc_fa"): 60.8 / 1.3,     # derived
    ("6.1", "tmd", "red_std_acc_ss"): 46.2 / 1.7,     # derived
    # "the TMDI with beta = 10% achieves a 27.5% reduction in peak acceleration along the SS
    # direction, markedly outperforming the corresponding 12.2% reduction attained by the TMD";
    # "the highest TMDI reduction (46.4%, achieved at beta = 10%) only marginally exceeding the
    # TMD's 45.8% reduction" (FA peak acceleration)
    ("6.1", "tmdi:0.1", "red_peak_acc_ss"): 27.5,
    ("6.1", "tmd", "red_peak_acc_ss"): 12.2,
    ("6.1", "tmdi:0.1", "red_peak_acc_fa"): 46.4,
    ("6.1", "tmd", "red_peak_acc_fa"): 45.8,
    # "peak stroke reaches 3.54 m for TMD in SS direction obtained from OpenFAST simulation with
    # no stoppers"
    ("6.1", "tmd", "stroke_ss"): 3.54,
    # "for the worst-case scenario of DLC 6.1, inertance ratio of 40%, and SS direction, the peak
    # inerter force does not exceed 650 kN" (an upper bound)
    ("6.1", "tmdi:0.4", "inerter_force_ss"): 650e3,
}
DERIVED = {("6.1", "tmd", "red_std_acc_fa"), ("6.1", "tmd", "red_std_acc_ss")}
UPPER_BOUND = {("6.1", "tmdi:0.4", "inerter_force_ss")}
