"""Runs of a deck on a prescribed motion: the run loop, output channels, summary files."""
