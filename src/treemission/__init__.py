"""treemission."""
