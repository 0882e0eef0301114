"""Analysis: the independent reference model (Eq. 25), verification, mode shapes, tuning."""
