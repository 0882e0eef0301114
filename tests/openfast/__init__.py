"""Tests of the OpenFAST drop-in (openfast/); most need OpenFAST builds (marker openfast)."""
