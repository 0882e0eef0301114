"""Tests of stc_tmdi.cases: the prescribed kinematics of the paper's cases."""
