"""Tests of stc_tmdi.io: the deck, namelist and motion-file readers and writers, the output files."""
