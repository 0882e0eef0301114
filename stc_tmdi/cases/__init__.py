"""The verification kinematics of the paper (Section 3): tower, blade and semi-submersible."""
