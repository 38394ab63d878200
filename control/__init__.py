"""Vessel-side motion control: the DP tracking controller, thrust allocation and the 10 Hz node."""
