"""Tests of stc_tmdi.core and the C core (csrc/src) behind it, through the binding and the C ABI."""
