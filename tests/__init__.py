"""The test suite (tests/README.md: which folder holds what, and the tests of each C file and module)."""
