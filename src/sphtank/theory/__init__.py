"""Analytical wave theory used to drive and check the tank (linear dispersion, wavemaker transfer, Stokes II)."""
