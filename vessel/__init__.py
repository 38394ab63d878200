"""The vessel: parameters, kinetics, thrusters, wind loads and footprint of milliAmpere."""
