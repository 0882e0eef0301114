"""Tests of stc_tmdi.cli commands whose logic lives in the command module."""
