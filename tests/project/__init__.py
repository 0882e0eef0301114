"""Tests of the repository as a whole: packaging, version, the copies of shared files."""
