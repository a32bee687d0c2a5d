"""The paper's tables and figures, each next to the paper's own numbers where it has them."""
