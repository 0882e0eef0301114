"""Tests of stc_tmdi.structure: modal structures, coupling, loads, the study and the sweep."""
