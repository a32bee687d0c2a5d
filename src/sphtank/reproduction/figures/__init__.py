"""One module per paper figure."""
