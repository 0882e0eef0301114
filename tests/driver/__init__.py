"""Tests of stc_tmdi.driver: the standalone driver behind stc-tmdi run."""
