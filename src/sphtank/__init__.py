"""sphtank: a 2D weakly-compressible SPH numerical wave tank for floating breakwaters."""
__version__ = "0.1.0"
