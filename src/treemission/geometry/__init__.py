"""Meshes and maths with no problem knowledge: rotations, the sphere of axis directions
(R3xS2 maths), point-in-solid tests, convex pieces and their error."""
