"""Tests of stc_tmdi.analysis: the Eq. 25 reference, tuning, verification, linear modes."""
