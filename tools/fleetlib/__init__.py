"""Helpers of tools/fleet, the one entry point of the Fleet simulator (standard library only)."""
