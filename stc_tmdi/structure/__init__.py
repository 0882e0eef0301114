"""Structures the StC acts on: modal structures (given or from ElastoDyn/SubDyn files), the
coupled solve (``couple``), the reduced-order IEA 15 MW model's loads, studies and sweeps."""
