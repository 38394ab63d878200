"""The vessel's picture of itself and of the world from its sensors (issue 18): the observer that
turns the raw sensors into the navigation estimate, and AIS tracks of other vessels."""
