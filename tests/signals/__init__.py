"""Tests of stc_tmdi.signals: motion conventions and generators."""
