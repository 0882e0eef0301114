"""Signals: spectra (Kaimal, JONSWAP), sums of sinusoids, rotation chains, motion generators."""
