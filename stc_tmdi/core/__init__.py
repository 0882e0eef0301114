"""The binding of the C core: struct views, the deck struct, ``Inputs``, ``Model`` and its outputs."""
