"""Tests of stc_tmdi.openfast_study: the IEA 15 MW campaign in OpenFAST."""
